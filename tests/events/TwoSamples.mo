model TwoSamples "two samples with different periods and offsets, counted separately"
  Integer a(start = 0, fixed = true), b(start = 0, fixed = true);
  Real x(start = 0, fixed = true);
equation
  der(x) = a - b;
  when sample(0, 0.01) then
    a = pre(a) + 1;
  end when;
  when sample(0.002, 0.015) then
    b = pre(b) + 1;
  end when;
  annotation(experiment(StopTime = 0.1, Interval = 0.01));
end TwoSamples;
