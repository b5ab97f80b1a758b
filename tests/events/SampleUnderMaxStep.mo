model SampleUnderMaxStep "sample instants are exact when a delay bounds the steps: 1 ms steps summed do not reach 1 s exactly"
  Real x(start = 1, fixed = true) "slow: the steps are as long as the bound allows";
  Real y "x delayed by 1 ms: the steps are at most 1 ms";
  discrete Real ti(start = -1, fixed = true) "the time of the last sample";
  Integer n(start = 0, fixed = true) "samples so far";
equation
  der(x) = -1e-3*y;
  y = delay(x, 1e-3);
  when sample(0, 1) then
    ti = time;
    n = pre(n) + 1;
  end when;
  annotation(experiment(StopTime = 5, Interval = 0.5));
end SampleUnderMaxStep;
