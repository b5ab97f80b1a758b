within HydroSim;
package Interfaces "Connectors and partial base classes"
  connector HydraulicPort "Hydraulic port: absolute pressure and volume flow into the component"
    Units.Pressure p "Absolute pressure at the port";
    flow Units.VolumeFlowRate q "Volume flow into the component through this port";
    annotation(Documentation(info = "<html>
<p>The fluid-power convention of HyLib and Hopsan: the potential is the absolute pressure
<code>p</code>, the flow variable is the volume flow <code>q</code>, positive <em>into</em> the
component. At a node the pressures are equal and the flows sum to zero.</p>
</html>"));
  end HydraulicPort;

  connector HydraulicPort_a = HydraulicPort "Hydraulic port a (by convention the inlet)";
  connector HydraulicPort_b = HydraulicPort "Hydraulic port b (by convention the outlet)";

  connector Flange "Translational flange: position and cut force"
    Units.Position s "Absolute position of the flange";
    flow Units.Force f "Cut force acting on the component at this flange";
    annotation(Documentation(info = "<html>
<p>As in the Modelica Standard Library: <code>s</code> is the absolute position, the flow
variable <code>f</code> the cut force, positive in the direction of +s when it acts on the
component.</p>
</html>"));
  end Flange;

  connector Flange_a = Flange "Translational flange a (left)";
  connector Flange_b = Flange "Translational flange b (right)";

  connector RotFlange "Rotational flange: angle and cut torque"
    Units.Angle phi "Absolute rotation angle of the flange";
    flow Units.Torque tau "Cut torque acting on the component at this flange";
    annotation(Documentation(info = "<html>
<p>As in the Modelica Standard Library: angle <code>phi</code> and cut torque
<code>tau</code> (flow), positive in the direction of +phi when it acts on the component.</p>
</html>"));
  end RotFlange;

  connector RealInput = input Real "Real signal input";
  connector RealOutput = output Real "Real signal output";
  connector BooleanInput = input Boolean "Boolean signal input";
  connector BooleanOutput = output Boolean "Boolean signal output";

  partial model PartialTwoPort "Two hydraulic ports, no storage: the flow in at a leaves at b"
    HydraulicPort_a port_a "Inlet (positive flow enters here)";
    HydraulicPort_b port_b "Outlet";
    Units.PressureDifference dp "Pressure drop port_a.p - port_b.p";
    Units.VolumeFlowRate q "Volume flow from port_a to port_b";
  equation
    dp = port_a.p - port_b.p;
    q = port_a.q;
    port_a.q + port_b.q = 0;
    annotation(Documentation(info = "<html>
<p>Base of orifices, valves and pipes without compliance: dp = p_a - p_b, q = q_a = -q_b.
An extending class adds one equation relating q and dp.</p>
</html>"));
  end PartialTwoPort;

  partial model PartialLine "Two hydraulic ports a and b: the interface every line of Lines has"
    HydraulicPort_a port_a "End a";
    HydraulicPort_b port_b "End b";
    annotation(Documentation(info = "<html>
<p>The constraining class of a replaceable line: <code>Lines.InertancePipe</code>,
<code>Lines.SegmentedLine</code> and <code>Lines.TLMLine</code> all have exactly these two
ports (the flows positive into the line), so a circuit declares
<code>replaceable Lines.InertancePipe line constrainedby Interfaces.PartialLine</code> and a
variant redeclares it. No equations: how the flows at the two ends relate is the line's
model.</p>
</html>"));
  end PartialLine;

  partial model PartialCompliant "Two translational flanges with a force between them"
    Flange_a flange_a "Left flange";
    Flange_b flange_b "Right flange";
    Units.Position s_rel "Relative position flange_b.s - flange_a.s";
    Units.Velocity v_rel "Relative velocity der(s_rel)";
    Units.Force f "Force in the element (tension positive): pulls flange_b towards flange_a";
  equation
    s_rel = flange_b.s - flange_a.s;
    v_rel = der(s_rel);
    flange_b.f = f;
    flange_a.f = -f;
    annotation(Documentation(info = "<html>
<p>Base of springs and dampers (as Modelica.Mechanics.Translational.Interfaces.PartialCompliant):
flange_b.f = f, flange_a.f = -f, s_rel = s_b - s_a.</p>
</html>"));
  end PartialCompliant;

  partial block SISO "Single input, single output block"
    RealInput u "Input signal";
    RealOutput y "Output signal";
    annotation(Documentation(info = "<html><p>Block with one Real input u and one Real output y.</p></html>"));
  end SISO;

  partial block SO "Single output block (a source)"
    RealOutput y "Output signal";
    annotation(Documentation(info = "<html><p>Block with one Real output y and no input.</p></html>"));
  end SO;

  partial block SI2SO "Two inputs, one output"
    RealInput u1 "First input";
    RealInput u2 "Second input";
    RealOutput y "Output signal";
    annotation(Documentation(info = "<html><p>Block with two Real inputs u1, u2 and one Real output y.</p></html>"));
  end SI2SO;

  annotation(Documentation(info = "<html>
<p>Connectors: hydraulic port (p, flow q into the component), translational flange (s, flow f),
rotational flange (phi, flow tau), Real and Boolean signals. Partial base classes for
two-port restrictions, lines, compliant mechanical elements and signal blocks.</p>
</html>"));
end Interfaces;
