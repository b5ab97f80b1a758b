within HydroSim;
package Cylinders "Hydraulic cylinders with compressible chambers and end stops"
  partial model PartialCylinder "Geometry, piston chamber A, leakage, end stops and the rod flange"
    parameter Units.Diameter d_P = 0.032 "Piston diameter (paper: 32 mm)";
    parameter Units.Diameter d_R = 0.020 "Rod diameter (paper: 20 mm)";
    parameter Units.Length stroke = 0.2 "Stroke: x from 0 (retracted) to stroke (assumed 200 mm)";
    parameter Units.Volume V_0A = 1e-6 "Dead volume of chamber A at x = 0";
    parameter Units.HydraulicConductance G_leak = 0 "Laminar leakage conductance from chamber A to B";
    parameter Units.TranslationalSpringConstant c_stop = 1e8 "Stiffness of the end stops";
    parameter Units.TranslationalDampingConstant d_stop = 1e5 "Damping of the end stops";
    parameter Fluids.Oil oil "Oil properties";
    parameter Units.Pressure p_A_start = 1e5 "Initial pressure of chamber A";
    parameter Boolean fixPressure_A = true "Start chamber A at p_A_start (false: another volume at port_A sets it)";
    parameter Boolean steadyState_A = false "Start chamber A at der(p_A) = 0";
    final parameter Units.Area A_1 = 3.141592653589793 / 4 * d_P ^ 2 "Piston area";
    final parameter Units.Area A_2 = 3.141592653589793 / 4 * (d_P ^ 2 - d_R ^ 2) "Annulus area";
    Interfaces.HydraulicPort port_A "Piston chamber (extends the rod when pressurised)";
    Interfaces.HydraulicPort port_B "Annulus chamber (retracts the rod)";
    Interfaces.Flange flange "Rod end; flange.s is the piston position x";
    Units.Position x "Piston position (0 retracted, stroke extended)";
    Units.Velocity v "Piston velocity der(x)";
    Units.Pressure p_A(start = p_A_start, fixed = fixPressure_A and not steadyState_A) "Pressure in chamber A";
    Units.Pressure p_B "Pressure in chamber B";
    Units.BulkModulus E_A "Effective bulk modulus in chamber A";
    Units.VolumeFlowRate q_leak "Leakage from chamber A to chamber B";
    Units.Force F_hyd "Hydraulic force on the piston, p_A A_1 - p_B A_2";
    Units.Force F_stop "Force of the end stops on the piston (pushes only)";
    Units.Force F "Total force of the cylinder on the rod, in +x";
    Units.PerUnit cavitation_A "1 while p_A < oil.p_cav, else 0";
  initial equation
    if steadyState_A then
      der(p_A) = 0;
    end if;
  equation
    x = flange.s;
    v = der(x);
    E_A = Fluids.effectiveBulkModulus(p_A, oil.E, oil.alpha, oil.p_ref, oil.n_air, oil.p_min);
    cavitation_A = noEvent(if p_A < oil.p_cav then 1 else 0);
    port_A.p = p_A;
    port_B.p = p_B;
    q_leak = G_leak * (p_A - p_B);
    (V_0A + A_1 * x) / E_A * der(p_A) = port_A.q - A_1 * v - q_leak;
    F_hyd = p_A * A_1 - p_B * A_2;
    F_stop = noEvent(if x < 0 then max(0, -c_stop * x - d_stop * v) else 0) + noEvent(if x > stroke then min(0, -c_stop * (x - stroke) - d_stop * v) else 0);
    F = F_hyd + F_stop;
    flange.f = -F;
    annotation(Documentation(info = "<html>
<p>Piston chamber A with volume V_0A + A_1 x and pressure state p_A:
(V_0A + A_1 x)/E dp_A/dt = q_A - A_1 v - q_leak. The force on the rod is
F = p_A A_1 - p_B A_2 + F_stop, applied to the flange (flange.f = -F).</p>
<p>End stops: beyond x &lt; 0 or x &gt; stroke a stiff spring-damper (c_stop, d_stop) acts, but
only pushing the piston back into the stroke: F_stop = max(0, -c x - d v) at the lower and
min(0, -c (x - L) - d v) at the upper stop. It never pulls the piston into the stop, even
while it leaves it quickly. The piston mass belongs to the load (connect a
<code>Mechanics.Mass</code>).</p>
<p>Assumptions: uniform pressure in each chamber, rigid walls, no seal friction (add a
friction element on the flange), laminar leakage. Valid within the stroke and a stop
penetration small against the dead volumes, V_0A/A_1 (1.2 mm for the defaults); the
dead volumes must be positive.</p>
</html>"));
  end PartialCylinder;

  model DifferentialCylinder "Differential cylinder with two compressible chambers"
    extends PartialCylinder(p_B(start = p_B_start, fixed = fixPressure_B and not steadyState_B));
    parameter Units.Volume V_0B = 1e-6 "Dead volume of chamber B at x = stroke";
    parameter Units.Pressure p_B_start = 1e5 "Initial pressure of chamber B";
    parameter Boolean fixPressure_B = true "Start chamber B at p_B_start";
    parameter Boolean steadyState_B = false "Start chamber B at der(p_B) = 0";
    Units.BulkModulus E_B "Effective bulk modulus in chamber B";
    Units.PerUnit cavitation_B "1 while p_B < oil.p_cav, else 0";
  initial equation
    if steadyState_B then
      der(p_B) = 0;
    end if;
  equation
    E_B = Fluids.effectiveBulkModulus(p_B, oil.E, oil.alpha, oil.p_ref, oil.n_air, oil.p_min);
    cavitation_B = noEvent(if p_B < oil.p_cav then 1 else 0);
    (V_0B + A_2 * (stroke - x)) / E_B * der(p_B) = port_B.q + A_2 * v + q_leak;
    annotation(Documentation(info = "<html>
<p>Both chambers are compressible. Annulus chamber B has the volume V_0B + A_2 (stroke - x):
(V_0B + A_2 (L - x))/E dp_B/dt = q_B + A_2 v + q_leak. See <code>PartialCylinder</code> for
chamber A, the force and the end stops. Defaults: the cylinder of the rigs (d_P = 32 mm,
d_R = 20 mm, A_1 = 8.04 cm2, A_2 = 4.90 cm2, 200 mm stroke assumed).</p>
</html>"));
  end DifferentialCylinder;

  model CylinderRigidAnnulus "Differential cylinder, compressible piston chamber, incompressible annulus (paper rig)"
    extends PartialCylinder;
  equation
    port_B.q = -A_2 * v - q_leak;
    annotation(Documentation(info = "<html>
<p>The annulus chamber B is taken incompressible: it passes q_B = -A_2 v - q_leak to
port_B, whose pressure is set from outside. This is the paper's drive, whose annulus is
permanently connected to the supply p_S (connect port_B to a pressure source; the flow into
the supply is then counted). Chamber A is compressible as in <code>PartialCylinder</code>.</p>
</html>"));
  end CylinderRigidAnnulus;

  model CushionedCylinder "Differential cylinder with end-of-stroke cushioning throttles at both ports"
    parameter Units.Diameter d_P = 0.032 "Piston diameter (paper: 32 mm)";
    parameter Units.Diameter d_R = 0.020 "Rod diameter (paper: 20 mm)";
    parameter Units.Length stroke = 0.2 "Stroke: x from 0 (retracted) to stroke";
    parameter Units.Volume V_0A = 1e-6 "Dead volume of chamber A at x = 0";
    parameter Units.Volume V_0B = 1e-6 "Dead volume of chamber B at x = stroke";
    parameter Units.Length l_c = 0.02 "Cushion length at each end";
    parameter Units.VolumeFlowRate Q_open = 20 / 60000 "Port flow at dp_N outside the cushion (and through the inflow check valve)";
    parameter Units.VolumeFlowRate Q_cushion = 0.5 / 60000 "Outflow at dp_N at the very end of the stroke (cushion throttle)";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop of Q_open and Q_cushion";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    parameter Units.HydraulicConductance G_leak = 0 "Laminar leakage conductance from chamber A to B";
    parameter Units.TranslationalSpringConstant c_stop = 1e8 "Stiffness of the end stops";
    parameter Units.TranslationalDampingConstant d_stop = 1e5 "Damping of the end stops";
    parameter Fluids.Oil oil "Oil properties";
    parameter Units.Pressure p_A_start = 1e5 "Initial pressure of chamber A";
    parameter Units.Pressure p_B_start = 1e5 "Initial pressure of chamber B";
    final parameter Units.Area A_1 = 3.141592653589793 / 4 * d_P ^ 2 "Piston area";
    final parameter Units.Area A_2 = 3.141592653589793 / 4 * (d_P ^ 2 - d_R ^ 2) "Annulus area";
    final parameter Real K_o(unit = "m3/(s.Pa(1/2))") = Q_open / sqrt(dp_N) "Flow coefficient of a port outside the cushion";
    final parameter Real K_c(unit = "m3/(s.Pa(1/2))") = Q_cushion / sqrt(dp_N) "Flow coefficient of the cushion throttle";
    Interfaces.HydraulicPort port_A "Piston chamber port";
    Interfaces.HydraulicPort port_B "Annulus chamber port";
    Interfaces.Flange flange "Rod end; flange.s is the piston position x";
    Units.Position x "Piston position";
    Units.Velocity v "Piston velocity";
    Units.Pressure p_A(start = p_A_start, fixed = true) "Pressure in chamber A";
    Units.Pressure p_B(start = p_B_start, fixed = true) "Pressure in chamber B";
    Units.BulkModulus E_A "Effective bulk modulus in chamber A";
    Units.BulkModulus E_B "Effective bulk modulus in chamber B";
    Real K_A(unit = "m3/(s.Pa(1/2))") "Flow coefficient of port A now";
    Real K_B(unit = "m3/(s.Pa(1/2))") "Flow coefficient of port B now";
    Units.VolumeFlowRate q_leak "Leakage from chamber A to chamber B";
    Units.Force F_stop "Force of the end stops on the piston (pushes only)";
    Units.Force F "Total force of the cylinder on the rod, in +x";
  equation
    x = flange.s;
    v = der(x);
    E_A = Fluids.effectiveBulkModulus(p_A, oil.E, oil.alpha, oil.p_ref, oil.n_air, oil.p_min);
    E_B = Fluids.effectiveBulkModulus(p_B, oil.E, oil.alpha, oil.p_ref, oil.n_air, oil.p_min);
    K_A = noEvent(if port_A.p > p_A then K_o else K_c + (K_o - K_c) * max(0, min(1, x / l_c)));
    K_B = noEvent(if port_B.p > p_B then K_o else K_c + (K_o - K_c) * max(0, min(1, (stroke - x) / l_c)));
    port_A.q = K_A * Restrictions.regRoot(port_A.p - p_A, dp_tr);
    port_B.q = K_B * Restrictions.regRoot(port_B.p - p_B, dp_tr);
    q_leak = G_leak * (p_A - p_B);
    (V_0A + A_1 * x) / E_A * der(p_A) = port_A.q - A_1 * v - q_leak;
    (V_0B + A_2 * (stroke - x)) / E_B * der(p_B) = port_B.q + A_2 * v + q_leak;
    F_stop = noEvent(if x < 0 then max(0, -c_stop * x - d_stop * v) else 0) + noEvent(if x > stroke then min(0, -c_stop * (x - stroke) - d_stop * v) else 0);
    F = p_A * A_1 - p_B * A_2 + F_stop;
    flange.f = -F;
    annotation(Documentation(info = "<html>
<p>As <code>DifferentialCylinder</code> (chamber volumes V_0 + A x, push-only end stops), but
each port reaches its chamber through a cushion: the outflow passes an orifice
q = K sign(dp) sqrt(|dp|) (regularised) whose coefficient falls linearly from K_o (Q_open
at dp_N) to K_c (Q_cushion at dp_N) over the last l_c of the stroke towards that port's
end, K_A = K_c + (K_o - K_c) clamp(x/l_c, 0, 1) and K_B likewise with stroke - x. The
inflow into a chamber bypasses the cushion through an ideal check valve (K_o), so the
piston starts out of the end freely. The pressure built in the trapped chamber brakes the
piston before it reaches the stop. The ports are therefore resistive: connect them to
pressure sources or volumes. Assumptions: linear cushion opening (a tapered spear), ideal
bypass check valve, no separate cushion volume.</p>
</html>"));
  end CushionedCylinder;

  annotation(Documentation(info = "<html>
<p>Cylinders are capacitive at their compressible chambers; a volume or accumulator connected
at the same port must set <code>fixPressure = false</code> (or the cylinder
<code>fixPressure_A = false</code>).</p>
</html>"));
end Cylinders;
