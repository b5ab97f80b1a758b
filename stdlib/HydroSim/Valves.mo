within HydroSim;
package Valves "Switching and check valves (continuous formulations)"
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
signal; a PWM command needs the event-capable blocks. Place the valve next to a volume.</p>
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
without plate dynamics and without hysteresis (those need events or a plate mass); backward
flow is only the leakage G_leak dp. Place it next to a volume.</p>
</html>"));
  end CheckValve;

  annotation(Documentation(info = "<html>
<p>Valves written without events: the switching valve with a continuous command and the
static check valve. Relief, reducing, flow control and directional valves follow.</p>
</html>"));
end Valves;
