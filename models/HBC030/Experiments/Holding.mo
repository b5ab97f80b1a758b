within HBC030.Experiments;
model Holding "HBC holding the load still for 5 s (x_ref = x_start)"
  extends PartialDrive;
  HydroSim.Blocks.Constant reference(k = x_start) "x_ref = x_start";
equation
  connect(reference.y, x_ref);
  annotation(experiment(StartTime = 0, StopTime = 5, Interval = 1e-3, Tolerance = 1e-5), Documentation(info = "<html>
<p>The load starts stuck at the holding pressure with zero position error: kappa = 0, both
switching valves stay closed and the converter takes no energy (signed mode). For the
small-signal natural frequency of the gas spring and load, run it with the friction off and
the chamber pressure displaced, e.g. <code>--set drive.r_H=0 --set drive.d_c=0 --set
drive.d_v=0 --set K_P=0 --set drive.p_A_start=6.4e6</code>.</p>
</html>"));
end Holding;
