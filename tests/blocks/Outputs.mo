// Calls of functions with several outputs or an array output in equations (spec 8.3.1),
// as the MSL's Filter block writes them in its initial equations.
package Outputs
  function roots "the roots of x^2 + p x + q, real and distinct"
    input Real p;
    input Real q;
    output Real r[2];
  protected
    Real d = sqrt(p^2/4 - q);
  algorithm
    r := {-p/2 - d, -p/2 + d};
  end roots;

  function stats "sum and product of a vector, and the vector doubled"
    input Real v[:];
    output Real s;
    output Real p;
    output Real twice[size(v, 1)];
  algorithm
    s := sum(v);
    p := product(v);
    twice := 2*v;
  end stats;

  model Initial "parameters computed by the initial equations"
    parameter Integer kind = 2;
    parameter Real r[2](each fixed = false);
    parameter Real s(fixed = false);
    parameter Real p(fixed = false);
    parameter Real t[2](each fixed = false);
    Real x(start = 1, fixed = true);
  initial equation
    if kind == 1 then
      r = {0, 0};
    else
      r = roots(3, 2);
    end if;
    (s, p, t) = stats(r);
  equation
    der(x) = r[2]*x "x = exp(-t)";
  end Initial;

  model Continuous "outputs of a call of time-varying arguments"
    Real a = 1 + time;
    Real s;
    Real t[2];
  equation
    (s, , t) = stats({a, 2*a});
  end Continuous;

  model TooManyTargets
    Real s;
    Real p;
    Real t[2];
    Real extra;
  equation
    (s, p, t, extra) = stats({1, 2});
  end TooManyTargets;
  package Constants
    constant Real two = 2;
  end Constants;

  package Inner
    function scaled "reads a package constant through an import"
      import Outputs.Constants.two;
      input Real x;
      output Real y;
    protected
      Real w = two*x;
    algorithm
      y := w;
    end scaled;
  end Inner;

  function viaCallee
    input Real x;
    output Real y;
    output Real z[2];
  algorithm
    y := Inner.scaled(x);
    z := {y, -y};
  end viaCallee;

  model Callee "a function that calls a function reading a package constant"
    Real a = 1 + time;
    Real y;
    Real z[2];
  equation
    (y, z) = viaCallee(a);
  end Callee;
  model Assigned "an algorithm with several outputs and a branch decided when compiling"
    parameter Integer n = 0;
    parameter Real table[n] = fill(1.0, n);
    Real a = 1 + time;
    Real s;
    Real t[2];
  algorithm
    if size(table, 1) > 0 then
      s := table[1];
    end if;
    (s, , t) := stats({a, 2*a});
  end Assigned;
end Outputs;
