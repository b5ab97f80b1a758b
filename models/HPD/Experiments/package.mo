within HPD;
package Experiments "HPD experiments on the HBC trajectories: ramp, sine, holding, and the gain test"
  annotation(Documentation(info = "<html>
<p>Each experiment carries an <code>experiment</code> annotation, e.g.
<code>hydrosim simulate HPD.Experiments.SineTracking</code>.</p>
</html>"));
end Experiments;
