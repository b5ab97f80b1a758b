model PositionOnMass "A position source straight on a mass: index 3"
  HydroSim.Blocks.Sine motion(amplitude = 0.01);
  HydroSim.Mechanics.Position source;
  HydroSim.Mechanics.Mass mass(g = 9.81, s(fixed = false), v(fixed = false));
equation
  connect(motion.y, source.s_ref);
  connect(source.flange, mass.flange_a);
end PositionOnMass;
