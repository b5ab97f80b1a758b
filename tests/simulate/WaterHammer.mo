// A lossless line by the method of characteristics, written with delay(): a reservoir at the
// inlet, a valve at the outlet closed at t_c (flow to zero at once).
model WaterHammer
  parameter Real rho = 870 "Oil density";
  parameter Real c = 1200 "Speed of sound";
  parameter Real L = 1.2 "Line length";
  parameter Real d = 0.01 "Inner diameter";
  parameter Real A = 3.141592653589793 / 4 * d ^ 2;
  parameter Real v0 = 1 "Steady velocity before closing";
  parameter Real p0 = 50e5 "Reservoir pressure";
  parameter Real t_c = 0.002 "Closing instant";
  parameter Real Z = rho * c / A "Line impedance";
  parameter Real T = L / c "Wave travel time";
  Real p_A;
  Real q_A;
  Real p_B;
  Real q_B;
  Real V_out(start = 0, fixed = true) "Volume delivered";
equation
  p_A = p0;
  q_B = if time < t_c then A * v0 else 0;
  p_B + Z * q_B = delay(p_A + Z * q_A, T);
  p_A - Z * q_A = delay(p_B - Z * q_B, T);
  der(V_out) = q_B;
  annotation(experiment(StopTime = 0.01, Interval = 1e-5, Tolerance = 1e-8));
end WaterHammer;
