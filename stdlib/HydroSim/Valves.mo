within HydroSim;
package Valves "Switching, check, relief, proportional and directional valves"
  model SwitchingValve "2/2 switching valve: stroke ramp of the switching time, overlap, square-root law"
    extends Interfaces.PartialTwoPort;
    parameter Units.VolumeFlowRate Q_N = 10 / 60000 "Nominal flow at full opening and dp_N (paper: 10 l/min)";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at Q_N (paper: 5 bar)";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    parameter Units.Time t_sw = 1e-3 "Switching time: duration of the full stroke ramp (assumed 1 ms)";
    parameter Units.PerUnit overlap(min = 0, max = 0.99) = 0.5 "Stroke overlap: no opening below this stroke (paper: 50 %)";
    parameter Units.Time T_track = 0.01 * t_sw "Tracking time constant near the commanded stroke (ends the ramp smoothly)";
    parameter Units.PerUnit s_start = 0 "Initial stroke";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient at full opening";
    Interfaces.RealInput command(unit = "1") "Commanded stroke: 0 closed, 1 open (clamped to [0, 1])";
    Units.PerUnit s(start = s_start, fixed = true) "Spool stroke in [0, 1]";
    Units.PerUnit a "Metering opening max(0, (s - overlap)/(1 - overlap))";
  equation
    assert(dp_tr > 0, "SwitchingValve: the transition pressure dp_tr must be positive");
    der(s) = noEvent(max(-1 / t_sw, min(1 / t_sw, (max(0, min(1, command)) - s) / T_track)));
    a = noEvent(max(0, (s - overlap) / (1 - overlap)));
    q = a * K * Restrictions.regRoot(dp, dp_tr);
    annotation(Documentation(info = "<html>
<p>The valve of the HBC (shared/rigs.md). The spool stroke s follows the command with a
linear ramp of slope 1/t_sw (a full stroke takes t_sw), written as the saturated tracking law
ds/dt = clamp((u - s)/T_track, -1/t_sw, 1/t_sw), u = clamp(command, 0, 1): the ramp holds
until s is within T_track/t_sw (1 %) of u and then settles exponentially with T_track. The
overlap hides the first part of the stroke: a = max(0, (s - overlap)/(1 - overlap)), so with
50 % overlap a command shorter than t_sw/2 never opens the valve. Flow: the square-root law
from the nominal point, q = a Q_N sqrt(dp/dp_N), signed and regularised below dp_tr
(<code>Restrictions.regRoot</code>). Continuous formulation: the command may be any Real
signal; for PWM connect <code>Blocks.PWM</code> (yP or yT). Place the valve next to a
volume.</p>
</html>"));
  end SwitchingValve;

  model CheckValve "Check valve: cracking pressure, smooth opening over a pressure band, square-root law"
    extends Interfaces.PartialTwoPort;
    parameter Units.VolumeFlowRate Q_N = 20 / 60000 "Nominal flow at full opening and dp_N (paper: 20 l/min)";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at Q_N (paper: 5 bar)";
    parameter Units.PressureDifference p_crack = 0 "Cracking pressure (assumed 0)";
    parameter Units.PressureDifference dp_open = 0.1e5 "Pressure rise above p_crack to full opening";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    parameter Units.HydraulicConductance G_leak = 0 "Laminar leakage conductance (both directions)";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient at full opening";
    Units.PerUnit x "Normalised pressure above cracking, (dp - p_crack)/dp_open, clamped to [0, 1]";
    Units.PerUnit a "Opening: smoothstep x^2 (3 - 2 x)";
  equation
    assert(dp_open > 0, "CheckValve: dp_open must be positive");
    assert(dp_tr > 0, "CheckValve: the transition pressure dp_tr must be positive");
    x = noEvent(max(0, min(1, (dp - p_crack) / dp_open)));
    a = x * x * (3 - 2 * x);
    q = a * K * Restrictions.regRoot(dp, dp_tr) + G_leak * dp;
    annotation(Documentation(info = "<html>
<p>Flow from port_a to port_b only: closed for dp = p_a - p_b &le; p_crack, opening with the
C1 smoothstep a = x^2 (3 - 2x), x = (dp - p_crack)/dp_open, and fully open above
p_crack + dp_open, where q = Q_N sqrt(dp/dp_N) (regularised below dp_tr). A static valve
without plate dynamics and without hysteresis (see <code>CheckValvePlate</code> and
<code>CheckValveHysteresis</code>); backward
flow is only the leakage G_leak dp. Place it next to a volume.</p>
</html>"));
  end CheckValve;


  model CheckValveHysteresis "Check valve that snaps open at the cracking pressure and closes below it by a hysteresis (events)"
    extends Interfaces.PartialTwoPort;
    parameter Units.VolumeFlowRate Q_N = 20 / 60000 "Nominal flow when open at dp_N (paper: 20 l/min)";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at Q_N (paper: 5 bar)";
    parameter Units.PressureDifference p_crack = 0.5e5 "Cracking pressure: opens when dp rises above it";
    parameter Units.PressureDifference dp_hyst(min = 0) = 0.2e5 "Hysteresis: closes when dp falls below p_crack - dp_hyst";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    parameter Units.HydraulicConductance G_leak = 0 "Laminar leakage conductance (both directions)";
    parameter Boolean open_start = false "Open at the start";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient when open";
    Boolean open(start = open_start, fixed = true) "true while the valve is open";
  equation
    assert(dp_hyst >= 0, "CheckValveHysteresis: dp_hyst must not be negative");
    assert(dp_tr > 0, "CheckValveHysteresis: the transition pressure dp_tr must be positive");
    when dp > p_crack then
      open = true;
    elsewhen dp < p_crack - dp_hyst then
      open = false;
    end when;
    q = (if open then K * Restrictions.regRoot(dp, dp_tr) else 0) + G_leak * dp;
    annotation(Documentation(info = "<html>
<p>A poppet check valve as a two-state switch with hysteresis (a relay): it opens when
dp = p_a - p_b rises above p_crack and closes when dp falls below p_crack - dp_hyst (both
state events, <code>when</code>/<code>elsewhen</code>). Open, it passes
q = Q_N sqrt(dp/dp_N) (signed, regularised below dp_tr, so between p_crack - dp_hyst and 0 it
lets oil flow back, as a plate that has not yet reseated); closed, only the leakage
G_leak dp. The flow jumps by K sqrt(p_crack) when it opens: place it next to a volume, or
between sources. Starts closed (<code>open_start</code>). Between p_crack - dp_hyst and
p_crack the valve keeps its state, so a pressure that wanders around the cracking pressure
by less than dp_hyst does not make it chatter, unlike a switch without hysteresis
(dp_hyst = 0). Assumptions: no plate dynamics (see <code>CheckValvePlate</code>), full
opening at once.</p>
</html>"));
  end CheckValveHysteresis;

  model CheckValvePlate "Check valve with plate dynamics: the opening follows the static one as a mass-spring-damper on stops"
    extends Interfaces.PartialTwoPort;
    parameter Units.VolumeFlowRate Q_N = 20 / 60000 "Nominal flow at full opening and dp_N (paper: 20 l/min)";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at Q_N (paper: 5 bar)";
    parameter Units.PressureDifference p_crack = 0 "Cracking pressure (assumed 0)";
    parameter Units.PressureDifference dp_open = 0.1e5 "Pressure rise above p_crack to full static opening";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    parameter Units.Frequency f_0 = 1000 "Natural frequency of the plate on its spring (assumed; about 0.3 ms rise)";
    parameter Units.DampingRatio D = 0.7 "Damping ratio of the plate (assumed)";
    parameter Real k_stop(unit = "1") = 1e4 "Stiffness of the seat and the stroke limiter relative to the plate spring";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient at full opening";
    final parameter Units.AngularVelocity w = 2 * 3.141592653589793 * f_0 "Natural angular frequency of the plate";
    Units.PerUnit x_s "Static opening: smoothstep of (dp - p_crack)/dp_open";
    Units.PerUnit x(start = 0, fixed = true) "Plate lift relative to the full stroke (0 on the seat)";
    Real xd(unit = "1/s", start = 0, fixed = true) "Plate velocity der(x)";
    Real stop(unit = "1/s2") "Acceleration from the seat and the stroke limiter (pushes only)";
    Units.PerUnit a "Opening used by the flow law, clamp(x, 0, 1)";
  protected
    Units.PerUnit z "Normalised pressure above cracking";
  equation
    assert(dp_open > 0, "CheckValvePlate: dp_open must be positive");
    z = noEvent(max(0, min(1, (dp - p_crack) / dp_open)));
    x_s = z * z * (3 - 2 * z);
    stop = noEvent(if x < 0 then max(0, -k_stop * w * w * x - 2 * sqrt(k_stop) * w * xd) else 0) + noEvent(if x > 1 then min(0, -k_stop * w * w * (x - 1) - 2 * sqrt(k_stop) * w * xd) else 0);
    der(x) = xd;
    der(xd) = w * w * (x_s - x) - 2 * D * w * xd + stop;
    a = noEvent(max(0, min(1, x)));
    q = a * K * Restrictions.regRoot(dp, dp_tr);
    annotation(Documentation(info = "<html>
<p>The plate of the HBC check valves as a mass on a spring, normalised to its stroke: the
pressure force minus the spring preload drives it towards the static opening x_s (the
smoothstep of <code>CheckValve</code>),</p>
<pre>  x'' + 2 D w x' + w^2 x = w^2 x_s(dp) + stop,   w = 2 pi f_0</pre>
<p>The seat (x = 0) and the stroke limiter (x = 1) are stiff spring-dampers (k_stop times
the plate spring, critically damped) that only push the plate back. The flow uses the
opening a = clamp(x, 0, 1): q = a Q_N sqrt(dp/dp_N), regularised. With f_0 = 1 kHz and
D = 0.7 a pressure step lifts the plate to half its stroke in 0.22 ms and onto the limiter
in 0.52 ms, the order of the ~0.3 ms response assumed in rigs.md for the trend of paper
Fig. 5. Assumptions: flow forces are contained in x_s (no separate jet force), no
hysteresis. Continuous, no events; place it next to a volume or between sources.</p>
</html>"));
  end CheckValvePlate;

  model ReliefValve "Pressure relief valve: static, opens over a pressure band above the set pressure"
    extends Interfaces.PartialTwoPort;
    parameter Units.PressureDifference p_set = 100e5 "Set (cracking) pressure difference port_a - port_b";
    parameter Units.PressureDifference dp_band = 5e5 "Pressure rise above p_set to full opening";
    parameter Units.VolumeFlowRate Q_N = 20 / 60000 "Flow at full opening and dp_N";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at Q_N (full opening)";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient at full opening";
    Units.PerUnit x "Normalised pressure above the set pressure, clamped to [0, 1]";
    Units.PerUnit a "Opening: smoothstep x^2 (3 - 2 x)";
  equation
    assert(dp_band > 0, "ReliefValve: dp_band must be positive");
    x = noEvent(max(0, min(1, (dp - p_set) / dp_band)));
    a = x * x * (3 - 2 * x);
    q = a * K * Restrictions.regRoot(dp, dp_tr);
    annotation(Documentation(info = "<html>
<p>Direct-acting relief valve without dynamics: closed for dp &le; p_set, opening with the C1
smoothstep a = x^2 (3 - 2x), x = (dp - p_set)/dp_band, fully open above p_set + dp_band,
q = a Q_N sqrt(dp/dp_N). The pressure override of the valve is dp_band at the full flow; a
steeper characteristic (small dp_band) is stiffer for the solver. Place it next to a
volume.</p>
</html>"));
  end ReliefValve;

  model ReliefValveDynamic "Pressure relief valve with first-order opening dynamics"
    extends Interfaces.PartialTwoPort;
    parameter Units.PressureDifference p_set = 100e5 "Set (cracking) pressure difference port_a - port_b";
    parameter Units.PressureDifference dp_band = 5e5 "Pressure rise above p_set to full static opening";
    parameter Units.VolumeFlowRate Q_N = 20 / 60000 "Flow at full opening and dp_N";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at Q_N (full opening)";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    parameter Units.Time T = 2e-3 "Time constant of the opening (assumed)";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient at full opening";
    Units.PerUnit x "Normalised pressure above the set pressure, clamped to [0, 1]";
    Units.PerUnit a_static "Static opening x^2 (3 - 2 x)";
    Units.PerUnit a(start = 0, fixed = true) "Opening, lagging a_static";
  equation
    assert(dp_band > 0, "ReliefValveDynamic: dp_band must be positive");
    assert(T > 0, "ReliefValveDynamic: T must be positive");
    x = noEvent(max(0, min(1, (dp - p_set) / dp_band)));
    a_static = x * x * (3 - 2 * x);
    T * der(a) = a_static - a;
    q = a * K * Restrictions.regRoot(dp, dp_tr);
    annotation(Documentation(info = "<html>
<p>As <code>ReliefValve</code>, with the opening a following the static opening through a
first-order lag, T da/dt = a_static - a (poppet inertia and damping lumped into T). It
starts closed. In steady state it equals the static valve.</p>
</html>"));
  end ReliefValveDynamic;

  model ReliefValvePoppet "Direct-acting pressure relief valve with poppet dynamics: mass, spring preload, damping, flow force, push-only stops"
    extends Interfaces.PartialTwoPort;
    parameter Units.PressureDifference p_crack = 100e5 "Cracking pressure difference port_a - port_b: spring preload / seat area";
    parameter Units.Diameter d_seat = 5e-3 "Seat diameter (assumed, small direct-acting valve)";
    parameter Units.Angle alpha = 0.7853981633974483 "Half angle of the poppet cone (45 deg)";
    parameter Real C_d(unit = "1", min = 0) = 0.7 "Discharge coefficient of the seat gap (assumed)";
    parameter Units.TranslationalSpringConstant k = 5e4 "Spring stiffness (assumed 50 N/mm)";
    parameter Units.Mass m = 5e-3 "Moving mass: poppet plus a third of the spring (assumed 5 g)";
    parameter Units.TranslationalDampingConstant c = 150 "Viscous damping of the poppet, e.g. a damping piston (assumed)";
    parameter Units.Distance x_max = 1e-3 "Lift at the stroke limiter (assumed 1 mm)";
    parameter Real jet(unit = "1", min = 0) = 1 "Factor on the steady flow (jet) force 2 C_d A_open cos(alpha) dp; 0 neglects it";
    parameter Units.TranslationalSpringConstant c_stop = 1e7 "Stiffness of the seat and the stroke limiter";
    parameter Units.TranslationalDampingConstant d_stop = 2 * sqrt(c_stop * m) "Damping of the seat and the limiter (default: critical)";
    parameter Units.PressureDifference dp_tr = 1e4 "Transition pressure of the regularised root (0.1 bar)";
    parameter Fluids.Oil oil "Oil properties (density)";
    final parameter Units.Area A = 3.141592653589793 / 4 * d_seat ^ 2 "Seat area pi d^2/4";
    final parameter Units.Distance x_pre = A * p_crack / k "Spring preload compression: k x_pre = A p_crack";
    final parameter Real K_x(unit = "m2/(s.Pa(1/2))") = C_d * 3.141592653589793 * d_seat * sin(alpha) * sqrt(2 / oil.rho) "Flow gain per lift: q = K_x x sqrt(dp)";
    final parameter Real K_f(unit = "m") = jet * 2 * C_d * 3.141592653589793 * d_seat * sin(alpha) * cos(alpha) "Flow force per lift and pressure: F_jet = K_f x dp";
    Units.Position x(start = 0, fixed = true) "Poppet lift (0 on the seat; slightly negative while pressed into it)";
    Units.Velocity v(start = 0, fixed = true) "Poppet velocity der(x)";
    Units.Distance x_open "Lift used by the flow law, clamp(x, 0, x_max)";
    Units.Force F_jet "Steady flow force, closing";
    Units.Force F_stop "Force of the seat and the stroke limiter on the poppet (pushes only)";
  equation
    assert(k > 0 and m > 0, "ReliefValvePoppet: k and m must be positive");
    assert(dp_tr > 0, "ReliefValvePoppet: the transition pressure dp_tr must be positive");
    x_open = noEvent(max(0, min(x_max, x)));
    F_jet = K_f * x_open * noEvent(max(0, dp));
    F_stop = noEvent(if x < 0 then max(0, -c_stop * x - d_stop * v) else 0) + noEvent(if x > x_max then min(0, -c_stop * (x - x_max) - d_stop * v) else 0);
    der(x) = v;
    m * der(v) = A * dp - k * (x_pre + x) - c * v - F_jet + F_stop;
    q = K_x * x_open * Restrictions.regRoot(dp, dp_tr);
    annotation(Documentation(info = "<html>
<p>A conical poppet of mass m pressed onto its seat (diameter d_seat, area A = pi d^2/4) by
a spring of stiffness k with the preload compression x_pre = A p_crack / k, so that it lifts
when the pressure difference dp = p_a - p_b exceeds p_crack. Force balance (x the lift,
positive opening, in m; forces in N):</p>
<pre>  m x'' = A dp - k (x_pre + x) - c x' - F_jet + F_stop
  F_jet = K_f x_o max(dp, 0),   K_f = jet 2 C_d pi d sin(alpha) cos(alpha)
  q     = K_x x_o regRoot(dp, dp_tr),   K_x = C_d pi d sin(alpha) sqrt(2/rho)
  x_o   = clamp(x, 0, x_max)</pre>
<p>The opening area is pi d x sin(alpha) (the seat gap of a cone with half angle alpha,
valid for x sin(alpha) cos(alpha) much smaller than d); the flow is the regularised
square-root law of <code>Restrictions.regRoot</code>. F_jet is the steady flow force of the
jet leaving the gap, 2 C_d A_open cos(alpha) dp, which acts to close the poppet (set
<code>jet = 0</code> to neglect it). The seat (x = 0) and the stroke limiter (x = x_max)
are stiff spring-dampers (c_stop, d_stop) that only push the poppet back, as the end stops
of the cylinders; below cracking the preload presses the poppet into the seat by
(A p_crack - A dp)/c_stop, which passes no flow (x_o = 0).</p>
<p>Steady state (pressure override): on the seat for dp &le; p_crack, q = 0; above it,
below the limiter, the lift is x = A (dp - p_crack)/(k + K_f dp) and the flow
q = K_x x sqrt(dp). With the defaults (d = 5 mm, k = 50 N/mm, C_d = 0.7, alpha = 45 deg,
oil 870 kg/m3) the valve cracks at 100 bar and holds 105.8 bar at 5 l/min, 111.8 bar at
10 l/min and 124.1 bar at 20 l/min (x = 0.25 mm); it reaches the limiter at 285 bar and
119 l/min. The override is mostly the flow force: with <code>jet = 0</code> it is
k x/A alone.</p>
<p>Small signal: held at a constant dp above cracking (the poppet between two pressure
sources) the poppet is a linear oscillator of stiffness k + K_f dp, natural frequency
w_0 = sqrt((k + K_f dp)/m) (900 Hz at 100 bar with the defaults) and damping ratio
c/(2 sqrt((k + K_f dp) m)) (2.6: the default poppet is well damped). On an inlet volume V
(capacitance C = V/E) fed by a flow the linearised valve and volume,
(m s^2 + c s + k_e)(C s + K_c) + A_e K_q = 0 with k_e = k + K_f dp, A_e = A - K_f x,
K_q = K_x sqrt(dp), K_c = K_x x/(2 sqrt(dp)), is stable by the Routh criterion when
(m K_c + c C)(k_e C + c K_c) &gt; m C (k_e K_c + A_e K_q); otherwise the poppet oscillates
onto its seat (chatter). The default damping, 150 N s/m, satisfies it for inlet volumes from
10 cm3 up at every flow (the critical damping there is 101 N s/m, near cracking); smaller
volumes or less damping need a larger c. Real valves get this damping from a damping piston
or orifice.</p>
<p>Assumptions: incompressible flow through the gap, constant C_d, no transient flow force,
no Coulomb friction, the poppet starts on the seat at rest. The defaults are assumed values
of a small direct-acting relief valve (NG6 class), not a datasheet.</p>
</html>"));
  end ReliefValvePoppet;

  model ProportionalValve33 "3/3 proportional valve, zero-lapped, PT2 spool, laminar leakage (the HPD valve)"
    parameter Units.VolumeFlowRate Q_N = 10 / 60000 "Flow per metering edge at full stroke and dp_N (assumed 10 l/min)";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop per edge at Q_N (5 bar)";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    parameter Units.Frequency f_c = 30 "Natural frequency of the spool (paper: 30 Hz)";
    parameter Units.DampingRatio D = 0.7 "Damping ratio of the spool (assumed)";
    parameter Units.VolumeFlowRate Q_leak = 0.2 / 60000 "Laminar leakage per edge at dp_leak (assumed 0.2 l/min)";
    parameter Units.PressureDifference dp_leak = 100e5 "Pressure drop of the leakage figure (100 bar)";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient per edge at full stroke";
    final parameter Units.HydraulicConductance G_leak = Q_leak / dp_leak "Leakage conductance per edge";
    final parameter Units.AngularVelocity w = 2 * 3.141592653589793 * f_c "Natural angular frequency of the spool";
    Interfaces.RealInput command(unit = "1") "Spool command in [-1, 1]: > 0 meters P -> A, < 0 meters A -> T";
    Interfaces.HydraulicPort port_P "Supply";
    Interfaces.HydraulicPort port_T "Tank";
    Interfaces.HydraulicPort port_A "Consumer";
    Units.PerUnit y(start = 0, fixed = true) "Spool position (relative)";
    Real yd(unit = "1/s", start = 0, fixed = true) "Spool velocity der(y)";
    Units.PerUnit a_PA "Opening of the edge P -> A, clamp(y, 0, 1)";
    Units.PerUnit a_AT "Opening of the edge A -> T, clamp(-y, 0, 1)";
    Units.VolumeFlowRate q_PA "Flow P -> A (metering and leakage)";
    Units.VolumeFlowRate q_AT "Flow A -> T (metering and leakage)";
  equation
    der(y) = yd;
    der(yd) = w * w * (noEvent(max(-1, min(1, command))) - y) - 2 * D * w * yd;
    a_PA = noEvent(max(0, min(1, y)));
    a_AT = noEvent(max(0, min(1, -y)));
    q_PA = a_PA * K * Restrictions.regRoot(port_P.p - port_A.p, dp_tr) + G_leak * (port_P.p - port_A.p);
    q_AT = a_AT * K * Restrictions.regRoot(port_A.p - port_T.p, dp_tr) + G_leak * (port_A.p - port_T.p);
    port_P.q = q_PA;
    port_T.q = -q_AT;
    port_A.q = q_AT - q_PA;
    annotation(Documentation(info = "<html>
<p>The valve of the hydraulic proportional drive (shared/rigs.md). The spool follows the
clamped command through a PT2, y'' + 2 D w y' + w^2 y = w^2 clamp(u, -1, 1), f_c = 30 Hz,
D = 0.7. Zero-lapped metering edges: q_PA = K clamp(y, 0, 1) sqrt(p_P - p_A) and
q_AT = K clamp(-y, 0, 1) sqrt(p_A - p_T), signed and regularised below dp_tr, K from
Q_N at dp_N per edge at full stroke. Each edge leaks laminarly, G_leak = 0.2 l/min / 100 bar:
at rest (y = 0) with port A blocked p_A settles at (p_P + p_T)/2 and the valve takes
G_leak (p_P - p_T)/2 from the supply. Place it next to volumes on A.</p>
</html>"));
  end ProportionalValve33;

  type Centre = enumeration(closed "All ports blocked in the centre position", open "All ports connected in the centre position", tandem "P connected to T, A and B blocked in the centre position") "Centre position of a 4/3 directional valve";

  model DirectionalValve43 "4/3 directional valve: metering edges with a lap (zero by default), closed, open or tandem centre"
    parameter Centre centre = Centre.closed "Connections in the centre position";
    parameter Units.PerUnit lap(min = -0.5, max = 0.5) = 0 "Lap of the metering edges relative to the full stroke: > 0 overlap, < 0 underlap, 0 zero-lapped";
    parameter Units.VolumeFlowRate Q_N = 10 / 60000 "Flow per metering edge at full stroke and dp_N";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop per edge at Q_N";
    parameter Units.VolumeFlowRate Q_centre = Q_N "Flow of each centre connection at dp_N, spool centred";
    parameter Units.PerUnit s_centre(min = 0.01) = 0.1 "Spool travel over which the centre connections close";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient per edge at full stroke";
    final parameter Real K_c(unit = "m3/(s.Pa(1/2))") = Q_centre / sqrt(dp_N) "Flow coefficient of a centre connection";
    Interfaces.RealInput command(unit = "1") "Spool position in [-1, 1]: > 0 P -> A and B -> T, < 0 P -> B and A -> T";
    Interfaces.HydraulicPort port_P "Supply";
    Interfaces.HydraulicPort port_T "Tank";
    Interfaces.HydraulicPort port_A "Consumer A";
    Interfaces.HydraulicPort port_B "Consumer B";
    Units.PerUnit s "Spool position used, clamp(command, -1, 1)";
    Units.PerUnit a_pos "Opening of the edges P -> A and B -> T, max(0, s - lap)/(1 - lap)";
    Units.PerUnit a_neg "Opening of the edges P -> B and A -> T, max(0, -s - lap)/(1 - lap)";
    Units.PerUnit a_c "Opening of the centre connections, max(0, 1 - |s|/s_centre)";
    Units.VolumeFlowRate q_PA "Flow P -> A";
    Units.VolumeFlowRate q_PB "Flow P -> B";
    Units.VolumeFlowRate q_AT "Flow A -> T";
    Units.VolumeFlowRate q_BT "Flow B -> T";
    Units.VolumeFlowRate q_PT "Flow P -> T (tandem centre)";
  protected
    parameter Real k_open(unit = "1") = if centre == Centre.open then 1 else 0 "1 for the open centre";
    parameter Real k_tandem(unit = "1") = if centre == Centre.tandem then 1 else 0 "1 for the tandem centre";
  equation
    s = noEvent(max(-1, min(1, command)));
    assert(lap > -1 and lap < 1, "DirectionalValve43: the lap must lie between -1 and 1");
    a_pos = noEvent(max(0, s - lap)) / (1 - lap);
    a_neg = noEvent(max(0, -s - lap)) / (1 - lap);
    a_c = noEvent(max(0, 1 - abs(s) / s_centre));
    q_PA = (a_pos * K + k_open * a_c * K_c) * Restrictions.regRoot(port_P.p - port_A.p, dp_tr);
    q_BT = (a_pos * K + k_open * a_c * K_c) * Restrictions.regRoot(port_B.p - port_T.p, dp_tr);
    q_PB = (a_neg * K + k_open * a_c * K_c) * Restrictions.regRoot(port_P.p - port_B.p, dp_tr);
    q_AT = (a_neg * K + k_open * a_c * K_c) * Restrictions.regRoot(port_A.p - port_T.p, dp_tr);
    q_PT = k_tandem * a_c * K_c * Restrictions.regRoot(port_P.p - port_T.p, dp_tr);
    port_P.q = q_PA + q_PB + q_PT;
    port_T.q = -(q_AT + q_BT + q_PT);
    port_A.q = q_AT - q_PA;
    port_B.q = q_BT - q_PB;
    annotation(Documentation(info = "<html>
<p>Four metering edges with the opening proportional to the spool travel past the lap:
P -> A and B -> T open with a_pos = max(0, s - lap)/(1 - lap), P -> B and A -> T with
a_neg = max(0, -s - lap)/(1 - lap), each q = a K sign(dp) sqrt(|dp|) (regularised below
dp_tr), so every edge is fully open at |s| = 1. Zero-lapped by default (lap = 0: a_pos =
max(0, s)); an overlap (lap &gt; 0) keeps all edges closed for |s| &le; lap (a dead band of
the flow); an underlap (lap &lt; 0) leaves all four open by -lap/(1 - lap) at s = 0, so the
centred spool passes flow from P through A and B to T. Centre position
(<code>centre</code>): closed - nothing else; open - all four edges also open with
a_c K_c, a_c = max(0, 1 - |s|/s_centre), so at s = 0 P, T, A and B are connected; tandem -
P -> T open with a_c K_c (pump unloading), A and B blocked. The spool position is the
(clamped) input: put a <code>Blocks.PT2</code> before it for spool dynamics. Place it next
to volumes on all ports that are not pressure sources.</p>
</html>"));
  end DirectionalValve43;

  model PressureReducingValve "Pressure reducing valve (2-way): keeps the outlet pressure at p_set"
    extends Interfaces.PartialTwoPort;
    parameter Units.Pressure p_set = 50e5 "Outlet pressure at which the valve closes (absolute)";
    parameter Units.PressureDifference dp_band = 2e5 "Fall of the outlet pressure below p_set to full opening";
    parameter Units.VolumeFlowRate Q_N = 20 / 60000 "Flow at full opening and dp_N";
    parameter Units.PressureDifference dp_N = 5e5 "Pressure drop at Q_N (full opening)";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_N "Transition pressure of the regularisation";
    final parameter Real K(unit = "m3/(s.Pa(1/2))") = Q_N / sqrt(dp_N) "Flow coefficient at full opening";
    Units.PerUnit x "Normalised pressure deficit (p_set - p_b)/dp_band, clamped to [0, 1]";
    Units.PerUnit a "Opening: smoothstep x^2 (3 - 2 x)";
  equation
    assert(dp_band > 0, "PressureReducingValve: dp_band must be positive");
    x = noEvent(max(0, min(1, (p_set - port_b.p) / dp_band)));
    a = x * x * (3 - 2 * x);
    q = a * K * Restrictions.regRoot(dp, dp_tr);
    annotation(Documentation(info = "<html>
<p>Static direct-acting reducing valve from port_a (inlet) to port_b (reduced outlet): fully
open while p_b &le; p_set - dp_band, closing smoothly (smoothstep) as p_b rises to p_set,
closed above. q = a Q_N sqrt(dp/dp_N), regularised. The controlled pressure droops by up to
dp_band with the flow. Place a volume at port_b.</p>
</html>"));
  end PressureReducingValve;

  model FlowControlValve "2-way flow control valve, pressure-compensated"
    extends Interfaces.PartialTwoPort;
    parameter Units.VolumeFlowRate Q_set = 2 / 60000 "Controlled flow (2 l/min)";
    parameter Units.PressureDifference dp_min = 5e5 "Pressure drop needed to reach Q_set (compensator fully open below it)";
    parameter Units.PressureDifference dp_tr = 0.01 * dp_min "Transition pressure of the regularisation";
    Units.PerUnit r "Flow of the fully open valve relative to Q_set, regRoot(dp)/sqrt(dp_min)";
  equation
    r = Restrictions.regRoot(dp, dp_tr) / sqrt(dp_min);
    q = Q_set * noEvent(min(1, r));
    annotation(Documentation(info = "<html>
<p>A metering orifice with a pressure compensator: above dp_min the compensator keeps the
drop across the metering orifice constant, so q = Q_set independent of dp; below dp_min the
compensator is wide open and the valve is an orifice, q = Q_set sqrt(dp/dp_min). The
characteristic q(dp) is continuous (a kink at dp_min). Backwards (dp &lt; 0) it is the open
orifice, q = Q_set sign(dp) sqrt(|dp|/dp_min). Static: compensator dynamics are left out.
Place a volume on at least one side.</p>
</html>"));
  end FlowControlValve;

  annotation(Documentation(info = "<html>
<p>The switching valve with a continuous command; the static check valve, the check valve
with hysteresis (a relay by events) and the check valve with plate dynamics; relief valves
static, first-order and with poppet dynamics; the 3/3 proportional valve, the 4/3
directional valve (closed, open, tandem centre), the pressure reducing and the
pressure-compensated flow control valve. All but <code>CheckValveHysteresis</code> are
written without events.</p>
</html>"));
end Valves;
