// Algorithm sections in models (spec 11), lowered to one equation per assigned variable.
package Algorithms
  model Chain "a := time; a := 2 a; b := a + 1"
    Real a "2 t";
    Real b "2 t + 1";
  algorithm
    a := time;
    a := a * 2;
    b := a + 1;
    annotation(experiment(StopTime = 1));
  end Chain;

  model IfStatement "y is 1 after t = 0.5, else 0; z keeps its start value in the else"
    Real y "0 then 1";
    Real z(start = 3) "3 then 2 t";
  algorithm
    y := 0;
    if time > 0.5 then
      y := 1;
      z := 2 * time;
    elseif time < 0 then
      y := -1;
    end if;
    annotation(experiment(StopTime = 1));
  end IfStatement;

  model ForLoop "s := 0; s := s + i t for i in 1:4"
    Real s "10 t";
  algorithm
    s := 0;
    for i in 1:4 loop
      s := s + i * time;
    end for;
    annotation(experiment(StopTime = 1));
  end ForLoop;

  model BeforeAndAfter "a variable read before and after it is reassigned"
    Real y "t + 1";
    Real z "2 t + 1";
    Real w(start = 5) "2";
    Real r "5: w read before its assignment has its start value";
  algorithm
    y := time;
    z := y;
    y := y + 1;
    z := z + y;
    r := w;
    w := 2;
    annotation(experiment(StopTime = 1));
  end BeforeAndAfter;

  connector Pin
    Real v;
    flow Real i;
  end Pin;

  partial model OnePort
    Pin p;
    Pin n;
    Real v;
    Real i;
  equation
    v = p.v - n.v;
    0 = p.i + n.i;
    i = p.i;
  end OnePort;

  model Resistor "i computed by an algorithm"
    extends OnePort;
    parameter Real R = 2;
  algorithm
    i := v / R;
  end Resistor;

  model Capacitor
    extends OnePort;
    parameter Real C = 0.25;
  equation
    C * der(v) = i;
  end Capacitor;

  model Ground
    Pin p;
  equation
    p.v = 0;
  end Ground;

  model Discharge "a capacitor at 1 V through a resistor: v = exp(-t / (R C)) = exp(-2 t)"
    Resistor r;
    Capacitor c(v(start = 1, fixed = true));
    Ground g;
  equation
    connect(c.p, r.p);
    connect(r.n, c.n);
    connect(c.n, g.p);
    annotation(experiment(StopTime = 1));
  end Discharge;

  model Unbalanced "an algorithm gives a and b; c has no equation"
    Real a;
    Real b;
    Real c;
  algorithm
    a := 1;
    b := a + 1;
  end Unbalanced;

  model WhileLoop "refused: a while-statement"
    Real x;
  algorithm
    x := 0;
    while x < 1 loop
      x := x + 0.5;
    end while;
  end WhileLoop;
  model WhenStatement "a counter sampled every 0.1 s and the time of the last tick"
    discrete Integer n(start = 0, fixed = true) "ticks so far: floor(10 t) + 1";
    discrete Real tLast(start = -1, fixed = true) "time of the last tick";
    Real y "2 t, continuous beside the when";
  algorithm
    y := 2 * time;
    when sample(0, 0.1) then
      n := n + 1;
      tLast := time;
    end when;
    annotation(experiment(StopTime = 1));
  end WhenStatement;
  model InitialAlgorithm "x(0) from an initial algorithm: x = 3 exp(-t)"
    Real x;
    Real x0 "3";
  initial algorithm
    x0 := 1;
    x0 := x0 + 2;
    x := x0;
  equation
    der(x) = -x;
    der(x0) = 0;
    annotation(experiment(StopTime = 1));
  end InitialAlgorithm;
  model AssertAfterAssignment "the assert reads y after y := 2 t: fails when 2 t > 1"
    Real y;
  algorithm
    y := time;
    y := 2 * y;
    assert(y <= 1, "y above 1");
    annotation(experiment(StopTime = 1));
  end AssertAfterAssignment;
  model AssertInIf "asserts inside an if-statement of an initial algorithm: checked when their branch is taken"
    parameter Real p = 2;
    Real x;
  initial algorithm
    if p > 1 then
      assert(p > 1.5, "p between 1 and 1.5");
    else
      assert(p < 0.5, "p between 0.5 and 1");
    end if;
  equation
    x = p * time;
    annotation(experiment(StopTime = 0.1));
  end AssertInIf;
end Algorithms;
