// Two orifices and a leak meeting at a junction without volume: an algebraic loop of four
// unknowns (q1, q2, q3, p_j) solved by tearing. V_in only integrates the supply flow.
model OrificeJunction
  parameter Real p_s = 100e5;
  parameter Real p_t = 1e5;
  parameter Real K1 = 2e-7 "Orifice 1, m3/s per sqrt(Pa)";
  parameter Real K2 = 1e-7 "Orifice 2";
  parameter Real G = 1e-11 "Laminar leak, m3/(s Pa)";
  Real p_j(start = 50e5) "Junction pressure";
  Real q1;
  Real q2;
  Real q3;
  Real V_in(start = 0, fixed = true);
equation
  q1 = K1 * sqrt(p_s - p_j);
  q2 = K2 * sqrt(p_j - p_t);
  q3 = G * (p_j - p_t);
  q1 = q2 + q3;
  der(V_in) = q1;
  annotation(experiment(StopTime = 0.1, Interval = 0.01));
end OrificeJunction;
