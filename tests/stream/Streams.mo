within;
package Streams "Stream connectors (spec 15): sources, sinks, junctions and a mixing volume"
  connector FluidPort
    Real p "Pressure";
    flow Real m_flow "Mass flow rate into the component";
    stream Real h_outflow "Specific enthalpy close to the port when flowing out";
  end FluidPort;

  model Source "A mass flow out of the port at a fixed enthalpy"
    parameter Real m0 = 1 "Outflow at time 0";
    parameter Real rate = 0 "Change of the outflow per second";
    parameter Real h = 1e5;
    FluidPort port;
    Real h_in "What would flow in";
  equation
    port.m_flow = -(m0 + rate*time);
    port.h_outflow = h;
    h_in = inStream(port.h_outflow);
  end Source;

  model Sink "A fixed pressure taking what arrives"
    parameter Real p = 1e5;
    parameter Real h = 0 "Enthalpy it would give back";
    FluidPort port;
    Real h_in "The enthalpy arriving";
  equation
    port.p = p;
    port.h_outflow = h;
    h_in = inStream(port.h_outflow);
  end Sink;

  model SourceSink "One-to-one: inStream is the other side's outflow"
    Source source(m0 = 2, h = 3e5);
    Sink sink;
  equation
    connect(source.port, sink.port);
  end SourceSink;

  model Junction3 "Two sources and a sink in one connection set"
    Source a(m0 = 0.3, rate = 0.2, h = 1e5);
    Source b(m0 = 0.7, rate = -0.1, h = 4e5);
    Sink sink;
  equation
    connect(a.port, sink.port);
    connect(b.port, sink.port);
    annotation(experiment(StopTime = 2));
  end Junction3;

  model Tee "Three ports joined inside: outside connectors"
    FluidPort p1, p2, p3;
  equation
    connect(p1, p2);
    connect(p1, p3);
  end Tee;

  model TeeJunction "The junction of Junction3 through a Tee"
    Source a(m0 = 0.3, rate = 0.2, h = 1e5);
    Source b(m0 = 0.7, rate = -0.1, h = 4e5);
    Sink sink;
    Tee tee;
  equation
    connect(a.port, tee.p1);
    connect(b.port, tee.p2);
    connect(tee.p3, sink.port);
    annotation(experiment(StopTime = 2));
  end TeeJunction;

  model Boundary "A fixed pressure and enthalpy"
    parameter Real p = 1e5;
    parameter Real h = 1e5;
    FluidPort port;
  equation
    port.p = p;
    port.h_outflow = h;
  end Boundary;

  model Pump "A forced mass flow m from port_a to port_b, reversing with its sign"
    parameter Real amplitude = 1;
    parameter Real f = 1;
    FluidPort port_a, port_b;
    Real m "Flow from port_a to port_b";
    Real h_a "The enthalpy actually flowing at port_a";
    Real H_a "The enthalpy flow into port_a";
  equation
    m = amplitude*sin(2*3.141592653589793*f*time);
    port_a.m_flow = m;
    port_a.m_flow + port_b.m_flow = 0;
    port_a.h_outflow = inStream(port_b.h_outflow);
    port_b.h_outflow = inStream(port_a.h_outflow);
    h_a = actualStream(port_a.h_outflow);
    H_a = port_a.m_flow*actualStream(port_a.h_outflow);
  end Pump;

  model Reversal "Flow reversing through a pump between two boundaries"
    Boundary left(h = 1e5);
    Boundary right(h = 5e5);
    Pump pump;
  equation
    connect(left.port, pump.port_a);
    connect(pump.port_b, right.port);
    annotation(experiment(StopTime = 2, Interval = 0.01));
  end Reversal;

  model Volume "A perfectly mixed volume of fixed mass M"
    parameter Real M = 2;
    parameter Real h_start = 1e5;
    FluidPort port_a, port_b;
    Real h(start = h_start, fixed = true);
  equation
    port_a.p = port_b.p;
    port_a.m_flow + port_b.m_flow = 0;
    M*der(h) = port_a.m_flow*actualStream(port_a.h_outflow)
      + port_b.m_flow*actualStream(port_b.h_outflow);
    port_a.h_outflow = h;
    port_b.h_outflow = h;
  end Volume;

  model MixingVolume "Two sources mixing into a volume that drains into a sink"
    Source a(m0 = 0.3, h = 1e5);
    Source b(m0 = 0.5, h = 4e5);
    Volume volume(M = 2, h_start = 2e5);
    Sink sink;
  equation
    connect(a.port, volume.port_a);
    connect(b.port, volume.port_a);
    connect(volume.port_b, sink.port);
    annotation(experiment(StopTime = 10, Interval = 0.1, Tolerance = 1e-10));
  end MixingVolume;

  model Unconnected "An open port: inStream is its own outflow, its flow is zero"
    Boundary open(h = 7e5);
    Real h_in = inStream(open.port.h_outflow);
    Real m = open.port.m_flow;
  end Unconnected;
end Streams;
