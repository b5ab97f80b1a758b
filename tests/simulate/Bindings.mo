// Declaration equations of unknowns (Modelica spec 4.4.1): `Real v = -k*x` is the equation
// v = -k*x. With der(x) = v: x = exp(-k t).
model Bindings
  parameter Real k = 3;
  Real x(start = 1, fixed = true);
  Real v = -k * x "a declaration equation of an algebraic variable";
  Real s = if time < 0.5 then 1 else 2 "a declaration equation with an event";
equation
  der(x) = v;
  annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
end Bindings;
