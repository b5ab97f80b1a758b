model SampleCounter "when sample(t0, T) with an offset fires at every t0 + k*T"
  Integer n(start = 0, fixed = true);
  Real x(start = 0, fixed = true);
equation
  der(x) = 1;
  when sample(0.005, 0.01) then
    n = pre(n) + 1;
  end when;
  annotation(experiment(StopTime = 0.05, Interval = 0.005));
end SampleCounter;
