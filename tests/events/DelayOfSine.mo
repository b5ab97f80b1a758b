model DelayOfSine "the twin of DelayOfEvents: a delay of a continuous signal bounds the steps by its delay time"
  Real y "sin(10 t) delayed by 10 ms";
  Real x(start = 0, fixed = true) "integral of y";
equation
  y = delay(sin(10*time), 0.01);
  der(x) = y;
  annotation(experiment(StopTime = 1, Interval = 0.1));
end DelayOfSine;
