within HydroSim;
package Units "SI types with units and display units for fluid power"
  type Pressure = Real(final quantity = "Pressure", final unit = "Pa", displayUnit = "bar", nominal = 1e5) "Absolute pressure";
  type PressureDifference = Real(final quantity = "Pressure", final unit = "Pa", displayUnit = "bar", nominal = 1e5) "Pressure difference";
  type BulkModulus = Real(final quantity = "Pressure", final unit = "Pa", displayUnit = "bar", nominal = 1e9, min = 0) "Bulk modulus";
  type VolumeFlowRate = Real(final quantity = "VolumeFlowRate", final unit = "m3/s", displayUnit = "l/min", nominal = 1e-4) "Volume flow rate";
  type Volume = Real(final quantity = "Volume", final unit = "m3", displayUnit = "l", nominal = 1e-4, min = 0) "Volume";
  type Density = Real(final quantity = "Density", final unit = "kg/m3", min = 0, nominal = 870) "Density";
  type KinematicViscosity = Real(final quantity = "KinematicViscosity", final unit = "m2/s", displayUnit = "mm2/s", min = 0, nominal = 1e-5) "Kinematic viscosity (1 cSt = 1 mm2/s)";
  type DynamicViscosity = Real(final quantity = "DynamicViscosity", final unit = "Pa.s", min = 0, nominal = 1e-2) "Dynamic viscosity";
  type Length = Real(final quantity = "Length", final unit = "m", displayUnit = "mm") "Length";
  type Diameter = Real(final quantity = "Length", final unit = "m", displayUnit = "mm", min = 0) "Diameter";
  type Position = Real(final quantity = "Length", final unit = "m", displayUnit = "mm") "Position";
  type Distance = Real(final quantity = "Length", final unit = "m", displayUnit = "mm", min = 0) "Distance (not negative)";
  type Area = Real(final quantity = "Area", final unit = "m2", displayUnit = "cm2", min = 0) "Area";
  type Velocity = Real(final quantity = "Velocity", final unit = "m/s") "Velocity";
  type Acceleration = Real(final quantity = "Acceleration", final unit = "m/s2") "Acceleration";
  type Force = Real(final quantity = "Force", final unit = "N") "Force";
  type Mass = Real(final quantity = "Mass", final unit = "kg", min = 0) "Mass";
  type Time = Real(final quantity = "Time", final unit = "s") "Time";
  type Frequency = Real(final quantity = "Frequency", final unit = "Hz") "Frequency";
  type Angle = Real(final quantity = "Angle", final unit = "rad", displayUnit = "deg") "Angle";
  type AngularVelocity = Real(final quantity = "AngularVelocity", final unit = "rad/s", displayUnit = "rev/min") "Angular velocity";
  type AngularAcceleration = Real(final quantity = "AngularAcceleration", final unit = "rad/s2") "Angular acceleration";
  type Torque = Real(final quantity = "Torque", final unit = "N.m") "Torque";
  type MomentOfInertia = Real(final quantity = "MomentOfInertia", final unit = "kg.m2", min = 0) "Moment of inertia";
  type Displacement = Real(final quantity = "Displacement", final unit = "m3/rad", displayUnit = "cm3/rev", min = 0) "Displacement of a pump or motor per radian (1 cm3/rev = 1.5915e-7 m3/rad)";
  type Power = Real(final quantity = "Power", final unit = "W", displayUnit = "kW") "Power";
  type Energy = Real(final quantity = "Energy", final unit = "J", displayUnit = "kJ") "Energy";
  type TranslationalSpringConstant = Real(final quantity = "TranslationalSpringConstant", final unit = "N/m", min = 0) "Spring stiffness";
  type TranslationalDampingConstant = Real(final quantity = "TranslationalDampingConstant", final unit = "N.s/m", min = 0) "Viscous damping coefficient";
  type HydraulicConductance = Real(final quantity = "HydraulicConductance", final unit = "m3/(s.Pa)", min = 0) "Laminar conductance: flow per pressure drop";
  type HydraulicResistance = Real(final quantity = "HydraulicResistance", final unit = "Pa.s/m3", min = 0) "Laminar resistance: pressure drop per flow";
  type Inertance = Real(final quantity = "Inertance", final unit = "kg/m4", min = 0) "Hydraulic inertance rho l / A";
  type HydraulicCapacitance = Real(final quantity = "HydraulicCapacitance", final unit = "m3/Pa", min = 0) "Hydraulic capacitance dV/dp";
  type Efficiency = Real(final quantity = "Efficiency", final unit = "1", min = 0, max = 1) "Efficiency";
  type DampingRatio = Real(final quantity = "DampingRatio", final unit = "1", min = 0) "Damping ratio";
  type PerUnit = Real(final unit = "1") "Dimensionless fraction";
  annotation(Documentation(info = "<html>
<p>Real types with SI units (<code>unit</code>, used inside the models) and the units an
engineer reads (<code>displayUnit</code>: bar, l/min, l, mm, cm2, cm3/rev, rev/min). All
equations of the library are written in the SI units; conversions, e.g. 1 bar = 1e5 Pa and
1 l/min = 1/60000 m3/s, are only for display.</p>
</html>"));
end Units;
