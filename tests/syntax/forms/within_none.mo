// Covers: a file without a `within` clause; comments before the first class; two top-level
// classes, neither `final`.

/* The pressure sources of the rig. */
model SupplyPressure "Supply at 100 bar"
  Real p = 100e5;
end SupplyPressure;

model TankPressure "Tank behind the relief valve, 8 bar"
  Real p = 8e5;
end TankPressure;
