within;
package FluidPower "Hydraulic components for fluid power circuits"
  constant Real pi = 3.14159265358979 "Circle constant";

  type Pressure = Real(final quantity = "Pressure", final unit = "Pa", displayUnit = "bar", nominal = 1e5);
  type AbsolutePressure = Pressure(min = 0) "Pressure above vacuum";
  type VolumeFlowRate = Real(final quantity = "VolumeFlowRate", final unit = "m3/s", displayUnit = "l/min");
  type OilVolume = Real(final quantity = "Volume", final unit = "m3", min = 0);
  type BulkModulus = Real(final quantity = "Pressure", final unit = "Pa", min = 0);
  type Area = Real(final unit = "m2", min = 0);
  type Length = Real(final unit = "m");
  type Velocity = Real(final unit = "m/s");
  type Force = Real(final unit = "N");
  type Mass = Real(final unit = "kg", min = 0);

  connector Port "Hydraulic port: pressure and volume flow into the component"
    Pressure p "Pressure at the port";
    flow VolumeFlowRate q "Volume flow rate into the component";
    annotation(Icon(graphics = {Ellipse(extent = {{-100, -100}, {100, 100}}, fillColor = {0, 127, 255}, fillPattern = FillPattern.Solid)}));
  end Port;

  function regRoot "Signed square root, regularised to be C1 at the origin"
    input Real x "Argument";
    input Real delta = 0.01 "Half width of the regularisation band, > 0";
    output Real y "sign(x)*sqrt(abs(x)) for abs(x) >= delta";
  protected
    Real ax "Magnitude of the argument";
  algorithm
    ax := abs(x);
    if ax >= delta then
      y := sign(x)*sqrt(ax);
    else
      // Odd cubic matching value and slope of the square root at abs(x) = delta.
      y := x/sqrt(delta)*(1.25 - 0.25*(x/delta)^2);
    end if;
    annotation(smoothOrder = 1, Documentation(info = "<html>
<p>Returns sign(x)&middot;sqrt(|x|) outside the band |x| &lt; delta and an odd cubic
inside it, so that the result and its first derivative are continuous. The slope at the
origin is finite: 1.25/sqrt(delta).</p>
</html>"));
  end regRoot;

  partial model TwoPort "Component with two hydraulic ports and no storage"
    Port port_a "Inlet" annotation(Placement(transformation(extent = {{-110, -10}, {-90, 10}})));
    Port port_b "Outlet" annotation(Placement(transformation(extent = {{90, -10}, {110, 10}})));
    Pressure dp "Pressure drop port_a.p - port_b.p";
    VolumeFlowRate q "Volume flow rate from port_a to port_b";
  equation
    dp = port_a.p - port_b.p;
    q = port_a.q;
    port_a.q + port_b.q = 0 "No storage of oil";
  end TwoPort;

  model Orifice "Turbulent orifice: square-root law with a C1 laminar transition"
    extends TwoPort;
    parameter VolumeFlowRate Q_N = 10/60000 "Nominal flow (10 l/min)";
    parameter Pressure dp_N = 5e5 "Pressure drop at the nominal flow (5 bar)";
    parameter Real opening(min = 0, max = 1) = 1 "Relative metering opening";
    parameter Real dp_reg(min = 1e-6) = 1e-3 "Transition band as a fraction of dp_N";
  equation
    q = opening*Q_N*regRoot(dp/dp_N, dp_reg);
    annotation(Documentation(info = "<html>
<p>q = a Q<sub>N</sub> sqrt(&Delta;p/&Delta;p<sub>N</sub>), signed, regularised by
<code>regRoot</code> for |&Delta;p| &lt; dp_reg &Delta;p<sub>N</sub>.</p>
</html>"));
  end Orifice;

  model Volume "Compressible oil volume: der(p) = E/V * sum of the inflows"
    parameter Integer nPorts = 2 "Number of ports";
    parameter OilVolume V = 0.5e-6 "Oil volume (0.5 cm3, assumed)";
    parameter BulkModulus E = 1.4e9 "Bulk modulus of the oil (assumed)";
    parameter Pressure p_start = 1e5 "Initial pressure";
    Port ports[nPorts] "Hydraulic connections";
    AbsolutePressure p(start = p_start, fixed = true) "Pressure in the volume";
  equation
    for i in 1:nPorts loop
      ports[i].p = p;
    end for;
    der(p) = E/V*sum(ports.q);
  end Volume;

  model Tank "Reservoir at constant pressure"
    parameter Pressure p_T = 8e5 "Tank pressure (8 bar, relief valve)";
    Port port;
  equation
    port.p = p_T;
    annotation(Documentation(info = "<html><p>Also used as the constant-pressure supply.</p></html>"));
  end Tank;

  record Friction "Friction of the cylinder (paper, Tab. 2)"
    parameter Real d_v(final unit = "N.s/m") = 200 "Viscous friction coefficient";
    parameter Force F_C = 100 "Coulomb friction force";
    parameter Force F_H = 400 "Stiction (breakaway) force";
    parameter Velocity v_0 = 0.01 "Stribeck velocity (assumed)";
  end Friction;

  model Cylinder "Single-rod cylinder lifting a dead load, annulus at supply pressure"
    parameter Length d_P = 0.032 "Piston diameter";
    parameter Length d_R = 0.020 "Rod diameter";
    parameter Mass m = 20 "Dead load";
    parameter Length stroke = 0.2 "Usable stroke (assumed)";
    parameter Real g(final unit = "m/s2") = 9.81 "Gravity";
    parameter Friction friction "Friction parameters";
    final parameter Area A_1 = pi*d_P^2/4 "Piston area";
    final parameter Area A_2 = A_1 - pi*d_R^2/4 "Annulus area";
    Port port_A "Piston chamber" annotation(Placement(transformation(extent = {{-10, -110}, {10, -90}})));
    Port port_S "Annulus chamber" annotation(Placement(transformation(extent = {{-10, 90}, {10, 110}})));
    Length x(start = 0.1, fixed = true) "Piston position";
    Velocity v(start = 0, fixed = true) "Piston velocity";
    Force F_F "Friction force";
  equation
    der(x) = v;
    F_F = friction.d_v*v + (friction.F_C + (friction.F_H - friction.F_C)*exp(-(v/friction.v_0)^2))*tanh(v/(1e-2*friction.v_0));
    m*der(v) = port_A.p*A_1 - port_S.p*A_2 - m*g - F_F;
    port_A.q = A_1*v;
    port_S.q = -A_2*v;
    assert(x >= -1e-3 and x <= stroke + 1e-3, "Piston left its stroke");
    annotation(Documentation(info = "<html>
<p>m der(v) = p<sub>A</sub> A<sub>1</sub> - p<sub>S</sub> A<sub>2</sub> - m g - F<sub>F</sub>,
with a Stribeck friction law regularised by tanh.</p>
</html>"));
  end Cylinder;

  package Examples "Circuits built from the components"
    model HoldLoad "Supply, two orifices as a pressure divider, and the cylinder"
      Tank supply(p_T = 100e5) "Supply, 100 bar" annotation(Placement(transformation(extent = {{-100, -10}, {-80, 10}})));
      Tank tank(p_T = 8e5) "Tank, 8 bar";
      Tank annulus(p_T = 100e5) "Supply pressure on the annulus";
      Orifice inlet(Q_N = 10/60000, dp_N = 5e5);
      Orifice outlet(Q_N = 10/60000, dp_N = 5e5, opening = 0.8);
      Volume node(nPorts = 3, V = 10e-6, p_start = 63e5) "Hose and port volume";
      Cylinder cylinder(m = 20, friction(d_v = 200, F_C = 100, F_H = 400));
    equation
      connect(supply.port, inlet.port_a) annotation(Line(points = {{-80, 0}, {-60, 0}}, color = {0, 127, 255}));
      connect(inlet.port_b, node.ports[1]);
      connect(node.ports[2], outlet.port_a);
      connect(outlet.port_b, tank.port);
      connect(node.ports[3], cylinder.port_A);
      connect(cylinder.port_S, annulus.port);
      annotation(
        experiment(StopTime = 1, Interval = 1e-3, Tolerance = 1e-6),
        Documentation(info = "<html>
<p>The orifices divide the supply pressure so that the piston chamber settles near
63 bar, where the piston force balances the annulus force, the load and the friction.</p>
</html>"));
    end HoldLoad;
  end Examples;

  annotation(Documentation(info = "<html>
<p>Components of hydraulic circuits: ports, orifices, oil volumes, tanks and a cylinder.
All quantities are in SI units.</p>
</html>"), version = "0.1.0");
end FluidPower;
