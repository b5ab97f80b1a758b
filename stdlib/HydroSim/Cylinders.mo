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

  annotation(Documentation(info = "<html>
<p>Cylinders are capacitive at their compressible chambers; a volume or accumulator connected
at the same port must set <code>fixPressure = false</code> (or the cylinder
<code>fixPressure_A = false</code>).</p>
</html>"));
end Cylinders;
