model PreInitial "an initial equation on pre(y) of a Boolean the equations compute (a relay with hysteresis)"
  // y = pre(y) and u < 1 or u < -1 (Modelica.Blocks.Logical.OnOffController with
  // reference 0, bandwidth 2): between -1 and 1 it keeps pre(y), which the initial
  // equation sets to true; u = 0.5 - time leaves the band downwards at t = 2.5 only.
  Real u = 0.5 - time;
  Boolean y;
  Real x(start = 0, fixed = true) "how long y was true";
initial equation
  pre(y) = true;
equation
  y = pre(y) and u < 1 or u < -1;
  der(x) = if y then 1 else 0;
  annotation(experiment(StopTime = 1, Interval = 0.25));
end PreInitial;
