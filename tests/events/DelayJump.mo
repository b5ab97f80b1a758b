model DelayJump "a jump through delay() comes out exactly one delay time later, integrated from there on"
  Real u, y, x(start = 0, fixed = true);
equation
  u = if time < 0.1 then 0 else 1;
  y = delay(u, 0.05);
  der(x) = y;
  annotation(experiment(StopTime = 0.3, Interval = 0.01));
end DelayJump;
