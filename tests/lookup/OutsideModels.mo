// Patterns of outside models (the Modelica Standard Library's CombiTimeTable, SimpleTriac,
// AD_Converter, TransmissionLine, the FMU adaptors, Units.Conversions) that hydrosim
// refused or failed on (issue 11), each reduced to a few lines.
package OutsideModels
  // An array size that names a parameter declared after it (spec 4.4.1: declaration
  // order has no meaning).
  model SizeBeforeParameter
    Real y[n];
    parameter Integer n = m + 1;
    parameter Integer m = 1;
  equation
    y = fill(time, n);
    annotation(experiment(StopTime = 1));
  end SizeBeforeParameter;

  block MO
    parameter Integer nout = 1;
    output Real y[nout];
  end MO;

  // The modifier of an extends clause is evaluated in the class that holds it (spec 7.2):
  // `nout` is the size of `columns`, declared after the extends clause.
  block Table
    extends MO(final nout = max([size(columns, 1); size(offset, 1)]));
    parameter Real table[:, :] = [0, 0, 0; 1, 1, 2];
    parameter Integer columns[:] = 2:size(table, 2);
    parameter Real offset[:] = {0};
  equation
    for i in 1:nout loop
      y[i] = columns[i] * time + offset[1];
    end for;
  end Table;

  model ExtendsModifierScope
    Table byDefault;
    Table picked(columns = {3});
    Table shifted(table = [0, 0, 0, 0; 1, 1, 1, 1], offset = {1});
    annotation(experiment(StopTime = 1));
  end ExtendsModifierScope;

  block Source
    Real v;
  equation
    v = 2 * time;
  end Source;

  block Switched
    parameter Boolean use = false;
    Source s if use;
  end Switched;

  partial model WithUse
    parameter Boolean use = true;
  end WithUse;

  // The condition of `on.s` comes from `use`, inherited through an extends clause
  // written after the component (SimpleTriac's `useHeatPort`).
  model ConditionFromLaterExtends
    Switched on(use = use);
    Switched off;
    extends WithUse;
    annotation(experiment(StopTime = 1));
  end ConditionFromLaterExtends;

  // Vectors of Integers as subscripts (spec 10.5): `x[{1, 3}]`, `x[2:end]`.
  model VectorSubscripts
    parameter Integer n = 4;
    Real x[n];
    Real z[n + 1];
  equation
    x[{1, 3}] = {time, 3 * time};
    x[{4, 2}] = {4 * time, 2 * time};
    z[1] = -1;
    z[2:end] = x[1:end];
    annotation(experiment(StopTime = 1));
  end VectorSubscripts;

  package Functions
    function state1 "Like Modelica.Blocks.Interfaces.Adaptors.Functions.state1"
      input Real u[2];
      input Real dummy;
      output Real s;
    algorithm
      s := u[1] + 0 * u[2];
    end state1;

    function total
      input Real u[:];
      output Real s;
    algorithm
      s := sum(u) + size(u, 1);
    end total;

    function square
      input Real a;
      output Real b;
    algorithm
      b := a * a;
    end square;

    function scaled
      input Real a;
      input Real k;
      output Real b;
    algorithm
      b := k * a;
    end scaled;

    function sine "Like Modelica.Math.sin: passes its input to a built-in"
      input Real u;
      output Real y;
    algorithm
      y := .sin(u);
    end sine;
  end Functions;

  // A function that passes its input to a built-in is that built-in: index reduction
  // differentiates `x = sine(2 t)` (ResonanceCircuits' sine source on a capacitor).
  model DifferentiatedWrapper
    Real x;
    Real v;
  equation
    x = Functions.sine(2 * time);
    v = der(x);
    annotation(experiment(StopTime = 1));
  end DifferentiatedWrapper;

  // Array arguments of user functions in equations (spec 12.4.1) and vectorised calls
  // (spec 12.4.6).
  model ArrayArguments
    Real x(start = 1, fixed = true);
    Real v;
    Real u;
    Real t3;
    Real t2;
    Real w[3];
    Real k[2];
  equation
    der(x) = -x;
    v = der(x);
    u = Functions.state1({x, v}, time);
    t3 = Functions.total({1, time, 2});
    t2 = Functions.total({time, time});
    w = Functions.square({1, 2, time});
    k = Functions.scaled({time, 2 * time}, 3);
    annotation(experiment(StopTime = 1));
  end ArrayArguments;

  package Constants
    constant Real T_zero = -273.15;
    constant Integer two = 2;
  end Constants;

  function toCelsius "Reads a package constant in its body, like Units.Conversions.to_degC"
    input Real kelvin;
    output Real celsius;
  algorithm
    celsius := kelvin + Constants.T_zero + 0 * Constants.two;
  end toCelsius;

  function twice
    input Real x;
    output Real y;
  protected
    Real k[Constants.two] = fill(1, Constants.two);
  algorithm
    y := sum(k) * x;
  end twice;

  // A called function whose body reads package constants (HeatTransfer.Examples.TwoMasses).
  model FunctionReadsConstant
    Real T = 300 + time;
    Real c;
    Real d;
  equation
    c = toCelsius(T);
    d = twice(time);
    annotation(experiment(StopTime = 1));
  end FunctionReadsConstant;

  // Invalid twins.
  model WrongArgumentSize
    Real u;
  equation
    u = Functions.state1({time, time, time}, time);
  end WrongArgumentSize;

  model VectorisedShapesDiffer
    Real k[2];
  equation
    k = Functions.scaled({time, time}, {1, 2, 3});
  end VectorisedShapesDiffer;

  model SubscriptOutOfRange
    Real x[3];
  equation
    x[{1, 4}] = {time, time};
    x[2] = 0;
  end SubscriptOutOfRange;

  model RealSubscripts
    Real x[3];
  equation
    x[{1.0, 2.0}] = {time, time};
    x[3] = 0;
  end RealSubscripts;
end OutsideModels;
