// A when-clause on sample() alone, with nothing else in the model that makes events: the
// clock must fire at every instant start + k period by itself.
model SampleCounter
  parameter Real period = 0.1;
  discrete Integer n(start = 0, fixed = true) "Samples so far";
  discrete Real tLast(start = -1, fixed = true) "Instant of the last sample";
  Real x(start = 0, fixed = true);
equation
  when sample(0, period) then
    n = pre(n) + 1;
    tLast = time;
  end when;
  der(x) = n;
  annotation(experiment(StopTime = 1, Interval = 0.01));
end SampleCounter;
