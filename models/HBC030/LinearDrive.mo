within HBC030;
model LinearDrive "The rigs' linear drive: cylinder with the annulus on the supply, 20 kg dead load, stick-slip friction of paper eq. (3)"
  import HydroSim.Units;
  parameter HydroSim.Fluids.Oil oil "Oil";
  parameter Units.Mass m = 20 "Dead load (paper: 20 kg)";
  parameter Units.Acceleration g = 9.81 "Gravity against the lift (paper)";
  parameter Units.Diameter d_P = 0.032 "Piston diameter (paper: 32 mm)";
  parameter Units.Diameter d_R = 0.020 "Rod diameter (paper: 20 mm)";
  parameter Units.Length stroke = 0.2 "Stroke with stiff end stops (assumed 200 mm)";
  parameter Units.Volume V_0A = 1e-9 "Oil volume of chamber A at x = 0 besides the hose (assumed 1 mm3; the hose volume is V_h of the converter or of the HPD)";
  parameter Units.TranslationalDampingConstant d_v = 200 "Viscous friction (paper: 200 N s/m)";
  parameter Units.Force d_c = 100 "Coulomb friction (paper: 100 N)";
  parameter Units.Force r_H = 400 "Stiction force r_H = F_H (paper: 400 N)";
  parameter Units.Velocity v_0 = 0.01 "Stribeck velocity (assumed 0.01 m/s)";
  parameter Units.Position x_start = 0.1 "Initial position (mid-stroke)";
  parameter Units.Pressure p_S = 100e5 "Supply pressure on the annulus (for the initial holding pressure)";
  parameter Units.Pressure p_A_start = (p_S * cylinder.A_2 + m * g) / cylinder.A_1 "Initial pressure of chamber A: the holding pressure (63.4 bar)";
  parameter Boolean fixPressure_A = true "The chamber sets the initial pressure of node A";
  HydroSim.Interfaces.HydraulicPort port_A "Piston chamber";
  HydroSim.Interfaces.HydraulicPort port_B "Annulus chamber (connect to the supply)";
  HydroSim.Interfaces.RealOutput x(unit = "m") "Piston position";
  HydroSim.Interfaces.RealOutput v(unit = "m/s") "Piston velocity";
  HydroSim.Cylinders.CylinderRigidAnnulus cylinder(oil = oil, d_P = d_P, d_R = d_R, stroke = stroke, V_0A = V_0A, p_A_start = p_A_start, fixPressure_A = fixPressure_A) "Differential cylinder, compressible piston chamber, annulus incompressible";
  HydroSim.Mechanics.MassWithStickSlip load(m = m, g = g, s_start = x_start, d_v = d_v, d_c = d_c, r_H = r_H, v_0 = v_0) "Dead load with true stiction";
equation
  connect(port_A, cylinder.port_A);
  connect(port_B, cylinder.port_B);
  connect(cylinder.flange, load.flange_a);
  x = load.s;
  v = load.v;
  annotation(Documentation(info = "<html>
<p>Paper eq. (1)-(3): m v' = p_A A_1 - p_S A_2 - m g - F_F with
F_F = d_v v + sign(v) (d_c + (r_H - d_c) exp(-(v/v_0)^2)) while slipping, and true stiction
(the load sticks at v = 0 while |p_A A_1 - p_B A_2 - m g| &le; r_H;
<code>HydroSim.Mechanics.MassWithStickSlip</code>). The hose inertia is not modelled
separately (the paper folds it into m~ = m + L_p A_1^2; change m for it). Chamber A holds
V_0A + A_1 x of oil; connect the hose volume at port_A (the HBC accumulator's V_h, the
HPD's hose).</p>
</html>"));
end LinearDrive;
