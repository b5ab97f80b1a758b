// A pressure source feeding a volume through two orifices in series, drained to a tank:
// connectors with a potential and a flow, connection sets over two levels, extends with
// modifiers.
package Circuit
  type Pressure = Real(final unit = "Pa", min = 0);
  type VolumeFlowRate = Real(final unit = "m3/s");

  connector Port "Hydraulic port: pressure and volume flow into the component"
    Pressure p;
    flow VolumeFlowRate q;
  end Port;

  partial model TwoPort
    Port a;
    Port b;
    VolumeFlowRate q "Flow from a to b";
  equation
    a.q = q;
    b.q = -q;
  end TwoPort;

  model Orifice "Laminar orifice, q = G dp"
    extends TwoPort;
    parameter Real G(unit = "m3/(s.Pa)") = 1e-9 "Conductance";
  equation
    q = G * (a.p - b.p);
  end Orifice;

  model Volume "Oil volume with bulk modulus E"
    parameter Real V(unit = "m3") = 1e-3;
    parameter Real E(unit = "Pa") = 1.4e9;
    Port port;
  equation
    der(port.p) = E / V * port.q;
  end Volume;

  model Source "Constant pressure"
    parameter Pressure p0 = 1e7;
    Port port;
  equation
    port.p = p0;
  end Source;

  model System
    Source supply(p0 = 1e7);
    Orifice o1(G = 2e-9);
    Orifice o2;
    Volume vol(V = 2e-3, port(p(start = 1e5, fixed = true)));
    Source tank(p0 = 8e5);
  equation
    connect(supply.port, o1.a);
    connect(o1.b, o2.a);
    connect(o2.b, vol.port);
    connect(vol.port, tank.port);
  end System;
end Circuit;
