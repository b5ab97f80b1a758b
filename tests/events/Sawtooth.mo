model Sawtooth "reinit of a state after a state event; an Integer counter read in a continuous equation"
  Real x(start = 1, fixed = true), z(start = 0, fixed = true);
  Integer n(start = 0, fixed = true);
equation
  der(x) = -1;
  der(z) = n;
  when x < 0 then
    reinit(x, 1);
    n = pre(n) + 1;
  end when;
  annotation(experiment(StopTime = 3.5, Interval = 0.05, Tolerance = 1e-8));
end Sawtooth;
