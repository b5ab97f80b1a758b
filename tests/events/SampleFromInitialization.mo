// The start and the interval of a sample read parameters the initialization computes
// (fixed = false): both are known only once it is solved. Instants 0.35, 0.45, ..., 0.95
// for the first (7 by t = 1) and 0, 0.4, 0.8 for the second (from the start time).
model SampleFromInitialization
  parameter Real Ts = 0.1;
  parameter Real t0(fixed = false);
  parameter Real Ts2(fixed = false);
  Integer n(start = 0, fixed = true);
  Integer m(start = 0, fixed = true);
initial equation
  t0 = 0.25;
  Ts2 = 4 * Ts;
equation
  when sample(t0 + Ts, Ts) then
    n = pre(n) + 1;
  end when;
  when sample(0, Ts2) then
    m = pre(m) + 1;
  end when;
  annotation(experiment(StopTime = 1));
end SampleFromInitialization;
