model SampleHold "a sine sampled at Clock(0.1) and held; its integral sums the held values"
  Real u = sin(2*3.141592653589793*time);
  Real y "clocked";
  Real z "continuous: the held value";
  Real s(start = 0, fixed = true);
equation
  y = sample(u, Clock(0.1));
  z = hold(y);
  der(s) = hold(y);
  annotation(experiment(StopTime = 0.55));
end SampleHold;
