// Covers: extends clauses: plain; with a class modification (`final`, nested attribute
// modifications); with an annotation; with a global base name and an annotation; several
// extends in one class; extends with `each`, a binding after a nested modification and a
// description string on an element modification.
package ExtendsForms "Inheritance"
  partial model TwoPort
    parameter Real p_nom = 1e5 "Nominal pressure";
    Real dp;
    Real q;
    Real[2] p(each start = 1e5);
  end TwoPort;

  partial model Thermal
    parameter Boolean useHeat = false;
    Real T(start = 313.15);
  end Thermal;

  model Marker
  end Marker;

  model Orifice "Laminar orifice with throttling heat"
    extends TwoPort;
    extends Thermal(final useHeat = true, T(start = 320, fixed = true)) annotation(Documentation(info = "<html>Heat from throttling.</html>"));
    extends .ExtendsForms.Marker annotation(IconMap(primitivesVisible = false));
    parameter Real R = 1e9;
  equation
    dp = p[1] - p[2];
    dp = R*q;
    der(T) = dp*q/1000;
  end Orifice;

  model ShiftedOrifice
    extends Orifice(R = 2e9, p(each start = 2e5), p_nom(min = 0) = 2e5 "raised nominal pressure");
  end ShiftedOrifice;
end ExtendsForms;
