within HydroSim.Examples;
model WithinLibrary "a user file placed in the embedded library: Mechanics is HydroSim.Mechanics"
  Mechanics.Mass mass(m = 2);
  annotation(experiment(StopTime = 0.1));
end WithinLibrary;
