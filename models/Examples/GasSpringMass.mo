within Examples;
model GasSpringMass
  "Dead load on a piston over a gas-loaded accumulator: the gas spring / mass oscillator of the HBC rig (paper eq. (1) without friction)"
  constant Real pi = 3.141592653589793 "Ratio of circumference to diameter";

  // Load and cylinder (paper Tab. 2)
  parameter Real m(unit = "kg") = 20 "Dead load";
  parameter Real g(unit = "m/s2") = 9.81 "Gravity";
  parameter Real d_P(unit = "m") = 0.032 "Piston diameter";
  parameter Real d_R(unit = "m") = 0.020 "Rod diameter";
  parameter Real A_1(unit = "m2") = pi / 4 * d_P ^ 2 "Piston area";
  parameter Real A_2(unit = "m2") = pi / 4 * (d_P ^ 2 - d_R ^ 2) "Annulus area";

  // Pressures and fluid (paper Tab. 1; E_oil assumed, see rigs.md)
  parameter Real p_S(unit = "Pa") = 100e5 "Supply pressure on the annulus";
  parameter Real E_oil(unit = "Pa") = 1.4e9 "Bulk modulus of the oil (assumed)";

  // Accumulator (V_A from the paper; pre-charge and exponent assumed)
  parameter Real V_A(unit = "m3") = 0.04e-3 "Accumulator volume";
  parameter Real p_0G(unit = "Pa") = 40e5 "Gas pre-charge pressure (assumed)";
  parameter Real kappa = 1.4 "Polytropic exponent of the gas (assumed)";

  parameter Real p_hold(unit = "Pa") = (p_S * A_2 + m * g) / A_1 "Pressure that holds the load (63.4 bar)";
  parameter Real v_0(unit = "m/s") = 0.01 "Initial velocity (a push from the holding position)";

  Real x(unit = "m", start = 0, fixed = true) "Piston position relative to the holding position";
  Real v(unit = "m/s", start = v_0, fixed = true) "Piston velocity";
  Real p_A(unit = "Pa", start = p_hold, fixed = true) "Pressure in the piston chamber and accumulator";
equation
  der(x) = v;
  m * der(v) = p_A * A_1 - p_S * A_2 - m * g;
  // Oil and gas compliance of the accumulator above its pre-charge (paper eq. (1)), fed only
  // by the piston: q_A = 0.
  der(p_A) = E_oil / (V_A * (1 + (E_oil / (kappa * p_A) - 1) * (p_0G / p_A) ^ (1 / kappa))) * (-A_1 * v);
  annotation(
    experiment(StartTime = 0, StopTime = 1, Interval = 1e-4, Tolerance = 1e-8),
    Documentation(info = "<html>
<p>Linearised about the holding pressure p = 63.4 bar the gas spring and the mass oscillate at
f = (1/2&pi;) sqrt(A_1^2 / (m C)) with C = V_G/(kappa p) + (V_A - V_G)/E_oil and
V_G = V_A (p_0G/p)^(1/kappa): 15.9 Hz (../shared/rigs.md). Friction is left out so the
oscillation does not decay.</p>
</html>"));
end GasSpringMass;
