within HBC030.Experiments;
model SineTracking "HBC with the P-controller on a 0.33 Hz sinusoid about mid-stroke (paper Fig. 13)"
  extends PartialDrive;
  parameter HydroSim.Units.Length amplitude = 0.05 "Amplitude of the reference (assumed 50 mm)";
  parameter HydroSim.Units.Frequency f = 0.33 "Frequency of the reference (paper: 0.33 Hz)";
  HydroSim.Blocks.Sine reference(amplitude = amplitude, f = f, offset = x_start) "x_ref = x_start + amplitude sin(2 pi f t)";
equation
  connect(reference.y, x_ref);
  annotation(experiment(StartTime = 0, StopTime = 6.0606, Interval = 1e-3, Tolerance = 1e-5), Documentation(info = "<html>
<p>Two periods of the paper's sinusoidal trajectory b (3.03 s each). The HBC drive shows
the velocity oscillations of Fig. 13: the gas spring of the accumulator with the load, and
stick-slip.</p>
</html>"));
end SineTracking;
