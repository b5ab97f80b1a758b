within HydroSim;
package Sources "Ideal pressure and flow sources and the tank"
  model PressureSource "Constant absolute pressure"
    parameter Units.Pressure p = 100e5 "Pressure imposed on the port";
    Interfaces.HydraulicPort port "Port held at pressure p";
  equation
    port.p = p;
    annotation(Documentation(info = "<html>
<p>An ideal pressure source: port.p = p for any flow (an infinitely stiff supply). The flow
port.q it delivers is set by the circuit; port.q &lt; 0 means oil leaves the source.</p>
</html>"));
  end PressureSource;

  model Tank "Reservoir at constant (atmospheric or preloaded) pressure"
    parameter Units.Pressure p = 1e5 "Tank pressure (absolute; the rigs use 8 bar)";
    Interfaces.HydraulicPort port "Tank connection";
  equation
    port.p = p;
    annotation(Documentation(info = "<html>
<p>A tank is a pressure source at low pressure: port.p = p. The default is atmospheric
pressure 1 bar absolute; the HBC rig keeps its tank line at 8 bar with a relief valve.</p>
</html>"));
  end Tank;

  model PressureSignal "Absolute pressure given by a signal"
    Interfaces.RealInput p_in(unit = "Pa") "Pressure to impose";
    Interfaces.HydraulicPort port "Port held at p_in";
  equation
    port.p = p_in;
    annotation(Documentation(info = "<html>
<p>An ideal pressure source whose pressure follows the input signal: port.p = p_in.</p>
</html>"));
  end PressureSignal;

  model FlowSource "Constant volume flow delivered into the circuit"
    parameter Units.VolumeFlowRate q = 1e-4 "Flow delivered out of the port into the circuit";
    Interfaces.HydraulicPort port "Delivering port";
  equation
    port.q = -q;
    annotation(Documentation(info = "<html>
<p>An ideal flow source: it delivers q into the circuit whatever the pressure, so port.q = -q
(port flows count into the component). It must feed a node with a volume or a path to a
pressure source.</p>
</html>"));
  end FlowSource;

  model FlowSignal "Volume flow given by a signal"
    Interfaces.RealInput q_in(unit = "m3/s") "Flow delivered into the circuit";
    Interfaces.HydraulicPort port "Delivering port";
  equation
    port.q = -q_in;
    annotation(Documentation(info = "<html>
<p>An ideal flow source driven by a signal: port.q = -q_in.</p>
</html>"));
  end FlowSignal;

  annotation(Documentation(info = "<html>
<p>Ideal sources: they impose a pressure or a flow regardless of the rest of the circuit.</p>
</html>"));
end Sources;
