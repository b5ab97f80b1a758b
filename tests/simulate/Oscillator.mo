// Harmonic oscillator: x(t) = cos(w t), 20 periods.
model Oscillator
  parameter Real w = 2 * 3.141592653589793 "Angular frequency, 1 Hz";
  Real x(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
equation
  der(x) = v;
  der(v) = -w ^ 2 * x;
  annotation(experiment(StopTime = 20, Interval = 0.001));
end Oscillator;
