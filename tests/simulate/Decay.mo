// Exponential decay: x(t) = x0 exp(-k t).
model Decay
  parameter Real k = 2.5 "Rate";
  parameter Real x0 = 3;
  Real x(start = x0, fixed = true);
equation
  der(x) = -k * x;
  annotation(experiment(StopTime = 2, Interval = 0.01));
end Decay;
