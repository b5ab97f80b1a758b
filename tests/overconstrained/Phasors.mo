// Overconstrained connection graphs with loops (spec 9.4.2), written small in the style of
// Modelica.Electrical.QuasiStatic: phasors as (re, im) pairs, each pin carrying a reference
// angle whose record declares `equalityConstraint` (residue of size 0).
package Phasors
  record Reference
    Real gamma;
    function equalityConstraint
      input Reference reference1;
      input Reference reference2;
      output Real residue[0];
    algorithm
    end equalityConstraint;
  end Reference;
  connector Pin
    Real vr;
    Real vi;
    flow Real ir;
    flow Real ii;
    Reference reference;
  end Pin;
  partial model TwoPin
    Pin p;
    Pin n;
    Real vr = p.vr - n.vr;
    Real vi = p.vi - n.vi;
    Real ir = p.ir;
    Real ii = p.ii;
    Real omega;
    Boolean pRooted = Connections.rooted(p.reference);
  equation
    Connections.branch(p.reference, n.reference);
    p.reference.gamma = n.reference.gamma;
    omega = der(p.reference.gamma);
    p.ir + n.ir = 0;
    p.ii + n.ii = 0;
  end TwoPin;
  model Resistor
    extends TwoPin;
    parameter Real R = 1;
  equation
    vr = R * ir;
    vi = R * ii;
  end Resistor;
  model Inductor "v = j omega L i"
    extends TwoPin;
    parameter Real L = 1;
  equation
    vr = -omega * L * ii;
    vi = omega * L * ir;
  end Inductor;
  model Capacitor "i = j omega C v"
    extends TwoPin;
    parameter Real C = 1;
  equation
    ir = -omega * C * vi;
    ii = omega * C * vr;
  end Capacitor;
  model Source "The voltage V + j 0 at angular frequency w; the definite root"
    extends TwoPin;
    parameter Real V = 1;
    parameter Real w = 1;
    Boolean isRoot = Connections.isRoot(p.reference);
  equation
    Connections.root(p.reference);
    omega = w;
    vr = V;
    vi = 0;
  end Source;
  model Ground
    Pin pin;
    Boolean isRoot = Connections.isRoot(pin.reference);
  equation
    Connections.potentialRoot(pin.reference, 256);
    if Connections.isRoot(pin.reference) then
      pin.reference.gamma = 0;
    end if;
    pin.vr = 0;
    pin.vi = 0;
  end Ground;
  model Ring "R in series with L parallel to C: two loops of the virtual connection graph"
    Source source(V = 1, w = 1, p.reference.gamma(start = 0, fixed = true));
    Resistor z1(R = 1);
    Inductor z2(L = 1);
    Capacitor z3(C = 0.5);
    Ground ground;
  equation
    connect(source.p, z1.p);
    connect(z1.n, z2.p);
    connect(z1.n, z3.n);
    connect(z2.n, source.n);
    connect(z3.p, source.n);
    connect(ground.pin, source.n);
    annotation(experiment(StopTime = 1));
  end Ring;
  model RingNoRoot "A ring with a potential root only (the ground)"
    Resistor z1(R = 1);
    Resistor z2(R = 2);
    Ground ground;
  equation
    connect(z1.n, z2.p);
    connect(z2.n, z1.p);
    connect(ground.pin, z1.p);
  end RingNoRoot;
  model Conditional "A conditional resistor that is off: its connects leave the graph"
    parameter Boolean useExtra = false;
    Source source(p.reference.gamma(start = 0, fixed = true));
    Resistor z1(R = 2);
    Resistor extra(R = 1) if useExtra;
    Ground ground;
  equation
    connect(source.p, z1.p);
    connect(source.p, extra.p);
    connect(z1.n, source.n);
    connect(extra.n, source.n);
    connect(ground.pin, source.n);
  end Conditional;
  model ConditionalOn = Conditional(useExtra = true);
  model DoubleRoot "Two definite roots joined by a branch: no spanning tree"
    extends TwoPin;
  equation
    Connections.root(p.reference);
    Connections.root(n.reference);
    omega = 1;
    vr = 1;
    vi = 0;
  end DoubleRoot;
  model DoubleRootCircuit
    DoubleRoot d(p.reference.gamma(start = 0, fixed = true));
    Resistor r;
  equation
    connect(d.p, r.p);
    connect(r.n, d.n);
  end DoubleRootCircuit;
  model BranchLoop "Three branches closing a loop"
    Pin a;
    Pin b;
    Pin c;
  equation
    Connections.root(a.reference);
    Connections.branch(a.reference, b.reference);
    Connections.branch(b.reference, c.reference);
    Connections.branch(c.reference, a.reference);
  end BranchLoop;
  model BranchLoopCircuit
    BranchLoop l;
  end BranchLoopCircuit;
  model Closed "A resistor alone in a closed model: its set has no root"
    Resistor r;
  end Closed;
end Phasors;
