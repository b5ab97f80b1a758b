model SubClocks "sub-clocks of one base clock Clock(0.1)"
  Integer a(start = 0) "ticks 0, 0.1, 0.2, ...: a = k + 1 from the k-th tick";
  Integer b(start = -1) "subSample(a, 3): ticks 0, 0.3, 0.6, ... with a of that tick";
  Integer c(start = -1) "superSample(a, 2): ticks every 0.05 with a's latest value";
  Integer n(start = 0) "counts the ticks of superSample(Clock(0.1), 4)";
  Integer m(start = 0) "counts the ticks of shiftSample(Clock(0.1), 1, 4): 0.025 + 0.1k";
  Integer s(start = -1) "shiftSample(a, 1, 2): ticks at 0.05 + 0.1k with a's latest value";
  Integer back(start = -2) "backSample(s, 1, 2): ticks at 0.1k with s's latest value";
  Boolean first(start = false) "firstTick() on the clock of m";
equation
  when Clock(0.1) then
    a = previous(a) + 1;
  end when;
  b = subSample(a, 3);
  c = superSample(a, 2);
  when superSample(Clock(0.1), 4) then
    n = previous(n) + 1;
  end when;
  when shiftSample(Clock(0.1), 1, 4) then
    m = previous(m) + 1;
    first = firstTick();
  end when;
  s = shiftSample(a, 1, 2);
  back = backSample(s, 1, 2);
  annotation(experiment(StopTime = 0.65));
end SubClocks;
