within;
model Mode "An Integer defined outside a when-clause: its pre follows it after the event"
  Integer mode(start = 3, fixed = true);
  Real s[2];
  Real k;
  Real x(start = 1, fixed = true);
equation
  mode = if time > 0.3 then 1 else 2;
  s = if pre(mode) == 1 then {1, 1} else {-1, -1};
  k = if pre(mode) == 1 then 1 else -1;
  der(x) = s[1];
  annotation(experiment(StopTime = 1, Interval = 0.1));
end Mode;
