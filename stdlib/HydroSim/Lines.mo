within HydroSim;
package Lines "Pipes and hoses: lumped inertance and segmented lines"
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
    Interfaces.HydraulicPort_a port_a "End a";
    Interfaces.HydraulicPort_b port_b "End b";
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

  annotation(Documentation(info = "<html>
<p>Line models with one two-port interface: a lumped inertance pipe and a chain of n
segments. (The transmission line by the method of characteristics follows with the event
and delay work.)</p>
</html>"));
end Lines;
