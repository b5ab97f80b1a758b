model CoulombStop "a mass sliding against Coulomb friction, written as the Standard Library's friction elements are (a path parameter sa, start and locked Booleans in the loop, a mode from pre(mode)): it decelerates at (F0 - F)/m, stops at t = m*v0/(F0 - F) and stays stuck, the force F being below the friction F0"
  parameter Real m = 2 "mass";
  parameter Real F = 3 "applied force";
  parameter Real F0 = 5 "Coulomb friction force";
  parameter Real v0 = 4 "initial velocity";
  Real x(start = 0, fixed = true);
  Real v(start = v0, fixed = true);
  Real a "acceleration";
  Real f "friction force";
  Real sa "path parameter: the friction force when stuck, F0 + a when starting forward";
  Boolean startForward, startBackward, locked;
  Integer mode(start = 1, fixed = true) "1 forward, 0 stuck, -1 backward";
equation
  der(x) = v;
  der(v) = a;
  m*a = F - f;
  startForward = pre(mode) == 0 and sa > F0;
  startBackward = pre(mode) == 0 and sa < -F0;
  locked = not (pre(mode) == 1 or startForward or pre(mode) == -1 or startBackward);
  a = if locked then 0 else if startForward then sa - F0 else if startBackward then sa + F0
    else if pre(mode) == 1 then sa - F0 else sa + F0;
  f = if locked then sa else if startForward or pre(mode) == 1 then F0 else -F0;
  mode = if (pre(mode) == 1 or startForward) and v > 0 then 1
    else if (pre(mode) == -1 or startBackward) and v < 0 then -1 else 0;
  annotation(experiment(StopTime = 6, Interval = 0.01, Tolerance = 1e-8));
end CoulombStop;
