// Item 1: `extends` of a class declared in the same class (spec 5.6.1), local classes side
// by side, replaceable local classes, and a protected local class of a base (spec 4.1).
package LocalClasses
  model ExtendsLocal
    model Base
      Integer x = 2;
    end Base;
    extends Base;
  equation
    assert(x == 2, "x is the inherited 2");
  end ExtendsLocal;

  model Circuit
    connector Pin
      Real v;
      flow Real i;
    end Pin;
    partial model TwoPin
      Pin p;
      Pin n;
      Real v;
      Real i;
    equation
      v = p.v - n.v;
      0 = p.i + n.i;
      i = p.i;
    end TwoPin;
    model Capacitor
      extends TwoPin;
      parameter Real C = 2;
    equation
      i = C * der(v);
    end Capacitor;
    model Resistor
      extends TwoPin;
      parameter Real R = 0.5;
    equation
      v = R * i;
    end Resistor;
    model Ground
      Pin p;
    equation
      p.v = 0;
    end Ground;
    Capacitor c(v(start = 1, fixed = true));
    Resistor r;
    Ground g;
  equation
    connect(c.p, r.p);
    connect(c.n, r.n);
    connect(c.n, g.p);
    annotation(experiment(StopTime = 1));
  end Circuit;

  model Replaceable
    replaceable model Part
      Real y = 1;
    end Part;
    model Other
      Real y = 5;
    end Other;
    Part part;
    parameter Real expected = 1;
  equation
    assert(part.y == expected, "the replaceable class in use");
  end Replaceable;

  model Redeclared
    extends Replaceable(redeclare model Part = Other, expected = 5);
  end Redeclared;

  model A
  protected
    model B
      Real z = 3;
    end B;
  end A;
  model InheritsProtected
    extends A;
    B b;
  equation
    assert(b.z == 3, "the protected class of the base");
  end InheritsProtected;

  model ProtectedFromOutside
    A.B b;
  end ProtectedFromOutside;

  model ExtendsOwnComponentClass
    // Elements that come in through extends are not used to find the base (spec 5.6.1).
    extends A;
    extends B;
  end ExtendsOwnComponentClass;
end LocalClasses;
