model LoopCV3 "check valve, orifice to a 10 bar tank, and a second check valve back to the source: no volume anywhere"
  parameter Real K = 2e-7, dptr = 1e4;
  parameter Real phase = 0 "of the source pressure, in periods";
  Real pin, pm, qIn, qBack, qOr;
equation
  pin = 10e5 + 5e5*sin(2*3.141592653589793*(time + phase));
  qIn = if pin > pm then K*(pin - pm)/((pin - pm)^2 + dptr^2)^0.25 else 0 "check valve, source to node";
  qBack = if pm > pin then K*(pm - pin)/((pm - pin)^2 + dptr^2)^0.25 else 0 "check valve, node back to source";
  qOr = K*(pm - 10e5)/((pm - 10e5)^2 + dptr^2)^0.25 "orifice, node to tank";
  qIn = qBack + qOr;
  annotation(experiment(StopTime = 2, Interval = 1e-3));
end LoopCV3;
