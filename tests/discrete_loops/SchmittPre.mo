model SchmittPre "a Schmitt trigger by pre(): the output switches up when u rises above vHys and down when it falls below -vHys"
  constant Real pi = 3.141592653589793;
  parameter Real A = 5 "amplitude of the input";
  parameter Real f = 10 "frequency of the input";
  parameter Real vHys = 1 "the thresholds are +-vHys";
  Real u = A*cos(2*pi*f*time);
  Boolean high(start = true, fixed = true);
  Real y = if high then 15 else -15;
  Real z(start = 0, fixed = true) "integral of the output";
equation
  high = if pre(high) then u > -vHys else u > vHys;
  der(z) = y;
  annotation(experiment(StopTime = 0.25, Interval = 1e-3, Tolerance = 1e-8));
end SchmittPre;
