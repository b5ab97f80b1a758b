package Smooth "Functions with smoothOrder and no derivative annotation, and functions with inverse annotations"
  function cube "x^3 by a while loop (the call stays a call), smoothOrder = 2: differentiated twice by forward mode"
    input Real x;
    output Real y;
  protected
    Integer i;
  algorithm
    y := 1;
    i := 0;
    while i < 3 loop
      y := y * x;
      i := i + 1;
    end while;
    annotation(smoothOrder = 2);
  end cube;

  model Cube "Index 2: y = cube(x) with der(x) = 1 - z, der(y) = z; x + x^3 = t + 2 (x(0) = 1)"
    Real x(start = 1, fixed = true);
    Real y;
    Real z;
  equation
    der(x) = 1 - z;
    der(y) = z;
    y = cube(x);
    annotation(experiment(StopTime = 1));
  end Cube;

  model Driven "A mass whose position is cube(t + 0.5): v = 3 (t + 0.5)^2, F = 6 m (t + 0.5); needs the second derivative"
    parameter Real m = 2;
    Real s;
    Real v;
    Real F;
  equation
    s = cube(time + 0.5);
    v = der(s);
    m * der(v) = F;
    annotation(experiment(StopTime = 1));
  end Driven;

  function polyOnce "x^3 by a while loop, smoothOrder = 1: its derivative has no smoothOrder"
    input Real x;
    output Real y;
  protected
    Integer i;
  algorithm
    y := 1;
    i := 0;
    while i < 3 loop
      y := y * x;
      i := i + 1;
    end while;
    annotation(smoothOrder = 1);
  end polyOnce;

  model TooOften "The position needs a second derivative, smoothOrder = 1 gives one: refused (E0509)"
    parameter Real m = 2;
    Real s;
    Real v;
    Real F;
  equation
    s = polyOnce(time + 0.5);
    v = der(s);
    m * der(v) = F;
    annotation(experiment(StopTime = 1));
  end TooOften;

  function f "y = x^3 + x, strictly increasing; its inverse by Cardano's formula"
    input Real x;
    output Real y;
  algorithm
    y := x ^ 3 + x;
    annotation(inverse(x = fInverse(y)));
  end f;

  function cbrt
    input Real a;
    output Real r;
  algorithm
    r := if a >= 0 then a ^ (1 / 3) else -((-a) ^ (1 / 3));
  end cbrt;

  function fInverse "The real root of x^3 + x - y = 0"
    input Real y;
    output Real x;
  protected
    Real d = sqrt(y ^ 2 / 4 + 1 / 27);
  algorithm
    x := cbrt(y / 2 + d) + cbrt(y / 2 - d);
  end fInverse;

  model Inverted "y = 4 t - 2 and y = f(x): x = fInverse(y), solved explicitly by the inverse"
    Real y;
    Real x;
  equation
    y = 4 * time - 2;
    y = f(x);
    annotation(experiment(StopTime = 1));
  end Inverted;

  model InvertedState "der(x) = 1 with y = f(x) known: x from the state's equation, y = f(x) forward"
    Real x(start = 0.5, fixed = true);
    Real y;
  equation
    der(x) = 1;
    y = f(x);
    annotation(experiment(StopTime = 1));
  end InvertedState;

  function g "An inverse annotation that names an output as the input: refused (E0494)"
    input Real x;
    output Real y;
  algorithm
    y := 2 * x;
    annotation(inverse(y = gInverse(x)));
  end g;

  function gInverse
    input Real y;
    output Real x;
  algorithm
    x := y / 2;
  end gInverse;

  model BadInverse
    Real x;
    Real y = time;
  equation
    y = g(x);
    annotation(experiment(StopTime = 1));
  end BadInverse;
end Smooth;
