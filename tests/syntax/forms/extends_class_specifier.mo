// Covers: the class-extends specifier `model extends Name(modification) "description" ...
// end Name` (with a class modification and a description) and `package extends Name ... end
// Name` (without either), used with `redeclare` to refine inherited replaceable classes.
package ValveVariants "Refining an inherited valve model"
  package Base "Circuit parts with a replaceable valve model"
    replaceable model Valve "Linear valve"
      parameter Real k = 1e-7 "Flow coefficient in m3/(s.Pa)";
      Real dp "Pressure drop";
      Real q "Volume flow rate";
    equation
      q = k*dp;
    end Valve;

    replaceable package Medium "Oil properties"
      constant Real rho = 870;
    end Medium;
  end Base;

  package Tuned "Base with a leaky valve and a thinner oil"
    extends Base;

    redeclare model extends Valve(k = 2e-7) "Valve with internal leakage"
      parameter Real G_leak = 1e-12 "Leakage conductance in m3/(s.Pa)";
      Real q_leak "Leakage flow";
    equation
      q_leak = G_leak*dp;
    end Valve;

    redeclare package extends Medium
      constant Real nu = 10e-6 "Kinematic viscosity in m2/s";
    end Medium;
  end Tuned;
end ValveVariants;
