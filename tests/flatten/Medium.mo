// A replaceable fluid package: the line uses Medium's constants and types; the system
// redeclares it, and the volume inside the line follows through its own redeclaration.
package Medium
  package Oil "Default: HLP 46"
    constant Real rho = 870 "Density";
    constant Real E = 1.4e9 "Bulk modulus";
    type Pressure = Real(unit = "Pa", nominal = 1e5);
  end Oil;
  package Water "HFA fluid"
    constant Real rho = 998;
    constant Real E = 2.2e9;
    type Pressure = Real(unit = "Pa", nominal = 1e5, min = 0);
  end Water;
  model Volume
    replaceable package Fluid = Oil;
    parameter Real V = 1e-3;
    Fluid.Pressure p(start = 1e5, fixed = true);
    Real q;
  equation
    der(p) = Fluid.E / V * q;
  end Volume;
  model Line
    replaceable package Fluid = Oil;
    parameter Real L = 1.15;
    parameter Real A = 7.07e-6;
    Volume vol(redeclare package Fluid = Fluid);
    Real q;
  equation
    der(q) = A / (Fluid.rho * L) * (2e7 - vol.p);
    vol.q = q;
  end Line;
  model System
    Line water(redeclare package Fluid = Water);
    Line oil;
  end System;
end Medium;
