model NestedIf "state events inside a nested if-expression"
  Real x(start = 0, fixed = true), z(start = 0, fixed = true);
  Real y;
equation
  der(x) = 1;
  y = if x > 0.5 then (if x > 0.7 then 2 else 1) else 0;
  der(z) = y;
  annotation(experiment(StopTime = 1, Interval = 0.01));
end NestedIf;
