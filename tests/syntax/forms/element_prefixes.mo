// Covers: element prefixes `redeclare`, `final`, `inner`, `outer`, `replaceable`, alone and in
// the specification's order (`inner outer`, `final inner`, `redeclare replaceable`,
// `redeclare final`), on components and on classes; `replaceable` elements with
// `constrainedby`, a constraint modification, a description and an annotation.
package ElementPrefixes "inner/outer, replaceable and redeclare on elements"
  model Environment "Ambient conditions shared by all components"
    parameter Real p_amb = 1.013e5 "Ambient pressure in Pa";
    parameter Real g = 9.81 "Gravity in m/s2";
  end Environment;

  partial model PartialValve
    parameter Real k = 1e-7;
  end PartialValve;

  model ValveA
    extends PartialValve;
  end ValveA;

  model ValveB
    extends PartialValve(k = 2e-7);
  end ValveB;

  partial model PartialAccumulator
    outer Environment env "The environment of the system";
    parameter Real V_A = 4e-5 "Accumulator volume in m3";
    Real p(start = 4e6);
  end PartialAccumulator;

  model PistonAccumulator
    extends PartialAccumulator;
    parameter Real kappa = 1.4 "Polytropic exponent";
  equation
    der(p) = 0;
  end PistonAccumulator;

  model Subsystem "Refines the environment of its parent"
    inner outer Environment env;
    replaceable PistonAccumulator acc constrainedby PartialAccumulator(V_A = 4e-5) "Accumulator at node A" annotation(choicesAllMatching = true);
    final parameter Real n = 2 "Cannot be modified";
    replaceable model Valve = ValveA constrainedby PartialValve "Switching valve";
    Valve vP;
    Valve vT;
  end Subsystem;

  model HeavySubsystem "Larger accumulator, faster valves"
    extends Subsystem;
    redeclare replaceable PistonAccumulator acc(V_A = 8e-5) constrainedby PistonAccumulator;
    redeclare final model Valve = ValveB "Faster valve";
  end HeavySubsystem;

  model Top
    final inner Environment env(p_amb = 1e5);
    HeavySubsystem sub;
  end Top;
end ElementPrefixes;
