package MediumPattern "the fluid-library pattern: a replaceable medium package"
  package Interfaces
    partial package PartialMedium
      constant Boolean singleState "set by each medium";
      constant Real T_min "set by each medium";
      constant Real R_s "specific gas constant, set by each medium";
      replaceable record ThermodynamicState "the medium's state: redeclared by each medium"
      end ThermodynamicState;
      replaceable partial model BaseProperties
        input Real p;
        input Real T;
        Real d;
        ThermodynamicState state;
      end BaseProperties;
    end PartialMedium;

    partial package PartialIdealGas
      extends PartialMedium(final singleState = false, T_min = 200);
      redeclare record extends ThermodynamicState
        Real p;
        Real T;
      end ThermodynamicState;
      redeclare model extends BaseProperties
      equation
        assert(T >= T_min, "temperature below the medium's range");
        d = p / (R_s * T);
        state.p = p;
        state.T = T;
      end BaseProperties;
    end PartialIdealGas;
  end Interfaces;

  package Air
    extends Interfaces.PartialIdealGas(R_s = 287.05);
  end Air;

  package Helium
    extends Interfaces.PartialIdealGas(R_s = 2077.1, T_min = 250);
  end Helium;

  partial model Volume
    replaceable package Medium = Interfaces.PartialMedium;
    Medium.BaseProperties medium;
    parameter Boolean single = Medium.singleState;
    parameter Real tMin = Medium.T_min;
    Real pState;
    Real TState;
    Real tMinSeen = tMin;
    Real singleSeen = if single then 1 else 0;
  equation
    medium.p = 1e5 * (1 + time);
    medium.T = 300;
    pState = medium.state.p;
    TState = medium.state.T;
  end Volume;

  model AirVolume
    extends Volume(redeclare package Medium = Air);
  end AirVolume;

  model HeliumVolume
    extends Volume(redeclare package Medium = Helium);
  end HeliumVolume;

  model Two "two volumes, two media"
    AirVolume air;
    HeliumVolume helium;
  end Two;
end MediumPattern;
