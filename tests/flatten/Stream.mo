// Two stream connectors connected: `inStream` of one is the other's `h_outflow` (spec 15.2);
// tests/stream_connectors.rs has the mixing cases.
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
