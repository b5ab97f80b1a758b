model SchmittTrigger "a saturating amplifier with positive feedback switches where its solution branch ends (a fold of the loop)"
  // Non-inverting Schmitt trigger: R1 = 1k from the input to in_p, R2 = 15k from in_p to
  // the output, gain 15000 limited to +-15 V. in_p = (vIn*R2 + vOut*R1)/(R1 + R2) crosses
  // 0 at vIn = -vOut*R1/R2: the output jumps to +15 V when the rising input passes +1 V
  // (t = 0.6 s) and back to -15 V when the falling input passes -1 V (t = 1.6 s).
  Real vIn = if time < 1 then -5 + 10*time else 5 - 10*(time - 1);
  Real inP(start = 0);
  Real vInt;
  Real vOut;
  Real i1;
  Real i2;
equation
  vInt = 15000*inP;
  vOut = min(15, max(-15, vInt));
  i1 = (vIn - inP)/1000;
  i2 = (inP - vOut)/15000;
  i1 = i2;
  annotation(experiment(StopTime = 2, Interval = 0.05));
end SchmittTrigger;
