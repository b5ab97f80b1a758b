within HPD.Experiments;
partial model PartialDrive "HPD of paper Fig. 11 with the P-controller; the reference x_ref comes from the extending class"
  import HydroSim.Units;
  parameter HydroSim.Fluids.Oil oil "Oil of the whole rig";
  parameter Units.Pressure p_S = 100e5 "Supply pressure (paper: 100 bar)";
  parameter Units.Pressure p_T = 8e5 "Tank pressure (paper: 8 bar)";
  parameter Real K_P(unit = "1/m") = 80 "P-gain: spool stroke per metre of position error (found by GainStep, see docs/rigs.md)";
  parameter Units.Position x_start = 0.1 "Initial position of the load";
  parameter Units.Volume V_h = 50e-6 "Hose volume between valve and piston chamber (assumed 50 cm3)";
  parameter Units.VolumeFlowRate Q_N = 10 / 60000 "Valve flow per metering edge at full stroke and 5 bar (assumed 10 l/min)";
  parameter Units.Frequency f_c = 30 "Cut-off frequency of the spool PT2 (paper: 30 Hz)";
  parameter Units.DampingRatio D = 0.7 "Damping ratio of the spool PT2 (assumed)";
  parameter Units.VolumeFlowRate Q_leak = 0.2 / 60000 "Laminar leakage per edge at 100 bar (assumed 0.2 l/min)";
  parameter Units.Pressure p_hold = (p_S * drive.cylinder.A_2 + drive.m * drive.g) / drive.cylinder.A_1 "Holding pressure (63.4 bar)";
  HydroSim.Sources.PressureSource supply(p = p_S) "Constant-pressure supply";
  HydroSim.Sources.Tank tank(p = p_T) "Tank line";
  HydroSim.Sensors.EnergyMeter energy "Supply energy: the integral of p_S Q_S (annulus flow included)";
  HydroSim.Valves.ProportionalValve33 valve(Q_N = Q_N, f_c = f_c, D = D, Q_leak = Q_leak) "Zero-lapped 3/3 proportional valve with leakage";
  HBC030.LinearDrive drive(oil = oil, p_S = p_S, x_start = x_start, V_0A = V_h) "Cylinder, dead load and stick-slip friction; chamber A holds the hose volume";
  HBC030.PController controller(K_P = K_P) "y = clamp(K_P (x_ref - x), -1, 1)";
  HydroSim.Interfaces.RealOutput x_ref(unit = "m") "Reference position";
  Units.Pressure p_A = drive.port_A.p "Pressure in the piston chamber";
  Units.Position x = drive.x "Load position";
  Units.Velocity v = drive.v "Load velocity";
  Units.Pressure p_min_nodes = p_A "Lowest node pressure now (cavitation indicator)";
equation
  connect(supply.port, energy.port_a);
  connect(energy.port_b, valve.port_P);
  connect(energy.port_b, drive.port_B);
  connect(valve.port_T, tank.port);
  connect(valve.port_A, drive.port_A);
  connect(x_ref, controller.x_ref);
  connect(drive.x, controller.x);
  connect(controller.y, valve.command);
  annotation(Documentation(info = "<html>
<p>Supply S feeds the valve and the annulus through one energy meter
(<code>energy.W</code> = integral of p_S Q_S). The chamber starts at the holding pressure
with the load stuck at x_start. At rest the leakage of both edges flows from S to T
through the chamber node, so the HPD takes energy even when it holds the load.</p>
</html>"));
end PartialDrive;
