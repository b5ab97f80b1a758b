within HBC030.Experiments;
model SteadyStateForwardPlate "SteadyStateForward with check-valve plate dynamics (the paper's low-flow deficit, Fig. 5)"
  extends SteadyStateForward(hbc(plateDynamics = true));
  annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4, Tolerance = 1e-5), Documentation(info = "<html>
<p>The same resistive load with <code>HydroSim.Valves.CheckValvePlate</code> check valves
(plate natural frequency f_plate = 1 kHz, damping 0.7, assumed): the plates lag the
pressure, which costs cross flow and efficiency at low flow.</p>
</html>"));
end SteadyStateForwardPlate;
