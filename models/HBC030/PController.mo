within HBC030;
block PController "Position P-controller of paper Fig. 12: y = clamp(y_0 + K_P (x_ref - x), yMin, yMax)"
  import HydroSim.Units;
  parameter Real K_P(unit = "1/m") = 50 "Gain: duty ratio (or spool stroke) per metre of position error";
  parameter Real y_0(unit = "1") = 0 "Offset added to the output (the holding duty ratio in the complementary mode)";
  parameter Real yMax(unit = "1") = 1 "Upper limit of the output";
  parameter Real yMin(unit = "1") = -1 "Lower limit of the output";
  HydroSim.Interfaces.RealInput x_ref(unit = "m") "Reference position";
  HydroSim.Interfaces.RealInput x(unit = "m") "Measured position";
  HydroSim.Interfaces.RealOutput y(unit = "1") "Duty ratio (HBC) or spool command (HPD)";
  Units.Length e "Position error x_ref - x (signed)";
equation
  e = x_ref - x;
  y = noEvent(max(yMin, min(yMax, y_0 + K_P * e)));
  annotation(Documentation(info = "<html>
<p>The P-controller of shared/rigs.md: kappa = clamp(K_P (x_ref - x), -1, 1) for the HBC in
the signed mode, clamp(y_0 + K_P e, 0, 1) with the holding duty y_0 in the complementary
mode, and the HPD spool command y = clamp(K_P e, -1, 1). The HBC samples its output every
switching period (in its PWM), the HPD valve follows it continuously.</p>
</html>"));
end PController;
