within HydroSim;
package Blocks "Signal blocks: sources, trajectories, gains, filters, continuous and sampled controllers, PWM"
  block Constant "Constant signal"
    extends Interfaces.SO;
    parameter Real k = 1 "Value of the output";
  equation
    y = k;
    annotation(Documentation(info = "<html><p>y = k.</p></html>"));
  end Constant;

  block Step "Step at a given time"
    extends Interfaces.SO;
    parameter Real height = 1 "Height of the step";
    parameter Real offset = 0 "Output before the step";
    parameter Units.Time startTime = 0 "Time of the step";
  equation
    y = offset + (if time < startTime then 0 else height);
    annotation(Documentation(info = "<html><p>y = offset for t &lt; startTime, offset + height afterwards (a time event).</p></html>"));
  end Step;

  block Ramp "Ramp from offset to offset + height over duration"
    extends Interfaces.SO;
    parameter Real height = 1 "Height of the ramp";
    parameter Units.Time duration(min = 0) = 1 "Duration of the ramp";
    parameter Real offset = 0 "Output before the ramp";
    parameter Units.Time startTime = 0 "Start of the ramp";
  equation
    y = offset + (if time < startTime then 0 else if time < startTime + duration then height * (time - startTime) / duration else height);
    annotation(Documentation(info = "<html><p>y rises linearly by height between startTime and startTime + duration (time events at both ends).</p></html>"));
  end Ramp;

  block Sine "Sine wave"
    extends Interfaces.SO;
    parameter Real amplitude = 1 "Amplitude";
    parameter Units.Frequency f = 1 "Frequency";
    parameter Units.Angle phase = 0 "Phase at startTime";
    parameter Real offset = 0 "Offset";
    parameter Units.Time startTime = 0 "Start time (before it: offset)";
  equation
    y = offset + (if time < startTime then 0 else amplitude * sin(2 * 3.141592653589793 * f * (time - startTime) + phase));
    annotation(Documentation(info = "<html><p>y = offset + amplitude sin(2 pi f (t - startTime) + phase) from startTime on.</p></html>"));
  end Sine;

  block Gain "Constant gain"
    extends Interfaces.SISO;
    parameter Real k = 1 "Gain";
  equation
    y = k * u;
    annotation(Documentation(info = "<html><p>y = k u.</p></html>"));
  end Gain;

  block Add "Weighted sum of two inputs"
    extends Interfaces.SI2SO;
    parameter Real k1 = 1 "Weight of u1";
    parameter Real k2 = 1 "Weight of u2";
  equation
    y = k1 * u1 + k2 * u2;
    annotation(Documentation(info = "<html><p>y = k1 u1 + k2 u2.</p></html>"));
  end Add;

  block Feedback "Control error: reference minus feedback"
    Interfaces.RealInput u1 "Reference";
    Interfaces.RealInput u2 "Feedback (measured value)";
    Interfaces.RealOutput y "u1 - u2";
  equation
    y = u1 - u2;
    annotation(Documentation(info = "<html><p>y = u1 - u2.</p></html>"));
  end Feedback;

  block Limiter "Saturation between uMin and uMax"
    extends Interfaces.SISO;
    parameter Real uMax = 1 "Upper limit";
    parameter Real uMin = -uMax "Lower limit";
  equation
    assert(uMax >= uMin, "Limiter: uMax must not be below uMin");
    y = noEvent(max(uMin, min(uMax, u)));
    annotation(Documentation(info = "<html><p>y = clamp(u, uMin, uMax), continuous, no events.</p></html>"));
  end Limiter;

  block DeadZone "Dead zone: zero output inside [uMin, uMax]"
    extends Interfaces.SISO;
    parameter Real uMax = 0.05 "Upper end of the dead zone";
    parameter Real uMin = -uMax "Lower end of the dead zone";
  equation
    y = noEvent(max(0, u - uMax) + min(0, u - uMin));
    annotation(Documentation(info = "<html><p>y = u - uMax above the zone, u - uMin below it, 0 inside.</p></html>"));
  end DeadZone;

  block PT1 "First-order lag"
    extends Interfaces.SISO;
    parameter Real k = 1 "Static gain";
    parameter Units.Time T = 0.01 "Time constant";
    parameter Real y_start = 0 "Initial output";
  initial equation
    y = y_start;
  equation
    T * der(y) = k * u - y;
    annotation(Documentation(info = "<html><p>T dy/dt + y = k u; step response k (1 - exp(-t/T)).</p></html>"));
  end PT1;

  block PT2 "Second-order lag (natural frequency, damping ratio)"
    extends Interfaces.SISO;
    parameter Real k = 1 "Static gain";
    parameter Units.Frequency f_c = 30 "Natural (cut-off) frequency (HPD valve spool: 30 Hz)";
    parameter Units.DampingRatio D = 0.7 "Damping ratio (assumed 0.7)";
    parameter Real y_start = 0 "Initial output";
    final parameter Units.AngularVelocity w = 2 * 3.141592653589793 * f_c "Natural angular frequency";
    Real yd(start = 0, fixed = true) "der(y)";
  initial equation
    y = y_start;
  equation
    der(y) = yd;
    der(yd) = w * w * (k * u - y) - 2 * D * w * yd;
    annotation(Documentation(info = "<html>
<p>y'' + 2 D w y' + w^2 y = w^2 k u with w = 2 pi f_c. For 0 &lt; D &lt; 1 the unit step
response overshoots by exp(-pi D / sqrt(1 - D^2)) (4.6 % for D = 0.7), its first peak at
t = pi/(w sqrt(1 - D^2)). Starts at rest at y_start.</p>
</html>"));
  end PT2;

  block PI "PI controller with output limits and anti-windup"
    extends Interfaces.SISO;
    parameter Real k = 1 "Proportional gain";
    parameter Units.Time T_i = 0.1 "Integral time constant";
    parameter Real yMax = 1 "Upper output limit";
    parameter Real yMin = -yMax "Lower output limit";
    parameter Units.Time T_t = T_i "Anti-windup (back-calculation) time constant";
    parameter Real x_start = 0 "Initial integrator state";
    parameter Real offset = 0 "Output offset added before the limits (the output at zero error and zero integral)";
    Real x(start = x_start, fixed = true) "Integrator state";
    Real y_unlimited "Controller output before the limits";
  equation
    y_unlimited = offset + k * (u + x);
    y = noEvent(max(yMin, min(yMax, y_unlimited)));
    der(x) = u / T_i + (y - y_unlimited) / (k * T_t);
    annotation(Documentation(info = "<html>
<p>y = clamp(offset + k (u + x), yMin, yMax) with dx/dt = u/T_i + (y - y_unlimited)/(k T_t): a PI
controller k (1 + 1/(T_i s)) within the limits; while saturated the back-calculation term
bleeds the integrator with the time constant T_t so it does not wind up.</p>
</html>"));
  end PI;

  block P "Proportional controller with output limits"
    extends Interfaces.SISO;
    parameter Real k = 1 "Gain";
    parameter Real yMax = 1 "Upper output limit";
    parameter Real yMin = -yMax "Lower output limit";
    parameter Real offset = 0 "Output offset added before the limits (the output at zero error)";
  equation
    y = noEvent(max(yMin, min(yMax, offset + k * u)));
    annotation(Documentation(info = "<html><p>y = clamp(offset + k u, yMin, yMax): the position controller of the rigs (clamp to [-1, 1], offset 0).</p></html>"));
  end P;

  block Integrator "Integrator"
    extends Interfaces.SISO;
    parameter Real k = 1 "Gain";
    parameter Real y_start = 0 "Initial output";
  initial equation
    y = y_start;
  equation
    der(y) = k * u;
    annotation(Documentation(info = "<html><p>dy/dt = k u.</p></html>"));
  end Integrator;

  block PID "PID controller with output limits, anti-windup and a filtered derivative"
    extends Interfaces.SISO;
    parameter Real k = 1 "Proportional gain";
    parameter Units.Time T_i = 0.1 "Integral time constant";
    parameter Units.Time T_d = 0.01 "Derivative time constant";
    parameter Real N(min = 1) = 10 "Derivative filter: the derivative acts up to N/T_d";
    parameter Real yMax = 1 "Upper output limit";
    parameter Real yMin = -yMax "Lower output limit";
    parameter Units.Time T_t = T_i "Anti-windup (back-calculation) time constant";
    parameter Real offset = 0 "Output offset added before the limits";
    Real x(start = 0, fixed = true) "Integrator state";
    Real z "State of the derivative filter (the input lagged by T_d/N)";
    Real d "Filtered derivative part T_d s/(1 + s T_d/N) u";
    Real y_unlimited "Controller output before the limits";
  initial equation
    z = u;
  equation
    der(z) = (u - z) * N / T_d;
    d = N * (u - z);
    y_unlimited = offset + k * (u + x + d);
    y = noEvent(max(yMin, min(yMax, y_unlimited)));
    der(x) = u / T_i + (y - y_unlimited) / (k * T_t);
    annotation(Documentation(info = "<html>
<p>y = clamp(offset + k (u + x + d), yMin, yMax) with the integral part dx/dt = u/T_i plus the
back-calculation term (y - y_unlimited)/(k T_t) against wind-up (see <code>PI</code>), and
the derivative filtered to d = T_d s/(1 + s T_d/N) u, realised as d = N (u - z),
dz/dt = (u - z) N/T_d. The filter starts at steady state (z = u): a later step of u by 1
gives the derivative kick d = N exp(-t N/T_d).</p>
</html>"));
  end PID;

  block TimeTable "Piecewise linear function of time from a table"
    extends Interfaces.SO;
    parameter Integer n(min = 2) = 2 "Number of table rows";
    parameter Real table[n, 2] = [0, 0; 1, 1] "Rows (time, value), times strictly ascending";
    parameter Units.Time startTime = 0 "Time shift: the table time 0 is at startTime";
  protected
    Real c[n - 1] "Contribution of each table segment";
  equation
    for i in 1:n - 1 loop
      c[i] = (table[i + 1, 2] - table[i, 2]) / (table[i + 1, 1] - table[i, 1]) * (noEvent(max(table[i, 1], min(table[i + 1, 1], time - startTime))) - table[i, 1]);
    end for;
    y = table[1, 2] + sum(c);
    annotation(Documentation(info = "<html>
<p>y(t) interpolates the rows (t_i, y_i) linearly and holds the first and last values
outside the table: y = y_1 + sum over the segments of the slope times the part of the
segment already passed, clamp(t - startTime, t_i, t_i+1) - t_i. Continuous, no events (the
kinks are left to the step control). The number of rows n must be given with the table
(hydrosim does not yet size <code>table[:, 2]</code> from its binding).</p>
</html>"));
  end TimeTable;

  block PWM "Pulse-width modulation of a signed duty ratio: open commands for the P and the T valve of the HBC"
    parameter Units.Frequency f_S = 100 "Switching frequency (paper: 100 Hz)";
    parameter Boolean complementary = false "false: signed mode (P for kappa > 0, T for kappa < 0); true: complementary mode (P for kappa T, T for the rest)";
    parameter Units.Time startTime = 0 "Start of the first period";
    final parameter Units.Time T = 1 / f_S "Switching period";
    Interfaces.RealInput kappa "Duty ratio, sampled at the start of each period: [-1, 1] signed, [0, 1] complementary (clamped)";
    Interfaces.BooleanOutput onP "Command of the P valve (supply to node): true = open";
    Interfaces.BooleanOutput onT "Command of the T valve (node to tank): true = open";
    Interfaces.RealOutput yP "onP as a Real stroke command, 1 open, 0 closed";
    Interfaces.RealOutput yT "onT as a Real stroke command, 1 open, 0 closed";
    discrete Real kappa_s(start = 0, fixed = true) "Duty ratio held over the current period (clamped)";
    discrete Units.Time tOn(start = startTime, fixed = true) "Start of the current period";
    Boolean started "true from startTime on";
  protected
    Real kappa_c "The input clamped to the range of the mode";
    discrete Units.Time d_on(start = 0, fixed = true) "On-time of the commanded valve in this period (2 T stands for the whole period)";
  equation
    assert(f_S > 0, "PWM: the switching frequency f_S must be positive");
    when sample(startTime, T) then
      kappa_s = kappa_c;
      tOn = time;
      d_on = if abs(kappa_c) > 1 - 1e-9 then 2 * T else abs(kappa_c) * T;
    end when;
    kappa_c = noEvent(if complementary then max(0, min(1, kappa)) else max(-1, min(1, kappa)));
    started = time >= startTime;
    onP = started and kappa_s > 0 and time - tOn < d_on;
    onT = started and (if complementary then not onP else kappa_s < 0 and time - tOn < d_on);
    yP = if onP then 1 else 0;
    yT = if onT then 1 else 0;
    annotation(Documentation(info = "<html>
<p>The valve actuation of the HBC (shared/rigs.md, paper 4.1). The duty ratio is sampled at
the start of each period, t_k = startTime + k T, T = 1/f_S, and held for the period
(<code>when sample(startTime, T)</code>); with tau = t - t_k the time into the period:</p>
<ul>
<li>signed mode (<code>complementary = false</code>, kappa clamped to [-1, 1]): kappa &gt; 0
opens P for tau &lt; kappa T, T stays closed; kappa &lt; 0 opens T for tau &lt; |kappa| T, P
stays closed; kappa = 0 closes both (no energy at rest);</li>
<li>complementary mode (<code>complementary = true</code>, kappa clamped to [0, 1]): P open
for tau &lt; kappa T, T open for the rest of the period (synchronous buck; it never
rests).</li>
</ul>
<p>The edges are scheduled time events at t_k and t_k + |kappa| T exactly. Boolean outputs
onP, onT and the same as Real 0/1 commands yP, yT for <code>Valves.SwitchingValve</code>
(which adds the stroke ramp and the overlap). A change of the input within a period acts at
the next period. Before startTime both commands are closed. The duty average over a period
is kappa exactly (of the commands; the valve openings are shorter by the overlap).
|kappa| within 1e-9 of 1 keeps the command on for the whole period: its on-time is then
written as 2 T, so that the end of the pulse never falls on the next sampling instant
(hydrosim keeps a relation on time - tOn that is scheduled to switch at the instant where
tOn changes at the wrong value for the following period).</p>
</html>"));
  end PWM;

  block Trapezoid "Trapezoid trajectory: rise, plateau, fall and rest, repeated every period"
    extends Interfaces.SO;
    parameter Real amplitude = 1 "Height of the plateau above offset";
    parameter Units.Time rising(min = 0) = 0.1 "Rise time (0: a jump)";
    parameter Units.Time width(min = 0) = 0.3 "Duration of the plateau";
    parameter Units.Time falling(min = 0) = 0.1 "Fall time (0: a jump)";
    parameter Units.Time period(min = 0) = 1 "Period, at least rising + width + falling";
    parameter Integer nperiod = -1 "Number of periods (-1: no end)";
    parameter Real offset = 0 "Output outside the trapezoids";
    parameter Units.Time startTime = 0 "Start of the first period";
    discrete Units.Time T0(start = startTime, fixed = true) "Start of the current period";
    discrete Integer count(start = 0, fixed = true) "Number of periods started";
  protected
    Units.Time tau "Time into the current period";
    Boolean active "A trapezoid is running: after startTime and within nperiod";
  equation
    assert(period > 0 and rising + width + falling <= period, "Trapezoid: needs period > 0 and rising + width + falling <= period");
    when sample(startTime, period) then
      T0 = time;
      count = pre(count) + 1;
    end when;
    tau = time - T0;
    active = time >= startTime and (nperiod < 0 or count <= nperiod);
    y = offset + (if not active then 0 else if tau < rising then amplitude * tau / max(rising, 1e-300) else if tau < rising + width then amplitude else if tau < rising + width + falling then amplitude * (rising + width + falling - tau) / max(falling, 1e-300) else 0);
    annotation(Documentation(info = "<html>
<p>From startTime on, every period starts a trapezoid: with tau the time into the period,
y = offset + amplitude tau/rising while tau &lt; rising, offset + amplitude on the plateau
until rising + width, falling linearly to offset until rising + width + falling, and offset
for the rest of the period. After nperiod periods (nperiod &ge; 0) the output stays at
offset. The period starts are sampled (<code>when sample(startTime, period)</code>) and the
corners are time events, so a solver lands on each corner exactly. The area of one
trapezoid above offset is amplitude (width + (rising + falling)/2): a velocity profile
gives that stroke.</p>
</html>"));
  end Trapezoid;

  block TableTrajectory "Position trajectory through table points, with its velocity (corners as events)"
    parameter Integer n(min = 2) = 3 "Number of table rows";
    parameter Real table[n, 2] = [0, 0; 1, 1; 2, 1] "Rows (time, position), times strictly ascending";
    parameter Units.Time startTime = 0 "Time shift: the table time 0 is at startTime";
    Interfaces.RealOutput y "Position: the table interpolated linearly, held outside it";
    Interfaces.RealOutput dy "Velocity: the slope of the current segment, 0 outside the table";
  protected
    Units.Time tau "Table time, time - startTime";
    Real c[n - 1] "Contribution of each segment to y";
    Real v[n - 1] "Contribution of each segment to dy";
  equation
    tau = time - startTime;
    for i in 1:n - 1 loop
      c[i] = (table[i + 1, 2] - table[i, 2]) / (table[i + 1, 1] - table[i, 1]) * (max(table[i, 1], min(table[i + 1, 1], tau)) - table[i, 1]);
      v[i] = if tau >= table[i, 1] and tau < table[i + 1, 1] then (table[i + 1, 2] - table[i, 2]) / (table[i + 1, 1] - table[i, 1]) else 0;
    end for;
    y = table[1, 2] + sum(c);
    dy = sum(v);
    annotation(Documentation(info = "<html>
<p>A trajectory given by its points (t_i, y_i): y interpolates them linearly (the first and
last values are held outside the table) and dy is its derivative, the slope
(y_i+1 - y_i)/(t_i+1 - t_i) of the segment t_i &le; t - startTime &lt; t_i+1 and 0 outside.
Unlike <code>TimeTable</code> the segment changes are events (relations without
<code>noEvent</code>), so the solver stops at every corner and dy jumps exactly there;
dy drives a velocity-controlled axis, y is its position reference. The number of rows n
must be given with the table (hydrosim does not yet size <code>table[:, 2]</code> from its
binding).</p>
</html>"));
  end TableTrajectory;

  block SampledP "Sampled (discrete-time) P controller: the error sampled every T_s, the output held"
    extends Interfaces.SISO;
    parameter Real k = 1 "Gain";
    parameter Units.Time T_s(min = 0) = 1e-3 "Sample period";
    parameter Units.Time startTime = 0 "First sampling instant";
    parameter Real yMax = 1 "Upper output limit";
    parameter Real yMin = -yMax "Lower output limit";
    parameter Real offset = 0 "Output offset added before the limits";
    parameter Real y_start = 0 "Output before the first sample";
    discrete Real y_s(start = y_start, fixed = true) "Output held over the current sample period";
  equation
    assert(T_s > 0, "SampledP: the sample period T_s must be positive");
    when sample(startTime, T_s) then
      y_s = max(yMin, min(yMax, offset + k * u));
    end when;
    y = y_s;
    annotation(Documentation(info = "<html>
<p>At t_j = startTime + j T_s the input is sampled and y_j = clamp(offset + k u(t_j), yMin,
yMax) is held until t_j+1 (zero-order hold); before startTime y = y_start. A plant
dx/dt = y under y = k (r - x) then follows the difference equation
x_j+1 = x_j + k T_s (r - x_j), x_j = r (1 - (1 - k T_s)^j) from x_0 = 0: stable for
k T_s &lt; 2, oscillating for k T_s &gt; 1.</p>
</html>"));
  end SampledP;

  block SampledPI "Sampled (discrete-time) PI controller with output limits and anti-windup"
    extends Interfaces.SISO;
    parameter Real k = 1 "Proportional gain";
    parameter Units.Time T_i = 0.1 "Integral time constant";
    parameter Units.Time T_s(min = 0) = 1e-3 "Sample period";
    parameter Units.Time startTime = 0 "First sampling instant";
    parameter Real yMax = 1 "Upper output limit";
    parameter Real yMin = -yMax "Lower output limit";
    parameter Units.Time T_t = T_i "Anti-windup (back-calculation) time constant";
    parameter Real offset = 0 "Output offset added before the limits";
    parameter Real x_start = 0 "Initial integrator state";
    parameter Real y_start = 0 "Output before the first sample";
    discrete Real x(start = x_start, fixed = true) "Integrator state (forward Euler)";
    discrete Real y_unlimited(start = y_start, fixed = true) "Output before the limits at the last sample";
    discrete Real y_s(start = y_start, fixed = true) "Output held over the current sample period";
  equation
    assert(T_s > 0 and T_i > 0 and T_t > 0, "SampledPI: T_s, T_i and T_t must be positive");
    when sample(startTime, T_s) then
      y_unlimited = offset + k * (u + pre(x));
      y_s = max(yMin, min(yMax, y_unlimited));
      x = pre(x) + T_s / T_i * u + T_s / T_t * (y_s - y_unlimited) / k;
    end when;
    y = y_s;
    annotation(Documentation(info = "<html>
<p>The discrete form of <code>PI</code> with the forward-Euler integrator: at
t_j = startTime + j T_s, with e_j = u(t_j),</p>
<pre>  y_j = clamp(offset + k (e_j + x_j), yMin, yMax)
  x_j+1 = x_j + T_s/T_i e_j + T_s/T_t (y_j - (offset + k (e_j + x_j)))/k</pre>
<p>and y_j held until t_j+1. Within the limits a constant error e gives the staircase
y_j = offset + k e (1 + j T_s/T_i) from x_0 = 0; at a limit the back-calculation term stops
the integrator from winding up. Before
startTime y = y_start.</p>
</html>"));
  end SampledPI;

  annotation(Documentation(info = "<html>
<p>Continuous blocks and the PWM generator of the HBC (<code>PWM</code>, sampled by
<code>when sample()</code>, edges as time events). Limits are continuous (max/min without
events). The trapezoid and table trajectories have their corners as events; the sampled P
and PI controllers sample by <code>when sample()</code> and hold their output.</p>
</html>"));
end Blocks;
