model TornProduct "a loop with the product p = v*i: no solving for i by dividing by v, a loop unknown that starts at 0"
  // A source E, referenced to a node vg, feeds a load R; the supply current i_s = p/Vs
  // (p = v*i the load's power) returns to ground through Rg, which lifts vg:
  //   v = E + vg,  vg = Rg*i_s,  i_s = p/Vs,  p = v*i,  v = R*i
  // so v = E + a*v^2 with a = Rg/(R*Vs): v = (1 - sqrt(1 - 4*a*E))/(2*a).
  parameter Real E = 10;
  parameter Real R = 10;
  parameter Real Vs = 100;
  parameter Real Rg = 1;
  Real v;
  Real i;
  Real p;
  Real i_s;
  Real vg;
  Real q(start = 0, fixed = true) "the charge through the load";
equation
  v = E + vg;
  vg = Rg*i_s;
  i_s = p/Vs;
  p = v*i;
  0 = -i + v/R;
  der(q) = i;
  annotation(experiment(StopTime = 1, Interval = 0.5));
end TornProduct;
