model ElsewhenPriority "the first true branch of a when/elsewhen acts; a vector condition fires on any element"
  Integer first(start = 0, fixed = true), second(start = 0, fixed = true), third(start = 0, fixed = true);
  Integer any(start = 0, fixed = true);
  Real x(start = 0, fixed = true);
equation
  der(x) = 1;
  when sample(0, 0.01) then
    first = pre(first) + 1;
    second = pre(second);
    third = pre(third);
  elsewhen sample(0, 0.02) then
    first = pre(first);
    second = pre(second) + 1;
    third = pre(third);
  elsewhen sample(0.005, 0.02) then
    first = pre(first);
    second = pre(second);
    third = pre(third) + 1;
  end when;
  when {time >= 0.033, x >= 0.071} then
    any = pre(any) + 1;
  end when;
  annotation(experiment(StopTime = 0.1, Interval = 0.01));
end ElsewhenPriority;
