within;
package HBC030 "The hydraulic buck converter HBC030 of Kogler/Scheidl et al. (Part I) and its experiments"
  annotation(Documentation(info = "<html>
<p>The converter of the paper (Fig. 1, Fig. 10, Tab. 1) built from <code>HydroSim</code>
components exactly as shared/rigs.md specifies it: two 2/2 switching valves driven by a
100 Hz PWM, two check valves (static, or with plate dynamics), a 0.5 cm3 dead volume, the
1.15 m inertance pipe as a transmission line (method of characteristics) and the piston
accumulator at the output. <code>Converter</code> is the reusable subsystem with the ports
S, T, A and the signed duty ratio input; <code>LinearDrive</code> is the cylinder with the
dead load and stick-slip friction (shared with the HPD rig); <code>Experiments</code> holds
the runnable experiments of the paper.</p>
<p>Assumed parameters (not in the paper) are marked <em>assumed</em> in their description
strings; change them with modifiers or <code>hydrosim simulate ... --set NAME=VALUE</code>.</p>
</html>"));
end HBC030;
