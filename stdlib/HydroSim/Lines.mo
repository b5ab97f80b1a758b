within HydroSim;
package Lines "Pipes and hoses: lumped inertance and segmented lines"
  model InertancePipe "Rigid pipe: fluid inertia and laminar friction (no compliance)"
    extends Interfaces.PartialTwoPort(q(start = q_start, fixed = true));
    parameter Units.Length l = 1.15 "Pipe length (paper: 1.15 m)";
    parameter Units.Diameter d = 3e-3 "Inner diameter (paper: 3 mm)";
    parameter Units.VolumeFlowRate q_start = 0 "Initial flow";
    parameter Fluids.Oil oil "Oil properties";
    final parameter Units.Area A = 3.141592653589793 / 4 * d ^ 2 "Cross-section";
    final parameter Units.Inertance L = oil.rho * l / A "Inertance rho l / A";
    final parameter Units.HydraulicResistance R = 128 * oil.rho * oil.nu * l / (3.141592653589793 * d ^ 4) "Laminar (Hagen-Poiseuille) resistance 128 mu l/(pi d^4)";
    Real Re(unit = "1") "Reynolds number |v| d / nu of the mean velocity";
  equation
    L * der(q) = dp - R * q;
    Re = abs(q) / A * d / oil.nu;
    annotation(Documentation(info = "<html>
<p>Momentum balance of the oil column of a rigid pipe: L dq/dt = p_a - p_b - R q, with the
inertance L = rho l / A and the Hagen-Poiseuille resistance R = 128 mu l/(pi d^4),
mu = rho nu. For the HBC inertance pipe (1.15 m, 3 mm, rigs oil) L = 1.42e8 kg/m4 and
R = 7.55e9 Pa s/m3, so L/R = 18.8 ms. Assumptions: incompressible oil in the pipe (the compliance belongs to
the volumes at its ends, so connect it between two capacitive components), fully developed
laminar friction at every instant (no frequency-dependent friction). Valid while the
Reynolds number <code>Re</code> stays below ~2300 and the frequencies of interest are well
below the first organ-pipe mode c/(2 l) (about 550 Hz for the HBC pipe).</p>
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
    parameter Fluids.Oil oil "Oil properties";
    final parameter Units.Area A = 3.141592653589793 / 4 * d ^ 2 "Cross-section";
    final parameter Units.Inertance L_seg = oil.rho * l / n / A "Inertance of one segment";
    final parameter Units.HydraulicResistance R_seg = 128 * oil.rho * oil.nu * (l / n) / (3.141592653589793 * d ^ 4) "Laminar resistance of one segment";
    final parameter Units.Volume V_node = A * l / (n - 1) "Oil volume of one inner node (the whole line volume over n - 1 nodes)";
    Units.VolumeFlowRate q_seg[n](each start = q_start, each fixed = true) "Flow in each segment, a to b";
    Units.Pressure p_node[n - 1](each start = p_start, each fixed = true) "Pressure of each inner node";
  equation
    L_seg * der(q_seg[1]) = port_a.p - p_node[1] - R_seg * q_seg[1];
    for i in 2:n - 1 loop
      L_seg * der(q_seg[i]) = p_node[i - 1] - p_node[i] - R_seg * q_seg[i];
    end for;
    L_seg * der(q_seg[n]) = p_node[n - 1] - port_b.p - R_seg * q_seg[n];
    for i in 1:n - 1 loop
      V_node / Fluids.effectiveBulkModulus(p_node[i], oil.E, oil.alpha, oil.p_ref, oil.n_air, oil.p_min) * der(p_node[i]) = q_seg[i] - q_seg[i + 1];
    end for;
    port_a.q = q_seg[1];
    port_b.q = -q_seg[n];
    annotation(Documentation(info = "<html>
<p>A line of length l split into n segments of length l/n, each with inertance
rho (l/n)/A and laminar resistance 128 mu (l/n)/(pi d^4); between segments n - 1 nodes share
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
