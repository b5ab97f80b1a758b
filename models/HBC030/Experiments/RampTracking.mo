within HBC030.Experiments;
model RampTracking "HBC with the P-controller: extend, hold, retract at 70 mm/s (paper Fig. 9)"
  extends PartialDrive(x_start = x_low);
  parameter HydroSim.Units.Position x_low = 0.05 "Retracted position of the trajectory (assumed)";
  parameter HydroSim.Units.Position x_high = 0.15 "Extended position of the trajectory (assumed)";
  parameter HydroSim.Units.Velocity v_ramp = 0.07 "Velocity of the ramps (paper: 70 mm/s)";
  parameter HydroSim.Units.Time t_0 = 0.5 "Start of the extending ramp";
  parameter HydroSim.Units.Time t_hold = 1 "Hold between extending and retracting";
  final parameter HydroSim.Units.Time t_ramp = (x_high - x_low) / v_ramp "Duration of one ramp";
  HydroSim.Blocks.TimeTable reference(n = 5, table = [0, x_low; t_0, x_low; t_0 + t_ramp, x_high; t_0 + t_ramp + t_hold, x_high; t_0 + 2 * t_ramp + t_hold, x_low]) "Trajectory a: rest, extend, hold, retract, rest";
equation
  connect(reference.y, x_ref);
  annotation(experiment(StartTime = 0, StopTime = 5, Interval = 1e-3, Tolerance = 1e-5), Documentation(info = "<html>
<p>Trajectory a of the paper: from x_low at rest, extend by 100 mm at 70 mm/s from t_0,
hold t_hold, retract at 70 mm/s, rest until the stop time (5 s).</p>
</html>"));
end RampTracking;
