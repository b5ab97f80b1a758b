within HPD.Experiments;
model Holding "HPD holding the load still for 5 s (x_ref = x_start)"
  extends PartialDrive;
  HydroSim.Blocks.Constant reference(k = x_start) "x_ref = x_start";
equation
  connect(reference.y, x_ref);
  annotation(experiment(StartTime = 0, StopTime = 5, Interval = 1e-3, Tolerance = 1e-5), Documentation(info = "<html>
<p>The load starts stuck at the holding pressure with zero position error. The valve spool
sits near the centre, but the leakage of both edges keeps flowing from S to T: the HPD
takes energy at rest (paper Sec. 3).</p>
</html>"));
end Holding;
