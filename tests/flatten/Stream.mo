// Stream connectors are not supported yet: their connections and `inStream` are errors that
// name the construct.
model Stream
  connector FluidPort
    Real p;
    flow Real m_flow;
    stream Real h_outflow;
  end FluidPort;
  model Source
    FluidPort port;
  equation
    port.p = 1e5;
    port.h_outflow = 1e5;
  end Source;
  Source a;
  Source b;
  Real h;
equation
  connect(a.port, b.port);
  h = inStream(a.port.h_outflow);
end Stream;
