within;
package HydroSim "Fluid power component library: oil, ports, orifices, valves, volumes, lines, cylinders, mechanics, controllers"
  annotation(Documentation(info = "<html>
<p>HydroSim is the component library of hydrosim, written in Modelica and embedded in the
binary. It does not depend on the Modelica Standard Library.</p>
<h4>Conventions</h4>
<ul>
<li>SI units inside every model (Pa, m^3/s, m, s, kg); bar and l/min are only
<code>displayUnit</code>s.</li>
<li>Hydraulic ports carry the absolute pressure <code>p</code> and the volume flow
<code>q</code> <em>into</em> the component (<code>flow</code> variable), the fluid-power
convention of HyLib and Hopsan.</li>
<li>Translational flanges carry the position <code>s</code> and the cut force <code>f</code>
(<code>flow</code>), rotational flanges the angle <code>phi</code> and the cut torque
<code>tau</code>, with the sign rules of the Modelica Standard Library.</li>
<li>Components that own a pressure state (volumes, accumulators, cylinder chambers) are
<em>capacitive</em> (C-type); orifices, valves and pipes are <em>resistive or inductive</em>
(Q-type). Capacitive components may share a node; then exactly one of them may fix the
initial pressure (<code>fixPressure</code>), the others set <code>fixPressure = false</code>.</li>
<li>The oil properties are a record <code>Fluids.Oil</code> (parameter <code>oil</code> in every
component that needs them), by default the oil of the HBC and HPD rigs.</li>
</ul>
<p>Every package has small circuits in <code>HydroSim.Examples</code> that the test suite
simulates and compares with analytic solutions.</p>
</html>"));
end HydroSim;
