model DelayAtRest "a line at rest by the method of characteristics: the delays start as an algebraic loop"
  parameter Real E = 1.4e9, rho = 870, L = 1.15, d = 3e-3;
  parameter Real A = 3.141592653589793/4*d^2;
  parameter Real c = sqrt(E/rho);
  parameter Real T = L/c;
  parameter Real Z = rho*c/A;
  parameter Real R = 1e9;
  parameter Real V0 = 0.5e-6, VA = 10e-6;
  Real p0(start = 60e5, fixed = true), pA(start = 60e5, fixed = true);
  Real q0, qL, pL;
equation
  p0 - Z*q0 = delay(pL - Z*qL, T);
  pL + Z*qL = delay(p0 + Z*q0, T);
  pL - pA = R*qL;
  V0/E*der(p0) = -q0;
  VA/E*der(pA) = qL;
  annotation(experiment(StopTime = 0.01, Interval = 1e-4));
end DelayAtRest;
