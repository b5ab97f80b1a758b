within HBC030.Experiments;
model GainStep "The gain test of shared/rigs.md: from rest at 0.1 m, x_ref steps by +10 mm; 3 s"
  extends PartialDrive(x_start = 0.1);
  parameter HydroSim.Units.Length height = 0.01 "Height of the reference step (rigs.md: 10 mm)";
  parameter HydroSim.Units.Time t_step = 0 "Time of the step";
  HydroSim.Blocks.Step reference(offset = x_start, height = height, startTime = t_step) "x_ref = x_start + 10 mm";
equation
  connect(reference.y, x_ref);
  annotation(experiment(StartTime = 0, StopTime = 3, Interval = 1e-3, Tolerance = 1e-5), Documentation(info = "<html>
<p>The loop oscillates at the gain K_P when, over the last 1 s, the standard deviation of
the velocity exceeds 1 mm/s and the velocity reverses at least twice (rigs.md). K_P is
raised on a grid until it does; the largest gain that does not oscillate is the default of
<code>PartialDrive</code>.</p>
</html>"));
end GainStep;
