model RotorLoop "a linear loop whose coefficients, computed outside it, are zero at the start: no unknown may be solved for by dividing by one"
  Real phi = 2*time "angle";
  Real c = sin(phi) "0 at the start";
  Real s = cos(phi);
  Real a "exact: sin(phi)";
  Real b "exact: -cos(phi)";
equation
  s*a + c*b = 0;
  c*a - s*b = 1;
  annotation(experiment(StopTime = 2, Interval = 0.05));
end RotorLoop;
