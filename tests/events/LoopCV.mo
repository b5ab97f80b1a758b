model LoopCV "a check valve in series with an orifice and no volume between them"
  parameter Real K = 2e-7, dptr = 1e4;
  parameter Real phase = 0 "of the source pressure, in periods: 0.75 starts closed";
  Real pin, pm, q;
equation
  pin = 10e5 + 5e5*sin(2*3.141592653589793*(time + phase));
  q = if pin > pm then K*(pin - pm)/((pin - pm)^2 + dptr^2)^0.25 else 0 "check valve";
  q = K*(pm - 10e5)/((pm - 10e5)^2 + dptr^2)^0.25 "orifice to 10 bar";
  annotation(experiment(StopTime = 2, Interval = 1e-3));
end LoopCV;
