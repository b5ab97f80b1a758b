model SchmittLoopAlgebraic "without a state: a Schmitt trigger by positive feedback (an opamp with gain V0 limited to +-Vs, R2 from its output to its + input, R1 from the input u): an algebraic loop with three solutions between the thresholds, of which the run must keep the branch it is on"
  constant Real pi = 3.141592653589793;
  parameter Real A = 5 "amplitude of the input";
  parameter Real f = 10 "frequency of the input";
  parameter Real V0 = 15000 "open-loop gain";
  parameter Real Vs = 15 "output limit";
  parameter Real R1 = 1000, R2 = 15000;
  Real u = A*cos(2*pi*f*time);
  Real vp "the + input";
  Real y "the output";
  Boolean satPos = V0*vp >= Vs;
  Boolean satNeg = V0*vp <= -Vs;
equation
  y = smooth(0, min(Vs, max(-Vs, V0*vp)));
  vp = (R2*u + R1*y)/(R1 + R2);
  annotation(experiment(StopTime = 0.25, Interval = 1e-3, Tolerance = 1e-8));
end SchmittLoopAlgebraic;
