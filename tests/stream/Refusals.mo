within;
package Refusals "Stream rules broken (spec 15.1, 15.2, 9.3), each alone"
  connector NoFlow
    Real p;
    stream Real h;
  end NoFlow;

  connector TwoFlows
    Real p1, p2;
    flow Real m1, m2;
    stream Real h;
  end TwoFlows;

  connector Port
    Real p;
    flow Real m_flow;
    stream Real h;
  end Port;

  connector Plain
    Real p;
    flow Real m_flow;
    Real h;
  end Plain;

  model WithoutFlow
    NoFlow port;
  equation
    port.p = 1e5;
    port.h = 1e3;
  end WithoutFlow;

  model WithTwoFlows
    TwoFlows port;
  equation
    port.p1 = 1e5;
    port.p2 = 1e5;
    port.h = 1e3;
  end WithTwoFlows;

  model InStreamOfPotential
    Port port;
    Real x;
  equation
    port.p = 1e5;
    port.h = 1e3;
    x = inStream(port.p);
  end InStreamOfPotential;

  model ActualStreamOfExpression
    Port port;
    Real x;
  equation
    port.p = 1e5;
    port.h = 1e3;
    x = actualStream(2*port.h);
  end ActualStreamOfExpression;

  model StreamToPotential
    Port a;
    Plain b;
  equation
    connect(a, b);
    a.p = 1e5;
    a.h = 1e3;
    b.h = 2e3;
  end StreamToPotential;
  model Source
    Port port;
  equation
    port.m_flow = -1;
    port.h = 1e5;
  end Source;

  model ForgetfulSink "Does not say what it would give back: port.h has no equation"
    Port port;
  equation
    port.p = 1e5;
  end ForgetfulSink;

  model Tee
    Port p1, p2;
  equation
    connect(p1, p2);
  end Tee;

  model Unbalanced "Only the sink is short of an equation; the tee's stream equations count"
    Source source;
    Tee tee;
    ForgetfulSink sink;
  equation
    connect(source.port, tee.p1);
    connect(tee.p2, sink.port);
  end Unbalanced;
end Refusals;
