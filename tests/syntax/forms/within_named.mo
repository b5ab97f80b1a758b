// Covers: `within` with a dotted name; several top-level classes in one file; `final` on
// top-level classes (first and last final, the middle one not).
within FluidPower.Examples.Circuits;

final model SupplyUnit "Constant-pressure supply"
  parameter Real p_set = 100e5 "Set pressure in Pa";
  Real p "Supply pressure in Pa";
equation
  p = p_set;
end SupplyUnit;

model ReturnLine "Return line to the tank"
  parameter Real p_T = 8e5 "Tank pressure in Pa";
  Real p;
equation
  p = p_T;
end ReturnLine;

final record RigData "Data of the linear drive"
  parameter Real m = 20 "Dead load in kg";
  parameter Real d_P = 0.032 "Piston diameter in m";
end RigData;
