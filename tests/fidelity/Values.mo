// Wrong values found by the models' own asserts (issue 11), each with its value by hand.

// Spec 7.2.3, the example of merging: a value for an entire non-simple component (x5 = x3)
// overrides the value modifiers of its components (x5(a = 5)).
class C1
  parameter Real a;
end C1;
class C2
  parameter Real b;
  parameter Real c;
end C2;
class C3
  parameter Real x1 = 1;
  parameter Real x2 = 2;
  parameter C1 x3;
  parameter C2 x4(b = 4);
  parameter C1 x5(a = 5);
  extends C1;
  extends C2(b = 6, c = 77);
end C3;
model Merging "spec 7.2.3: x2 = 22, x3.a = 33, x4 = (4, 44), x5.a = x3.a = 33, a = 55, b = 66, c = 77"
  extends C3(x2 = 22, x3(a = 33), x4(c = 44), x5 = x3, a = 55, b = 66);
  Real sum = x1 + x2 + x3.a + x4.b + x4.c + x5.a + a + b + c "1+22+33+4+44+33+55+66+77 = 335";
end Merging;

// A record-valued modifier of a record component, over several levels: the outer whole value
// wins over inner field values, attributes stay.
record R
  Real a = 1;
  Real b = 2;
end R;
model Holder
  R x3(a = 10, b = 20);
  R x5(a = 3, b(start = 9) = 4);
end Holder;
model Middle
  extends Holder(x5 = x3);
end Middle;
model RecordModifier "x5 = x3 = (10, 20), then Outer changes x3.a to 30: x5.a = 30"
  Middle m(x3(a = 30));
  Real y = m.x5.a * 100 + m.x5.b "3020";
end RecordModifier;

// Spec 13.2.1/5.3.1: in each scope, its own elements and then its imports come before the
// enclosing scopes: the import in N hides the enclosing package's k and n.
package Lookup
  package B
    constant Real k = 3;
    constant Integer n = 2;
  end B;
  constant Real k = 5;
  constant Integer n = 4;
  model ImportFirst "k = 3 and n = 2 from B, not 5 and 4"
    import Lookup.B.*;
    parameter Real p = k;
    Real x[n] = fill(p, n);
    Real y = k * 10 + size(x, 1) "32";
  end ImportFirst;
  model Enclosing "no import: the enclosing constants, y = 54"
    Real x[n] = fill(k, n);
    Real y = x[1] * 10 + size(x, 1);
  end Enclosing;
  model Qualified "B.n as an array size: y = 2"
    Real x[B.n] = fill(1, B.n);
    Real y = sum(x);
  end Qualified;
end Lookup;

// Spec 4.5.1: a short class definition opens no scope for its modifiers: `p = q` in
// `Derived = Base(p = q)` is the q around Derived (7), not Base's q (1).
package Short
  model Base
    parameter Real q = 1;
    parameter Real p = 1;
    Real y = p;
  end Base;
  constant Real q = 7;
  model Derived = Base(p = q);
  model M "d.y = 7"
    Derived d;
  end M;
end Short;

// delay(y + 1, 2.5) in an equation and in an assert: both y(0) + 1 = 1 before t = 2.5,
// then time - 2.5 + 1.
model DelayInAssert
  Real y = time;
  Real z;
equation
  z = delay(y + 1, 2.5);
  assert(abs(delay(y + 1, 2.5) - z) < 1e-9, "the delay in the assert disagrees with the equation");
  annotation(experiment(StopTime = 4));
end DelayInAssert;
