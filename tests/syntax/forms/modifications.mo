// Covers: modifications: nested (`friction(d_c(min = 0) = 100)`), `each`, `final`,
// `each final`, a binding after a class modification, description strings on element
// modifications; `replaceable` class and component with `constrainedby` plus modification
// and description; redeclaration of a class and of a component in a modification,
// `redeclare replaceable ... constrainedby ...`, `redeclare each`, `redeclare final`, a
// `replaceable` element inside a modification; `= break` removing a binding; a `:=`
// binding (deprecated for function variables, still in the grammar).
package Modifications "Modifiers and redeclarations"
  partial model PartialValve
    parameter Real k = 1e-7 "Flow coefficient";
    Real dp;
    Real q;
  end PartialValve;

  model Orifice "Laminar"
    extends PartialValve;
  equation
    q = k*dp;
  end Orifice;

  model Nozzle "Turbulent"
    extends PartialValve;
  equation
    q = k*sign(dp)*sqrt(abs(dp));
  end Nozzle;

  record Friction
    parameter Real d_v = 200 "Viscous coefficient";
    parameter Real d_c = 100 "Coulomb friction";
  end Friction;

  model Cylinder
    parameter Real m = 20 "Dead load";
    parameter Friction friction;
    Real stroke(start = 0);
  equation
    der(stroke) = 0;
  end Cylinder;

  model Rig
    replaceable model Valve = Orifice constrainedby PartialValve(k(min = 0)) "Any valve with a flow coefficient";
    replaceable Orifice valve(k = 2e-7) constrainedby PartialValve(k(max = 1)) "The main valve";
    Valve bypass;
    Real[3] p(each start = 1e5, each final unit = "Pa", nominal = {1e5, 1e5, 1e6}) "Node pressures";
    Cylinder cyl(final m = 20, friction(d_v = 200, d_c(min = 0) = 100 "Coulomb friction, paper Tab. 2"), stroke(start = 0.1, fixed = true));
    Cylinder[2] pair(each m = 10, each final friction(d_v = 100));
  equation
    valve.dp = 1e5;
    bypass.dp = 1e5;
    p = {1e5, 2e5, 3e5};
  end Rig;

  model TunedRig "Different valves and a removed binding"
    extends Rig(redeclare model Valve = Nozzle(k = 3e-8), redeclare Nozzle valve(k = 1e-8), cyl(m = break));
  end TunedRig;

  model OpenRig "Still replaceable after the redeclaration"
    extends Rig(redeclare replaceable model Valve = Orifice(k = 1e-7) constrainedby PartialValve(k = 1e-7), redeclare final Orifice valve);
  end OpenRig;

  model Bank "Array of rigs"
    Rig[2] rigs(redeclare each Nozzle valve(k = 5e-8), each cyl(m = 15));
    Rig spare(replaceable model Valve = Nozzle constrainedby PartialValve);
  end Bank;

  function scaled "Scales a flow"
    input Real q;
    input Real factor := 2 "Deprecated := binding of a function input";
    output Real y;
  algorithm
    y := factor*q;
  end scaled;
end Modifications;
