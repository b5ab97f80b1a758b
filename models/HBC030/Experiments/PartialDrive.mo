within HBC030.Experiments;
partial model PartialDrive "The HBC linear drive of paper Fig. 10 with the P-controller of Fig. 12; the reference x_ref comes from the extending class"
  import HydroSim.Units;
  parameter HydroSim.Fluids.Oil oil "Oil of the whole rig";
  parameter Units.Pressure p_S = 100e5 "Supply pressure (paper: 100 bar)";
  parameter Units.Pressure p_T = 8e5 "Tank pressure (paper: 8 bar, pressure relief valve)";
  parameter Real K_P(unit = "1/m") = 100 "P-gain: duty ratio per metre of position error (found by GainStep, see docs/rigs.md)";
  parameter Units.Position x_start = 0.1 "Initial position of the load";
  parameter Units.Pressure p_hold = (p_S * drive.cylinder.A_2 + drive.m * drive.g) / drive.cylinder.A_1 "Holding pressure (63.4 bar)";
  HydroSim.Sources.PressureSource supply(p = p_S) "Constant-pressure supply";
  HydroSim.Sources.Tank tank(p = p_T) "Tank line";
  HydroSim.Sensors.EnergyMeter energy "Supply energy: the integral of p_S Q_S (annulus flow included, flow back counts negative)";
  Converter hbc(oil = oil, p_0_start = p_hold, p_A_start = p_hold) "The HBC030 in the signed mode";
  HBC030.LinearDrive drive(oil = oil, p_S = p_S, x_start = x_start) "Cylinder, dead load and stick-slip friction";
  PController controller(K_P = K_P) "kappa = clamp(K_P (x_ref - x), -1, 1)";
  HydroSim.Interfaces.RealOutput x_ref(unit = "m") "Reference position";
  Units.Pressure p_A = hbc.A.p "Pressure at node A (accumulator and piston chamber)";
  Units.Pressure p_0 = hbc.node0.p "Pressure at node 0";
  Units.Position x = drive.x "Load position";
  Units.Velocity v = drive.v "Load velocity";
  Units.Pressure p_min_nodes = min(p_A, p_0) "Lowest node pressure now (cavitation indicator)";
equation
  connect(supply.port, energy.port_a);
  connect(energy.port_b, hbc.S);
  connect(energy.port_b, drive.port_B);
  connect(hbc.T, tank.port);
  connect(hbc.A, drive.port_A);
  connect(x_ref, controller.x_ref);
  connect(drive.x, controller.x);
  connect(controller.y, hbc.kappa);
  annotation(Documentation(info = "<html>
<p>Supply S (100 bar) feeds the converter and the annulus of the cylinder through one energy
meter, so <code>energy.W</code> is the integral of p_S Q_S with the net supply flow. The
converter output A is the piston chamber; the drive's chamber sets the initial pressure
(the holding pressure) and the load starts stuck at x_start.</p>
</html>"));
end PartialDrive;
