// Covers: `within;` without a name (the class is at the top level) and a `final` top-level
// package holding constants.
within;
final package HydraulicFluids "Oil property constants"
  constant Real rho = 870 "Density in kg/m3";
  constant Real nu = 15e-6 "Kinematic viscosity in m2/s";
  constant Real E_oil = 1.4e9 "Bulk modulus in Pa";
end HydraulicFluids;
