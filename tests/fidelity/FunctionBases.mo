// Functions that extend other classes, called from simulated equations (run time): the
// icon base `Icons.AxisCenter` (as Modelica.Math.asin extends Modelica.Math.Icons.AxisCenter)
// and a partial base that declares the input and output. Before, the run time failed at
// t = 0 with E0301 "unknown name `FunctionBases.Icons.AxisCenter`"; and a
// global name `.sin(u)` inside `FunctionBases.sin` called the function itself (E0327).
package FunctionBases
  package Icons
    partial function AxisCenter "an icon only"
      annotation(Icon(graphics = {Line(points = {{0, -80}, {0, 80}})}));
    end AxisCenter;
  end Icons;

  partial function Unary "y = f(u)"
    input Real u;
    output Real y;
  end Unary;

  function twice "2 u"
    extends FunctionBases.Icons.AxisCenter;
    extends Unary;
  algorithm
    y := 2 * u;
  end twice;

  function plusOne "twice(u) + 1, through a base that has a base"
    extends Icons.AxisCenter;
    extends Unary;
  protected
    Real w;
  algorithm
    w := twice(u);
    y := w + 1;
  end plusOne;

  function sin "calls the built-in sin, as Modelica.Math.sin does with `.sin(u)`"
    extends Unary;
  algorithm
    y := .sin(u);
  end sin;

  model Decay
    Real x(start = 1, fixed = true) "exp(-2 t)";
    Real y "2 t";
    Real z "2 t + 1";
    Real s "sin(t)";
  equation
    der(x) = -twice(x);
    y = twice(time);
    z = plusOne(time);
    s = FunctionBases.sin(time);
    annotation(experiment(StopTime = 1));
  end Decay;
end FunctionBases;
