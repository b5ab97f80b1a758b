// Item 2: a long type definition extending a predefined type (spec 4.9, 9.4.1).
package PredefinedBase
  type AC_Angle
    extends Real(unit = "rad");
    function equalityConstraint
      input AC_Angle theta1;
      input AC_Angle theta2;
      output Real residue[0];
    algorithm
    end equalityConstraint;
  end AC_Angle;
  type Length
    extends Real(quantity = "Length", unit = "m");
  end Length;
  model Use
    AC_Angle theta(start = 0.5, fixed = true);
    Length l = 2;
    parameter Real w = 3;
  equation
    der(theta) = w;
    assert(abs(theta - (0.5 + w * time)) < 1e-6, "theta follows its derivative");
    assert(l == 2, "l");
    annotation(experiment(StopTime = 1));
  end Use;
  type Bad
    extends Real;
    Real extra;
  end Bad;
  model UseBad
    Bad b = 1;
  end UseBad;
end PredefinedBase;
