package InitBlocks
  "Initializations whose equations must be solved in order (issue 11): each block of
  the initial equations from the values the blocks before it determined."
  model Reciprocal "q = 1/p read at p's start 0 when solved as one system"
    parameter Real p(fixed = false);
    parameter Real q(fixed = false);
    Real x(start = 0, fixed = true);
  initial equation
    p = 2;
    q = 1 / p;
  equation
    der(x) = q;
  end Reciprocal;

  model SteadyChain "a steady state whose later stages are undefined at the start values"
    Real x1;
    Real x2;
    Real x3;
  initial equation
    der(x1) = 0;
    der(x2) = 0;
    der(x3) = 0;
  equation
    der(x1) = 4 - x1;
    der(x2) = sqrt(x1) - x2;
    der(x3) = log(x2) - x3;
  end SteadyChain;

  model Loop "a two-unknown block after a scalar one it reads"
    parameter Real a(fixed = false);
    parameter Real b(fixed = false);
    parameter Real c(fixed = false);
  initial equation
    c = 3;
    a + b = 1 / c;
    a - b = 1 / (c * c);
  end Loop;

  model PreOfInitialClause
    "MathBoolean.OnDelay's pattern: a when-clause on initial() computes t_next, an
    initial equation its pre value; two edge blocks on one signal both set pre(u)"
    Boolean u = time >= 0.5;
    discrete Real t_next;
    Boolean rising;
    Boolean falling;
  initial equation
    pre(t_next) = time - 1;
    pre(u) = false;
    pre(u) = false;
  equation
    when initial() then
      t_next = time - 1;
    elsewhen u then
      t_next = time + 2;
    end when;
    rising = u and not pre(u);
    falling = not u and pre(u);
  end PreOfInitialClause;

  package Hyperbolic
    function area "asinh, as Modelica.Math.asinh"
      input Real u;
      output Real y;
    algorithm
      y := log(u + sqrt(u * u + 1));
    end area;
  end Hyperbolic;

  function imported "calls a function through its own import, as the library's
    Filter.base.ChebyshevI calls asinh"
    import InitBlocks.Hyperbolic.area;
    import H = InitBlocks.Hyperbolic;
    input Real u;
    output Real y;
  algorithm
    y := area(u) + H.area(2 * u);
  end imported;

  model ImportedCallee
    parameter Real p(fixed = false);
    Real y = imported(time);
  initial equation
    p = imported(1);
  end ImportedCallee;
end InitBlocks;
