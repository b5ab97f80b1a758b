// Two turbulent orifices in series around a volume, between a supply and a tank.
model Orifices
  parameter Real p_s = 100e5;
  parameter Real p_t = 1e5;
  parameter Real K1 = 2e-7 "Flow coefficient, m3/s per sqrt(Pa)";
  parameter Real K2 = 3e-7;
  parameter Real E = 1.4e9;
  parameter Real V = 1e-5;
  Real p(start = 50e5, fixed = true);
  Real q1;
  Real q2;
equation
  q1 = K1 * sqrt(p_s - p);
  q2 = K2 * sqrt(p - p_t);
  der(p) = E / V * (q1 - q2);
  annotation(experiment(StopTime = 0.2, Interval = 0.001, Tolerance = 1e-8));
end Orifices;
