within HydroSim;
package Volumes "Compressible oil volumes and gas-loaded accumulators"
  partial model PartialPressureState "Pressure state of a node: initialization, effective bulk modulus, cavitation indicator"
    parameter Fluids.Oil oil "Oil properties";
    parameter Units.Pressure p_start = 1e5 "Initial pressure (used when fixPressure and not steadyState)";
    parameter Boolean fixPressure = true "Start at p = p_start; false: another volume at the same node sets the pressure";
    parameter Boolean steadyState = false "Start at steady state der(p) = 0 (overrides fixPressure)";
    Units.Pressure p(start = p_start, fixed = fixPressure and not steadyState) "Absolute pressure of the oil";
    Units.BulkModulus E_eff "Effective bulk modulus of the oil at p";
    Units.PerUnit cavitation "Cavitation indicator: 1 while p < oil.p_cav, else 0";
  initial equation
    if steadyState then
      der(p) = 0;
    end if;
  equation
    E_eff = Fluids.effectiveBulkModulus(p, oil.E, oil.alpha, oil.p_ref, oil.n_air, oil.p_min);
    cavitation = noEvent(if p < oil.p_cav then 1 else 0);
    annotation(Documentation(info = "<html>
<p>The pressure p is a state. Initialization: p = p_start (default), der(p) = 0
(<code>steadyState = true</code>), or nothing (<code>fixPressure = false</code>) when several
capacitive components share one node: their pressures are then one variable and exactly one
of them may set it. E_eff is the oil modulus with entrained air
(<code>Fluids.effectiveBulkModulus</code>), which keeps p above zero when the oil carries air.
The indicator <code>cavitation</code> is 1 while p &lt; oil.p_cav, so results show where the
pressure came near zero.</p>
</html>"));
  end PartialPressureState;

  model Volume "Constant volume of compressible oil"
    extends PartialPressureState;
    parameter Units.Volume V = 1e-5 "Oil volume (default 10 cm3)";
    Interfaces.HydraulicPort port "Connection (connect as many lines as needed)";
    Units.HydraulicCapacitance C "Hydraulic capacitance V/E_eff";
  equation
    assert(V > 0, "Volume: the oil volume V must be positive");
    port.p = p;
    C = V / E_eff;
    C * der(p) = port.q;
    annotation(Documentation(info = "<html>
<p>Mass balance of a rigid volume of oil: (V/E_eff) dp/dt = q, the sum of the flows into the
port. With oil.alpha = 0, E_eff = E (1.4e9 Pa by default), and the time constant of a
volume charged through a laminar conductance G is V/(E G). Assumptions: uniform pressure,
rigid walls, isothermal. A very small V makes the system stiff (0.5 cm3 at 1.4e9 Pa is a
capacitance of 3.6e-16 m3/Pa).</p>
</html>"));
  end Volume;

  model PistonAccumulator "Gas-loaded piston accumulator, polytropic gas (paper eq. (1)), with its port oil volume"
    extends PartialPressureState(p_start = 40e5);
    parameter Units.Volume V_A = 0.04e-3 "Total accumulator volume (paper: 0.04 l)";
    parameter Units.Pressure p_0G = 40e5 "Gas pre-charge pressure (assumed 40 bar)";
    parameter Real kappa(unit = "1", min = 1) = 1.4 "Polytropic exponent of the gas (assumed 1.4)";
    parameter Units.Volume V_oil = 1e-6 "Oil volume outside the gas chamber: port, fittings, hose (> 0; rigs: 10 cm3)";
    parameter Units.Volume V_G_min = 0.1 * V_A "Gas volume with the piston on its gas-side stop: full (assumed 10 % of V_A)";
    final parameter Units.Pressure p_full = p_0G * (V_A / V_G_min) ^ kappa "Pressure at which the accumulator is full, p_0G (V_A/V_G_min)^kappa";
    Interfaces.HydraulicPort port "Oil connection";
    Units.Volume V_G "Gas volume";
    Units.Volume V_stored "Oil volume stored in the accumulator, V_A - V_G";
    Units.HydraulicCapacitance C "Total capacitance: gas, oil in the accumulator and V_oil";
    Units.PerUnit empty "1 while p <= p_0G (piston on its stop, no oil stored), else 0";
    Units.PerUnit full "1 while p >= p_full (piston on its gas-side stop, the gas no longer compressed), else 0";
  equation
    assert(V_oil > 0, "PistonAccumulator: V_oil must be positive (it is the only capacitance below the pre-charge)");
    assert(V_G_min > 0 and V_G_min < V_A, "PistonAccumulator: V_G_min must lie between 0 and V_A");
    port.p = p;
    V_G = noEvent(if p >= p_full then V_G_min elseif p > p_0G then V_A * (p_0G / p) ^ (1 / kappa) else V_A);
    V_stored = V_A - V_G;
    empty = noEvent(if p > p_0G then 0 else 1);
    full = noEvent(if p >= p_full then 1 else 0);
    C = noEvent(if p >= p_full then 0 elseif p > p_0G then V_G / (kappa * p) else 0) + (V_A - V_G) / E_eff + V_oil / E_eff;
    C * der(p) = port.q;
    annotation(Documentation(info = "<html>
<p>The gas (pre-charged to p_0G at the full volume V_A) follows the polytropic law
p V_G^kappa = p_0G V_A^kappa once the oil pressure exceeds p_0G, so
V_G = V_A (p_0G/p)^(1/kappa). The oil in the accumulator, V_A - V_G, and in the port volume
V_oil is compressible. The capacitance is</p>
<pre>  C = (V_A - V_G_min)/E + V_oil/E,                  p &ge; p_full (full)
  C = V_G/(kappa p) + (V_A - V_G)/E + V_oil/E,      p_0G &lt; p &lt; p_full
  C = V_oil/E,                                      p &le; p_0G (empty)</pre>
<p>and C dp/dt = q. Above the pre-charge the accumulator part equals the paper's eq. (1)
denominator, V_A (1 + (E/(kappa p) - 1)(p_0G/p)^(1/kappa)) / E. Below the pre-charge the
piston rests on its stop, the accumulator holds no oil and only V_oil remains (the formula
of eq. (1) must not be used there); V_oil must therefore be positive. At the other end the piston
reaches its gas-side stop when the gas is compressed to V_G_min, at
p_full = p_0G (V_A/V_G_min)^kappa (1000 bar for the defaults, V_G_min = 0.1 V_A): above it
the accumulator is full (<code>full</code> = 1), the gas volume stays V_G_min and only the
oil is compressible, so the pressure rises with the oil stiffness alone. The capacitance jumps
at p = p_0G from V_oil/E to V_A/(kappa p_0G) + V_oil/E and at p_full down by
V_G_min/(kappa p_full) (no event is generated; the step control resolves it). Assumptions: massless frictionless piston, polytropic gas with a
constant exponent (1 isothermal for slow, 1.4 adiabatic for fast processes), uniform
pressure. Defaults: HBC rig (paper V_A = 0.04 l; p_0G = 40 bar and kappa = 1.4 assumed).</p>
</html>"));
  end PistonAccumulator;

  model BladderAccumulator "Gas-loaded bladder accumulator, polytropic gas, with its port oil volume"
    extends PistonAccumulator(V_A = 0.16e-3, p_0G = 40e5, kappa = 1.4);
    annotation(Documentation(info = "<html>
<p>The same gas and oil law as <code>PistonAccumulator</code>: above the pre-charge
p V_G^kappa = p_0G V_A^kappa, below it the bladder lies against the poppet valve and the
accumulator is empty, leaving only V_oil. A bladder has no piston friction or mass, which
the piston model neglects as well, so the two differ only in their defaults (here
0.16 l). Choose kappa near 1 for slow (isothermal) and 1.4 for fast (adiabatic) cycles.</p>
</html>"));
  end BladderAccumulator;

  annotation(Documentation(info = "<html>
<p>Capacitive components: each owns the pressure of its node as a state. Several may share a
node if all but one set <code>fixPressure = false</code>.</p>
</html>"));
end Volumes;
