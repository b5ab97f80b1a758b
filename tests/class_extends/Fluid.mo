within;
package Fluid "A fluid-like library: a replaceable medium package, its functions completed by class extends (spec 7.3.1)"
  partial package PartialMedium "What every medium offers"
    replaceable partial function density "Density in kg/m3 at pressure p"
      input Real p "Pressure in Pa";
      output Real d "Density in kg/m3";
    end density;
    replaceable partial model BaseProperties "Pressure and density of a medium"
      input Real p "Pressure in Pa";
      Real d "Density in kg/m3";
    end BaseProperties;
  end PartialMedium;

  package Oil "A compressible mineral oil: d = rho_ref*(1 + (p - p_ref)/K)"
    extends PartialMedium;
    constant Real p_ref = 1e5 "Reference pressure in Pa";
    constant Real rho_ref = 870 "Density at p_ref in kg/m3";
    constant Real K = 1.5e9 "Bulk modulus in Pa";
    redeclare function extends density "Linear compressibility"
    algorithm
      d := rho_ref*(1 + (p - p_ref)/K);
    end density;
    redeclare model extends BaseProperties "Density from the pressure"
    equation
      d = density(p);
    end BaseProperties;
  end Oil;

  partial model PartialTank "A volume of some medium at pressure p"
    replaceable package Medium = PartialMedium;
    parameter Real p = 2e7 "Pressure in Pa";
    Medium.BaseProperties medium(p = p);
    Real d "Density by a call of the medium's function";
  equation
    d = Medium.density(p);
  end PartialTank;

  model OilTank "The tank filled with oil"
    extends PartialTank(redeclare package Medium = Oil);
  end OilTank;

  model Properties "The functions of a fluid, held by a model a component can be of"
    replaceable partial function density
      input Real p;
      output Real d;
    end density;
  end Properties;

  model HLP46 "A hydraulic oil's properties: its density function completed by class extends"
    extends Properties;
    redeclare function extends density
    algorithm
      d := 870*(1 + (p - 1e5)/1.5e9);
    end density;
  end HLP46;

  model Cylinder "Calls the density function through its component `oil` (spec 5.3.2)"
    replaceable HLP46 oil constrainedby Properties;
    parameter Real p = 2e7;
    Real d = oil.density(p);
    Real d_ramp = oil.density(p*time) "The pressure ramped from 0";
  end Cylinder;
end Fluid;
