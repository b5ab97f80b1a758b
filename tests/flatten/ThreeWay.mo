// Three loads on one node: the connection set {s.p, a.p, b.p, c.p} gives equal potentials
// and one flow sum of four currents; the top-level connector `probe`, connected to
// nothing, gets `probe.i = 0`.
model ThreeWay
  connector Pin
    Real v "Potential";
    flow Real i "Current into the component";
  end Pin;
  model Load
    parameter Real R = 1;
    Pin p;
    Pin n;
  equation
    p.v - n.v = R * p.i;
    p.i + n.i = 0;
  end Load;
  model VSource
    parameter Real V = 10;
    Pin p;
    Pin n;
  equation
    p.v - n.v = V;
    p.i + n.i = 0;
  end VSource;
  model Ground
    Pin p;
  equation
    p.v = 0;
  end Ground;
  VSource s(V = 10);
  Load a(R = 1);
  Load b(R = 2);
  Load c(R = 3);
  Ground g;
  Pin probe;
equation
  connect(s.p, a.p);
  connect(a.p, b.p);
  connect(b.p, c.p);
  connect(s.n, g.p);
  connect(a.n, g.p);
  connect(b.n, g.p);
  connect(c.n, g.p);
  probe.v = a.p.v;
end ThreeWay;
