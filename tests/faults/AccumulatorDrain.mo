// The HBC rig's node A (../shared/rigs.md): a gas-loaded piston accumulator (V_A = 0.04 l,
// pre-charge 40 bar, kappa = 1.4) beside 10 cm3 of hose oil, drained from the holding
// pressure 63.4 bar through a regularised orifice into the tank. Below the pre-charge the
// accumulator is empty of oil: its piston rests on the stop and only the hose oil is
// compliant (the eq. (1) capacity must not be used there).
model AccumulatorDrain
  parameter Real E_oil = 1.4e9 "Pa";
  parameter Real V_A = 0.04e-3 "accumulator volume, m3";
  parameter Real V_h = 10e-6 "hose and port oil volume, m3";
  parameter Real p_0G = 40e5 "gas pre-charge, Pa";
  parameter Real kappa = 1.4 "polytropic exponent";
  parameter Real p_T = 1e5 "tank pressure, Pa";
  parameter Real k = 10e-3 / 60 / sqrt(5e5) "orifice: 10 l/min at 5 bar, m3/(s.Pa^0.5)";
  parameter Real dp_lam = 1e4 "pressure drop below which the orifice is laminar, Pa";
  Real p(start = 63.4e5, fixed = true) "pressure at node A, Pa";
  Real V_G "gas volume, m3";
  Real C "hydraulic capacity of node A, m3/Pa";
  Real q "flow to the tank, m3/s";
  Real V_out(start = 0, fixed = true) "volume drained, m3";
equation
  V_G = if p > p_0G then V_A * (p_0G / p) ^ (1 / kappa) else V_A;
  C = if p > p_0G then V_G / (kappa * p) + (V_A - V_G + V_h) / E_oil else V_h / E_oil;
  q = k * (p - p_T) / (((p - p_T) ^ 2 + dp_lam ^ 2) ^ 0.25);
  C * der(p) = -q;
  der(V_out) = q;
  annotation(experiment(StopTime = 0.2, Interval = 1e-4, Tolerance = 1e-8));
end AccumulatorDrain;
