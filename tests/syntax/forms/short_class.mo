// Covers: short class definitions: a base type with a class modification including `final`
// and `each`; `input`/`output` base prefixes; array subscripts on the base type (one and two
// dimensions); a global `.Real` type specifier; a description and an annotation on a short
// class; short record, model, block and package definitions with modifications.
package ShortClasses "Short class definitions"
  type Pressure = Real(final unit = "Pa", min = 0);
  type AbsolutePressure = Real(final quantity = "Pressure", final unit = "Pa", displayUnit = "bar", min = 0, nominal = 1e5) "Absolute pressure";
  type VolumeFlowRate = Real(final unit = "m3/s");
  type Temperature = .Real(unit = "K", min = 0, start = 313.15);
  type Position3 = Real[3](each unit = "m") "Position vector";
  type Matrix22 = Real[2, 2];
  connector Pin = input Real[3](start = 0) "Three measured pressures";
  connector PressureOutput = output Real(unit = "Pa") annotation(Icon(graphics = {Polygon(points = {{-100, 100}, {100, 0}, {-100, -100}})}));

  record RigParameters
    Real m = 20 "Dead load in kg";
    Real A_1 = 8.04e-4 "Piston area in m2";
  end RigParameters;

  record HeavyRig = RigParameters(m = 40) "Twice the dead load";

  model Spring
    parameter Real c = 1e5 "Stiffness in N/m";
    Real s "Elongation";
    Real f "Force";
  equation
    f = c*s;
  end Spring;

  model StiffSpring = Spring(c = 1e7);
  block Controller = Modelica.Blocks.Continuous.LimPID(k = 2, Ti = 0.1);

  package OilData
    constant Real rho = 870;
  end OilData;

  package Oil = OilData "Alias of the fluid package";
end ShortClasses;
