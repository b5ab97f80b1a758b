// Conditional components (spec 4.4.5): a disabled component and the connections that reach
// it are removed, in for-loops and through nested components too.
package Conditional
  connector Pin
    Real v;
    flow Real i;
  end Pin;
  model Resistor
    Pin p;
    Pin n;
    parameter Real R = 1;
  equation
    p.i + n.i = 0;
    p.v - n.v = R * p.i;
  end Resistor;
  model Ground
    Pin p;
  equation
    p.v = 0;
  end Ground;
  model Branch "A resistor, or a short circuit when it is disabled"
    parameter Boolean use_r = true;
    Pin a;
    Pin b;
    Resistor r if use_r;
  equation
    connect(a, r.p);
    connect(r.n, b);
    if not use_r then
      a.v = b.v;
      a.i + b.i = 0;
    end if;
  end Branch;
  model System
    parameter Boolean use_r = false;
    parameter Integer n = 2;
    Resistor r if use_r;
    Resistor rs[n] if use_r;
    Resistor kept if not use_r;
    Branch b(use_r = false);
    Ground g;
    Real y;
  equation
    connect(r.p, g.p);
    connect(r.n, g.p);
    for i in 1:n loop
      connect(rs[i].p, g.p);
      connect(rs[i].n, r.p);
    end for;
    connect(kept.p, g.p);
    connect(kept.n, g.p);
    connect(b.r.n, g.p);
    connect(b.a, g.p);
    connect(b.b, g.p);
    if use_r then
      y = r.p.v;
    else
      y = kept.p.i;
    end if;
  end System;
  model Enabled
    extends System(use_r = true);
  end Enabled;
  model Used
    parameter Boolean b = false;
    Resistor r if b;
    Real x;
  equation
    x = r.p.v;
  end Used;
  model Dynamic
    Real x;
    Resistor r if x > 0;
  equation
    der(x) = 1;
  end Dynamic;
  model NotBoolean
    Resistor r if 1;
  end NotBoolean;
end Conditional;
