model DelayOfEvents "a delay of a signal that changes only at events: each jump comes out one delay time later, and the delay time does not bound the steps"
  discrete Integer k(start = 0, fixed = true) "counts the samples";
  Boolean high "true from the third sample on: a relation, constant between events";
  Real y "k delayed by 0.1 ms";
  Real b "high delayed by 0.1 ms, as 0 or 1";
  Real x(start = 0, fixed = true) "integral of y";
equation
  when sample(0.1, 0.1) then
    k = pre(k) + 1;
  end when;
  high = k >= 3;
  y = delay(k, 1e-4);
  b = delay(if high then 1 else 0, 1e-4);
  der(x) = y;
  annotation(experiment(StopTime = 1, Interval = 0.1));
end DelayOfEvents;
