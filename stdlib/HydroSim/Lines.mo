within HydroSim;
package Lines "Pipes and hoses: lumped inertance, segmented and transmission lines"
  model InertancePipe "Rigid pipe: fluid inertia and laminar (optionally Blasius turbulent) friction, no compliance"
    extends Interfaces.PartialTwoPort(q(start = q_start, fixed = true));
    parameter Units.Length l = 1.15 "Pipe length (paper: 1.15 m)";
    parameter Units.Diameter d = 3e-3 "Inner diameter (paper: 3 mm)";
    parameter Units.VolumeFlowRate q_start = 0 "Initial flow";
    parameter Boolean turbulent = false "Use the Blasius friction factor where it exceeds the laminar one (Re above 1188)";
    parameter Fluids.Oil oil "Oil properties";
    final parameter Units.Area A = 3.141592653589793 / 4 * d ^ 2 "Cross-section";
    final parameter Units.Inertance L = oil.rho * l / A "Inertance rho l / A";
    final parameter Units.HydraulicResistance R = 128 * oil.rho * oil.nu * l / (3.141592653589793 * d ^ 4) "Laminar (Hagen-Poiseuille) resistance 128 mu l/(pi d^4)";
    final parameter Real Re_c(unit = "1") = (64 / 0.3164) ^ (4 / 3) "Reynolds number where the Blasius and laminar friction factors meet (1188)";
    Real Re(unit = "1") "Reynolds number |v| d / nu of the mean velocity";
    Real f_turb(unit = "1") "Friction relative to laminar: lambda/lambda_laminar = max(1, 0.3164 Re^0.75/64) when turbulent";
    Units.PressureDifference dp_f "Friction pressure drop";
  equation
    Re = abs(q) / A * d / oil.nu;
    f_turb = noEvent(if turbulent and Re > Re_c then 0.3164 * Re ^ 0.75 / 64 else 1);
    dp_f = R * q * f_turb;
    L * der(q) = dp - dp_f;
    annotation(Documentation(info = "<html>
<p>Momentum balance of the oil column of a rigid pipe: L dq/dt = p_a - p_b - dp_f, with the
inertance L = rho l / A and the friction dp_f = R q f_turb, R = 128 mu l/(pi d^4) the
Hagen-Poiseuille resistance (mu = rho nu). For the HBC inertance pipe (1.15 m, 3 mm, rigs
oil) L = 1.42e8 kg/m4 and R = 7.55e9 Pa s/m3, so L/R = 18.8 ms.</p>
<p>Laminar (default): f_turb = 1. With <code>turbulent = true</code> the Darcy factor is the
larger of 64/Re and Blasius 0.3164 Re^-0.25, i.e. f_turb = max(1, 0.3164 Re^0.75/64); they
meet at Re_c = (64/0.3164)^(4/3) = 1188, so dp_f is continuous (its slope jumps there).
Blasius is valid for smooth pipes up to Re ~ 1e5; the transition region 2000-4000 is not
modelled separately. The rigs' ripple peaks reach Re ~ 3300.</p>
<p>Assumptions: incompressible oil in the pipe (the compliance belongs to the volumes at its
ends, so connect it between two capacitive components), quasi-steady friction (no
frequency-dependent friction). Valid for frequencies well below the first organ-pipe mode
c/(2 l) (about 550 Hz for the HBC pipe); above, use <code>SegmentedLine</code>.</p>
</html>"));
  end InertancePipe;

  model SegmentedLine "Line of n inertance segments and n-1 compressible inner nodes"
    extends Interfaces.PartialLine;
    parameter Integer n(min = 2) = 5 "Number of inertance segments";
    parameter Units.Length l = 1.15 "Line length";
    parameter Units.Diameter d = 3e-3 "Inner diameter";
    parameter Units.Pressure p_start = 1e5 "Initial pressure of the inner nodes";
    parameter Units.VolumeFlowRate q_start = 0 "Initial flow in every segment";
    parameter Boolean turbulent = false "Use the Blasius friction factor where it exceeds the laminar one (Re above 1188)";
    parameter Fluids.Oil oil "Oil properties";
    final parameter Units.Area A = 3.141592653589793 / 4 * d ^ 2 "Cross-section";
    final parameter Units.Inertance L_seg = oil.rho * l / n / A "Inertance of one segment";
    final parameter Units.HydraulicResistance R_seg = 128 * oil.rho * oil.nu * (l / n) / (3.141592653589793 * d ^ 4) "Laminar resistance of one segment";
    final parameter Units.Volume V_node = A * l / (n - 1) "Oil volume of one inner node (the whole line volume over n - 1 nodes)";
    final parameter Real Re_c(unit = "1") = (64 / 0.3164) ^ (4 / 3) "Reynolds number where the Blasius and laminar friction factors meet (1188)";
    Units.VolumeFlowRate q_seg[n](each start = q_start, each fixed = true) "Flow in each segment, a to b";
    Units.Pressure p_node[n - 1](each start = p_start, each fixed = true) "Pressure of each inner node";
    Real Re[n](each unit = "1") "Reynolds number of each segment";
    Units.PressureDifference dp_f[n] "Friction pressure drop of each segment";
  equation
    for i in 1:n loop
      Re[i] = abs(q_seg[i]) / A * d / oil.nu;
      dp_f[i] = R_seg * q_seg[i] * noEvent(if turbulent and Re[i] > Re_c then 0.3164 * Re[i] ^ 0.75 / 64 else 1);
    end for;
    L_seg * der(q_seg[1]) = port_a.p - p_node[1] - dp_f[1];
    for i in 2:n - 1 loop
      L_seg * der(q_seg[i]) = p_node[i - 1] - p_node[i] - dp_f[i];
    end for;
    L_seg * der(q_seg[n]) = p_node[n - 1] - port_b.p - dp_f[n];
    for i in 1:n - 1 loop
      V_node / Fluids.effectiveBulkModulus(p_node[i], oil.E, oil.alpha, oil.p_ref, oil.n_air, oil.p_min) * der(p_node[i]) = q_seg[i] - q_seg[i + 1];
    end for;
    port_a.q = q_seg[1];
    port_b.q = -q_seg[n];
    annotation(Documentation(info = "<html>
<p>A line of length l split into n segments of length l/n, each with inertance
rho (l/n)/A and the friction of <code>InertancePipe</code> (laminar resistance
128 mu (l/n)/(pi d^4), with <code>turbulent = true</code> the Blasius factor where larger); between segments n - 1 nodes share
the whole line volume A l, each V = A l/(n - 1), with dp/dt = E_eff/V (q_in - q_out). Both
ends are inertive, so the line connects two capacitive components exactly as
<code>InertancePipe</code> does (the flow at port_b is that of the last segment, and the
interface is the same). The wave speed of the chain tends to c = sqrt(E/rho) as n grows;
its lowest modes are accurate when n is several times the mode number. With n = 1 it would
reduce to <code>InertancePipe</code>, which is why n starts at 2. port_a.q = q_seg[1] and
port_b.q = -q_seg[n]: the line stores oil, so the two port flows differ while the inner
pressures change.</p>
</html>"));
  end SegmentedLine;

  model TLMLine "Transmission line by the method of characteristics: wave delay l/c, characteristic impedance, lumped laminar friction"
    extends Interfaces.PartialLine;
    parameter Units.Length l = 1.15 "Line length (paper: 1.15 m)";
    parameter Units.Diameter d = 3e-3 "Inner diameter (paper: 3 mm)";
    parameter Boolean friction = true "Lumped laminar (Hagen-Poiseuille) friction, half at each end; false: lossless";
    parameter Fluids.Oil oil "Oil properties (E of the air-free oil sets the wave speed)";
    final parameter Units.Area A = 3.141592653589793 / 4 * d ^ 2 "Cross-section";
    final parameter Units.Velocity c = sqrt(oil.E / oil.rho) "Wave speed sqrt(E/rho) (rigid wall)";
    final parameter Units.Time T = l / c "Wave travel time l/c";
    final parameter Units.HydraulicResistance Z = oil.rho * c / A "Characteristic impedance rho c/A";
    final parameter Units.HydraulicResistance R = if friction then 128 * oil.rho * oil.nu * l / (3.141592653589793 * d ^ 4) else 0 "Lumped laminar resistance 128 mu l/(pi d^4) (0 when lossless)";
    Units.Pressure c_a "Characteristic arriving at end a: the wave sent from b a time T ago";
    Units.Pressure c_b "Characteristic arriving at end b: the wave sent from a a time T ago";
  equation
    assert(l > 0 and d > 0, "TLMLine: l and d must be positive");
    c_a = delay(port_b.p + (Z - R / 2) * port_b.q, T);
    c_b = delay(port_a.p + (Z - R / 2) * port_a.q, T);
    port_a.p - (Z + R / 2) * port_a.q = c_a;
    port_b.p - (Z + R / 2) * port_b.q = c_b;
    annotation(Documentation(info = "<html>
<p>One-dimensional linear wave propagation in a rigid pipe, solved exactly by the method of
characteristics (the transmission line element of Hopsan / Krus): along x - c t the quantity
p + Z u is constant, along x + c t the quantity p - Z u, with the wave speed
c = sqrt(E/rho), the characteristic impedance Z = rho c/A and u the volume flow in +x. With
the port flows positive into the line (q_a = u at a, q_b = -u at b) and the travel time
T = l/c this is, with <code>delay()</code>,</p>
<pre>  p_a - (Z + R/2) q_a = delay(p_b + (Z - R/2) q_b, T)
  p_b - (Z + R/2) q_b = delay(p_a + (Z - R/2) q_a, T)</pre>
<p>R is the laminar resistance 128 mu l/(pi d^4) of the whole line, lumped as R/2 in series
at each end of a lossless line (R = 0 with <code>friction = false</code>). In steady flow
q_a = -q_b = q the equations give p_a - p_b = R q, the Hagen-Poiseuille drop. A valve
closing fast at end b raises its pressure by the Joukowsky surge Z q_0 (lossless; with
friction (Z - R/2) q_0 above the supply, i.e. Z q_0 + R q_0/2 above the flowing pressure),
which travels to a and back in 2T: the water hammer period is 4T against a stiff supply.
For the HBC pipe (1.15 m, 3 mm, rigs oil): c = 1269 m/s, T = 0.906 ms, Z = 1.56e11 Pa s/m3,
R = 7.55e9 Pa s/m3.</p>
<p>Both ends are resistive (p = c + Z q): the line can end at a pressure source, a volume, a
valve or an orifice, and it takes the place of <code>InertancePipe</code> or
<code>SegmentedLine</code> with the same ports. Start: before t0 + T <code>delay()</code>
returns the value at the start, so the line starts in steady state with the flow the ends
set (at rest when the end pressures are equal). A lossless line between two volumes leaves
that flow undetermined at the start (p_a = p_b for any q): give it friction or a
restriction at one end.</p>
<p>Numerics: a jump of a wave (a valve closed by a step, an event) leaves the line exactly T
later, as an event. A continuous change is stored at the solver's accepted steps and
interpolated linearly, and the steps are only bounded by T, so a fast continuous front is
smeared: a closure ramp of 0.1 ms in the HBC pipe came back after 2T spread over about
0.26 ms and starting 0.07 ms early. Close valves by a step when the wave front matters.</p>
<p>Assumptions: linear acoustics (small pressure changes against E, Mach number small),
rigid wall, air-free oil modulus, friction lumped and quasi-steady (no frequency-dependent
friction, no distributed attenuation of the wave fronts); valid while R is small against Z
(R/Z = 0.05 for the HBC pipe) and the flow is laminar. Cavitation inside the line is not
modelled.</p>
</html>"));
  end TLMLine;

  annotation(Documentation(info = "<html>
<p>Line models with one two-port interface, <code>Interfaces.PartialLine</code> (port_a,
port_b): a lumped inertance pipe, a chain of n segments, and the transmission line by the
method of characteristics with <code>delay()</code> (<code>TLMLine</code>). A circuit
declares its line <code>replaceable ... constrainedby Interfaces.PartialLine</code> and
swaps it by <code>redeclare</code> (<code>Examples.LinesInterchanged</code>).</p>
</html>"));
end Lines;
