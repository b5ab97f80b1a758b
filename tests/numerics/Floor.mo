model Floor "A linear loop of two nearly parallel equations (determinant 1e-7 of
  entries near 1): the solution x = (p1 - p2)/1e-7 is found to rounding, and the rounding
  of the residual, about 1e-16 of the terms' 1e2, is 1e-9 of x after division"
  parameter Real e = 1e-7;
  Real x, y;
  Real p1, p2;
equation
  p1 = 2 + 1e-7*sin(time);
  p2 = 2;
  (1 + e)*x + y = p1 + 100;
  x + y = p2 + 100;
  annotation(experiment(StopTime = 1, Interval = 0.1));
end Floor;
