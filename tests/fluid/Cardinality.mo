package Cardinality "cardinality(c) (spec 3.7.4.3): connects counted inside and outside"
  connector Pin
    Real v;
    flow Real i;
  end Pin;

  model Source "holds its pin at 5 V"
    Pin p;
  equation
    p.v = 5;
  end Source;

  model Counted "grounds its pin when unconnected, else a 5 Ohm load; c is the count"
    Pin p;
    Real c;
  equation
    if cardinality(p) == 0 then
      p.v = 0;
    else
      p.i = p.v / 5;
    end if;
    if cardinality(p) == 0 then
      c = 0;
    elseif cardinality(p) == 1 then
      c = 1;
    else
      c = 2;
    end if;
    assert(cardinality(p) <= 2, "at most two connections");
  end Counted;

  model Ports "an array of pins, each counted in a for-equation"
    Pin q[3];
    Real c[3];
  equation
    for i in 1:3 loop
      if cardinality(q[i]) == 0 then
        q[i].v = 0;
        c[i] = 0;
      else
        q[i].i = q[i].v / 5;
        c[i] = 1;
      end if;
    end for;
  end Ports;

  model Wrapper "its own connect counts for the inner component's pin"
    Pin p;
    Counted inside;
  equation
    connect(p, inside.p);
  end Wrapper;

  model Test
    Counted none;
    Source src1;
    Counted one;
    Source src2;
    Counted two;
    Counted probe;
    Source src3;
    Ports ports;
    Source src4;
    Wrapper wrapped;
  equation
    connect(src1.p, one.p);
    connect(src2.p, two.p);
    connect(two.p, probe.p);
    for i in 1:2 loop
      connect(src3.p, ports.q[i]);
    end for;
    connect(src4.p, wrapped.p);
  end Test;

  model NotAConnector "the argument must be a connector"
    Real x;
  equation
    x = 1;
    assert(cardinality(x) == 0, "never");
  end NotAConnector;
end Cardinality;
