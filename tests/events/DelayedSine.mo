model DelayedSine "An oscillator and a sine of time read through delay lines"
  parameter Real w = 2*3.141592653589793 "1 Hz";
  parameter Real T = 0.3 "delay time";
  Real a(start = 0, fixed = true) "sin(w t), a state";
  Real b(start = 1, fixed = true) "cos(w t), a state";
  Real y "a, T earlier";
  Real ys "sin(w (t - T)) after T";
equation
  der(a) = w*b;
  der(b) = -w*a;
  y = delay(a, T);
  ys = delay(sin(w*time), T);
  annotation(experiment(StopTime = 3, Interval = 0.01, Tolerance = 1e-8));
end DelayedSine;
