within HBC030.Experiments;
model ComplementaryHolding "HBC in the complementary switching mode holding the load: it never rests"
  extends Holding(hbc(complementary = true), controller(y_0 = kappa_hold, yMin = 0));
  parameter Real kappa_hold(unit = "1") = (p_hold - p_T) / (p_S - p_T) "Ideal holding duty ratio (p_hold - p_T)/(p_S - p_T) = 0.60";
  annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-5), Documentation(info = "<html>
<p>Complementary switching (V_P for kappa T_P, V_T for the rest of the period) with the
holding duty ratio as the controller offset. Unlike the signed mode it switches every
period at rest and takes power from the supply (rigs.md: about 40 W in an independent
model).</p>
</html>"));
end ComplementaryHolding;
