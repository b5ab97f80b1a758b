// Item 5: overconstrained connectors (spec 9.4) on a tree-shaped connection graph: a
// source defines the reference angle (root), two loads pass it on (branches).
package Overconstrained
  type ReferenceAngle
    extends Real(unit = "rad");
    function equalityConstraint
      input ReferenceAngle theta1;
      input ReferenceAngle theta2;
      output Real residue[0];
    algorithm
    end equalityConstraint;
  end ReferenceAngle;
  connector Plug
    Real v;
    flow Real i;
    ReferenceAngle theta;
  end Plug;
  model Source
    Plug p;
    parameter Real V = 10;
    parameter Real w = 2;
    Boolean isRoot = Connections.isRoot(p.theta);
  equation
    Connections.root(p.theta);
    p.theta = w * time;
    p.v = V;
  end Source;
  model Line
    Plug a;
    Plug b;
    parameter Real R = 1;
    Boolean aRooted = Connections.rooted(a.theta);
  equation
    Connections.branch(a.theta, b.theta);
    a.theta = b.theta;
    a.v - b.v = R * a.i;
    a.i + b.i = 0;
  end Line;
  model Load
    Plug p;
    parameter Real R = 4;
    Boolean isRoot;
  equation
    Connections.potentialRoot(p.theta);
    isRoot = Connections.isRoot(p.theta);
    if Connections.isRoot(p.theta) then
      p.theta = 0;
    end if;
    p.v = R * p.i;
  end Load;
  model Tree
    Source source;
    Line line(R = 1);
    Load load(R = 4);
  equation
    connect(source.p, line.a);
    connect(line.b, load.p);
    annotation(experiment(StopTime = 1));
  end Tree;
  model Reversed
    Source source;
    Line line;
    Load load;
  equation
    connect(source.p, line.b);
    connect(line.a, load.p);
  end Reversed;
  model LoadOnly
    Load load;
  end LoadOnly;
  model Loop
    Source source;
    Line l1;
    Line l2;
    Load load;
  equation
    connect(source.p, l1.a);
    connect(source.p, l2.a);
    connect(l1.b, l2.b);
    connect(l2.b, load.p);
  end Loop;
  model NotAnOperator
    Source source;
  equation
    Connections.join(source.p.theta);
  end NotAnOperator;
  model NotAComponent
    Source source;
    Boolean b = Connections.isRoot(1);
  end NotAComponent;
  model NoRoot
    Line line;
  end NoRoot;
  model TwoRoots
    Source s1;
    Source s2;
  equation
    connect(s1.p, s2.p);
  end TwoRoots;
end Overconstrained;
