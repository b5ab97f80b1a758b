within HydroSim;
package Restrictions "Orifices, throttles and fitting losses"
  function regRoot "Signed square root sign(dp) sqrt(|dp|), C1-regularised below dp_tr"
    input Units.PressureDifference dp "Pressure drop";
    input Units.PressureDifference dp_tr "Transition pressure (> 0)";
    output Real y(unit = "Pa(1/2)") "Regularised signed root";
  protected
    Real x(unit = "1") "dp / dp_tr";
  algorithm
    if abs(dp) >= dp_tr then
      y := sign(dp) * sqrt(abs(dp));
    else
      x := dp / dp_tr;
      y := sqrt(dp_tr) * x * (5 - x * x) / 4;
    end if;
    annotation(smoothOrder = 1, Documentation(info = "<html>
<p>Outside the band |dp| &lt; dp_tr the exact signed square root sign(dp) sqrt(|dp|).
Inside it the odd cubic</p>
<pre>  y = sqrt(dp_tr) x (5 - x^2) / 4,   x = dp/dp_tr</pre>
<p>which meets the root with equal value and equal slope at |dp| = dp_tr (continuously
differentiable, C1), rises monotonically, and has the finite slope
dy/ddp = 5/(4 sqrt(dp_tr)) at dp = 0, where the root itself has an infinite one. Inside
the band the cubic lies below the root, by at most 0.201 sqrt(dp_tr) (at |dp| = 0.165
dp_tr); at |dp| = dp_tr the two agree. Requires dp_tr &gt; 0.</p>
</html>"));
  end regRoot;

  model TurbulentOrifice "Sharp-edged orifice: square-root law from a nominal operating point"
    extends Interfaces.PartialTwoPort;
    parameter Units.VolumeFlowRate Q_N = 10 / 60000 "Nominal flow at dp_N (10 l/min)";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at the nominal flow (5 bar)";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation (default 1 % of dp_N)";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient Q_N/sqrt(dp_N)";
  equation
    assert(dp_tr > 0, "TurbulentOrifice: the transition pressure dp_tr must be positive");
    q = K * regRoot(dp, dp_tr);
    annotation(Documentation(info = "<html>
<p>Turbulent flow through a sharp-edged orifice, q = K sign(dp) sqrt(|dp|), with
K = Q_N / sqrt(dp_N) from the datasheet point (equivalently K = C_d A sqrt(2/rho)).</p>
<p>For |dp| &lt; dp_tr the law is replaced by the C1 cubic of <code>regRoot</code>: the slope at
dp = 0 is finite, 1.25 K / sqrt(dp_tr); for |dp| &ge; dp_tr the square-root law holds
exactly. Default dp_tr = 1 % of dp_N (0.05 bar for 5 bar). Assumptions: constant
discharge coefficient (fully turbulent, Re above ~100), incompressible flow through the
orifice. Defaults: the switching valves of the HBC, 10 l/min at 5 bar.</p>
</html>"));
  end TurbulentOrifice;

  model LaminarOrifice "Laminar restriction: flow proportional to the pressure drop"
    extends Interfaces.PartialTwoPort;
    parameter Units.VolumeFlowRate Q_N = 0.2 / 60000 "Flow at dp_N (default: 0.2 l/min)";
    parameter Units.PressureDifference dp_N = 100e5 "Pressure drop at Q_N (default: 100 bar)";
    final parameter Units.HydraulicConductance G = Q_N / dp_N "Conductance Q_N/dp_N";
  equation
    q = G * dp;
    annotation(Documentation(info = "<html>
<p>q = G dp with G = Q_N/dp_N. Models leakage gaps and capillaries (Hagen-Poiseuille: for a
tube G = pi d^4/(128 mu l)). Defaults: the spool leakage of the HPD proportional valve,
0.2 l/min at 100 bar. Valid for laminar flow (Re below ~2000).</p>
</html>"));
  end LaminarOrifice;

  model VariableOrifice "Turbulent orifice with an opening signal in [0, 1]"
    extends Interfaces.PartialTwoPort;
    parameter Units.VolumeFlowRate Q_N = 10 / 60000 "Nominal flow at full opening and dp_N";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at the nominal flow";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    parameter Units.HydraulicConductance G_leak = 0 "Laminar leakage conductance when closed";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient at full opening";
    Interfaces.RealInput opening(unit = "1") "Relative opening (clamped to [0, 1])";
    Units.PerUnit a "Opening actually used, clamped to [0, 1]";
  equation
    assert(dp_tr > 0, "VariableOrifice: the transition pressure dp_tr must be positive");
    a = noEvent(max(0, min(1, opening)));
    q = a * K * regRoot(dp, dp_tr) + G_leak * dp;
    annotation(Documentation(info = "<html>
<p>q = a K regRoot(dp, dp_tr) + G_leak dp, with a = clamp(opening, 0, 1) and
K = Q_N/sqrt(dp_N) at full opening: the flow area is proportional to the opening. See
<code>TurbulentOrifice</code> for the regularisation. Use it as an adjustable throttle
(resistive load of the steady-state characteristics in rigs.md).</p>
</html>"));
  end VariableOrifice;

  model Fitting "Pipe bend, elbow or other fitting: loss coefficient zeta"
    extends Interfaces.PartialTwoPort;
    parameter Units.Diameter d = 3e-3 "Inner diameter of the fitting (reference for the velocity)";
    parameter Real zeta(unit = "1", min = 0) = 0.3 "Loss coefficient (e.g. 90 degree bend r/d = 2: about 0.15-0.3; sharp elbow: about 1.1)";
    parameter Units.PressureDifference dp_tr = 100 "Transition pressure of the regularisation";
    parameter Fluids.Oil oil "Oil properties";
    final parameter Units.Area A = 3.141592653589793 / 4 * d ^ 2 "Flow cross-section";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = A * sqrt(2 / (zeta * oil.rho)) "Flow coefficient A sqrt(2/(zeta rho))";
  equation
    assert(dp_tr > 0, "Fitting: the transition pressure dp_tr must be positive");
    q = K * regRoot(dp, dp_tr);
    annotation(Documentation(info = "<html>
<p>A local loss dp = zeta rho/2 v^2 with v = q/A the mean velocity in the fitting, solved for
the flow: q = A sqrt(2/(zeta rho)) sign(dp) sqrt(|dp|), regularised below dp_tr as in
<code>TurbulentOrifice</code>. zeta from handbooks (Idelchik); it is taken as constant,
i.e. fully turbulent flow.</p>
</html>"));
  end Fitting;

  annotation(Documentation(info = "<html>
<p>Resistive two-ports (no storage): turbulent, laminar and variable orifices and fitting
losses. The square-root law is regularised by a documented C1 cubic below a transition
pressure dp_tr, so the flow has a finite slope at dp = 0 and the exact law outside
|dp| &lt; dp_tr.</p>
</html>"));
end Restrictions;
