within HydroSim;
package Sensors "Ideal sensors: pressure, flow, power, energy, position, velocity, force"
  model PressureSensor "Absolute pressure at a port"
    Interfaces.HydraulicPort port "Measured port (takes no flow)";
    Interfaces.RealOutput p(unit = "Pa") "Absolute pressure";
  equation
    port.q = 0;
    p = port.p;
    annotation(Documentation(info = "<html><p>p = port.p; the sensor draws no flow.</p></html>"));
  end PressureSensor;

  model DifferentialPressureSensor "Pressure difference between two ports"
    Interfaces.HydraulicPort_a port_a "Port a";
    Interfaces.HydraulicPort_b port_b "Port b";
    Interfaces.RealOutput dp(unit = "Pa") "port_a.p - port_b.p";
  equation
    port_a.q = 0;
    port_b.q = 0;
    dp = port_a.p - port_b.p;
    annotation(Documentation(info = "<html><p>dp = p_a - p_b; no flow through the sensor.</p></html>"));
  end DifferentialPressureSensor;

  model FlowSensor "Volume flow through the sensor, from a to b"
    extends Interfaces.PartialTwoPort;
    Interfaces.RealOutput q_out(unit = "m3/s") "Flow from port_a to port_b";
  equation
    dp = 0;
    q_out = q;
    annotation(Documentation(info = "<html><p>An ideal flow meter in series: no pressure drop, q_out = port_a.q.</p></html>"));
  end FlowSensor;

  model PowerSensor "Hydraulic power p q carried through the sensor from a to b"
    extends Interfaces.PartialTwoPort;
    Interfaces.RealOutput P(unit = "W") "Hydraulic power port_a.p * q";
  equation
    dp = 0;
    P = port_a.p * q;
    annotation(Documentation(info = "<html>
<p>P = p q, the hydraulic power (pressure times volume flow) that passes from a to b at the
absolute pressure p. For the power taken from a supply at p_S use it right at the supply.</p>
</html>"));
  end PowerSensor;

  model EnergyMeter "Hydraulic energy: the time integral of p q through the sensor"
    extends Interfaces.PartialTwoPort;
    Interfaces.RealOutput W(unit = "J") "Energy passed from a to b since the start";
    Units.Power P "Hydraulic power p q";
  initial equation
    W = 0;
  equation
    dp = 0;
    P = port_a.p * q;
    der(W) = P;
    annotation(Documentation(info = "<html>
<p>W(t) = integral from the start to t of p(t') q(t') dt', with p the absolute pressure at
the meter and q the flow from a to b. The energy consumption of the rigs, the integral of
p_S Q_S, is this meter placed at the supply (flow back into the supply counts negative).</p>
</html>"));
  end EnergyMeter;

  model PositionSensor "Position of a flange"
    Interfaces.Flange flange "Measured flange (no force)";
    Interfaces.RealOutput s(unit = "m") "Position";
  equation
    flange.f = 0;
    s = flange.s;
    annotation(Documentation(info = "<html><p>s = flange.s.</p></html>"));
  end PositionSensor;

  model VelocitySensor "Velocity of a flange"
    Interfaces.Flange flange "Measured flange (no force)";
    Interfaces.RealOutput v(unit = "m/s") "Velocity der(flange.s)";
  equation
    flange.f = 0;
    v = der(flange.s);
    annotation(Documentation(info = "<html><p>v = der(flange.s).</p></html>"));
  end VelocitySensor;

  model ForceSensor "Force transmitted from flange_a to flange_b"
    Interfaces.Flange_a flange_a "Flange a";
    Interfaces.Flange_b flange_b "Flange b";
    Interfaces.RealOutput f(unit = "N") "Force flange_a.f (transmitted from a to b)";
  equation
    flange_a.s = flange_b.s;
    flange_a.f + flange_b.f = 0;
    f = flange_a.f;
    annotation(Documentation(info = "<html><p>A rigid link that measures the cut force f = flange_a.f.</p></html>"));
  end ForceSensor;

  annotation(Documentation(info = "<html><p>Ideal sensors: they neither take flow nor cause a pressure drop or motion.</p></html>"));
end Sensors;
