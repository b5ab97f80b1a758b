// A pressure rising past a limit that an assert guards.
model Assert
  parameter Real p_max = 2e5;
  Real p(start = 1e5, fixed = true);
equation
  der(p) = 1e5;
  assert(p < p_max, "pressure above p_max");
  annotation(experiment(StopTime = 3, Interval = 0.1));
end Assert;
