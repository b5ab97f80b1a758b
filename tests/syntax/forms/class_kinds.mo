// Covers: every class kind: class, model, record, block, connector, expandable connector,
// type (short and long form), package, function, pure function, impure function; the
// prefixes partial and encapsulated (alone and together); long classes with a description
// string, with a description made of concatenated strings, and without one; an empty class
// and a class holding only an annotation. (operator record / operator / operator function:
// see operator_record.mo.)
package ClassKinds "One class of each kind"
  class Note "A plain class"
    annotation(Documentation(info = "<html><p>Only documentation.</p></html>"));
  end Note;

  partial model PartialValve "Base of all valves"
    Real dp "Pressure drop";
    Real q "Volume flow rate";
  end PartialValve;

  model FixedOrifice "Laminar orifice"
    extends PartialValve;
    parameter Real R = 1e9 "Hydraulic resistance in Pa.s/m3";
  equation
    dp = R*q;
  end FixedOrifice;

  record ValveData "Nominal operating point" + " of a valve"
    Real Q_N = 10/60000 "Nominal flow in m3/s";
    Real dp_N = 5e5 "Nominal pressure drop in Pa";
  end ValveData;

  block Gain "y = k*u"
    parameter Real k = 1;
    input Real u;
    output Real y;
  equation
    y = k*u;
  end Gain;

  connector HydraulicPort "Hydraulic pin"
    Real p;
    flow Real q;
  end HydraulicPort;

  expandable connector SignalBus "Bus of valve commands"
  end SignalBus;

  type Pressure = Real(unit = "Pa");

  type Angle "Long form of a type"
    extends Real(final unit = "rad");
  end Angle;

  function square
    input Real x;
    output Real y;
  algorithm
    y := x*x;
  end square;

  pure function cube "x^3, declared pure"
    input Real x;
    output Real y;
  algorithm
    y := x^3;
  end cube;

  impure function logValue "Prints a value"
    input Real x;
  algorithm
    Modelica.Utilities.Streams.print("x = " + String(x));
  end logValue;

  partial function PartialFlowLaw "Interface of a flow law"
    input Real dp;
    output Real q;
  end PartialFlowLaw;

  encapsulated package Internal "Encapsulated helper package"
    import Modelica.Constants.pi;
    constant Real twoPi = 2*pi;
  end Internal;

  encapsulated partial block PartialController "Both prefixes"
    input Real setpoint;
    input Real measured;
    output Real command;
  end PartialController;

  model Empty
  end Empty;
end ClassKinds;
