// Covers: function calls with positional arguments, with named arguments only, with
// positional then named arguments; calls of a global dotted name; function partial
// application `function f(a = 2)` as a positional and as a named argument, with no bound
// argument `function f()`; der(x), der of an expression, initial(), pure(f(x)); calls inside
// operators and conditions; a call with no arguments.
package Calls "Function calls"
  partial function Integrand
    input Real x;
    output Real y;
  end Integrand;

  function valveCurve "Opening characteristic"
    extends Integrand;
    input Real a = 1 "Gain";
    input Real b = 0 "Offset";
  algorithm
    y := a*x + b;
  end valveCurve;

  function quadrature "Trapezoidal integral of f from x1 to x2"
    input Real x1;
    input Real x2;
    input Integrand f;
    input Integer n = 10;
    output Real integral;
  algorithm
    integral := (x2 - x1)*(f(x1) + f(x2))/2;
  end quadrature;

  impure function readSensor "Reads the pressure transducer"
    input Real t;
    output Real p;
  external "C" p = hs_read_sensor(t);
  end readSensor;

  model Use
    Real x(start = 1, fixed = true);
    Real y;
    Real z;
    Real w;
    Real energy;
    Real I1;
    Real I2;
    Real I3;
    Real p_meas;
    Boolean atStart;
    Boolean tick;
  equation
    der(x) = -x + sin(time);
    y = valveCurve(x, 2, 0.5);
    z = valveCurve(x, b = 0.5, a = 2);
    w = .Calls.valveCurve(x = x);
    energy = der(x*x)/2;
    I1 = quadrature(0, 1, function valveCurve(a = 2, b = 3));
    I2 = quadrature(0, 1, f = function valveCurve(a = 2));
    I3 = quadrature(x1 = 0, x2 = 1, f = function valveCurve(), n = 20);
    p_meas = pure(readSensor(time));
    atStart = initial();
    tick = sample(0, 0.1) or terminal();
  end Use;
end Calls;
