within HBC030;
package Experiments "The paper's experiments with the HBC030: steady-state characteristics, ramp and sine tracking, holding"
  annotation(Documentation(info = "<html>
<p>Each experiment carries an <code>experiment</code> annotation:
<code>hydrosim simulate HBC030.Experiments.SineTracking</code> runs it with no other argument.
The drive experiments extend <code>PartialDrive</code> (supply, tank, converter, cylinder
with the dead load, P-controller, supply energy meter) and differ in the reference.</p>
</html>"));
end Experiments;
