within HBC030;
model Converter "HBC030: PWM, switching valves V_P and V_T, check valves, dead volume, inertance line, output accumulator (ports S, T, A)"
  import HydroSim.Units;
  parameter HydroSim.Fluids.Oil oil "Oil (rho 870 kg/m3 and E 1.4e9 Pa assumed, nu 15 cSt paper)";
  parameter Boolean complementary = false "false: signed mode (V_P for kappa > 0, V_T for kappa < 0, both closed at rest; assumed); true: complementary switching (V_P for kappa T_P, V_T for the rest)";
  parameter Boolean plateDynamics = false "false: static check valves (paper 4.1); true: check valves with plate dynamics (mass-spring-damper, about 0.3 ms response, assumed)";
  parameter Units.Frequency f_S = 100 "Switching frequency (paper: 100 Hz)";
  parameter Units.VolumeFlowRate Q_N_SV = 10 / 60000 "Switching valve: nominal flow at dp_N (paper: 10 l/min)";
  parameter Units.VolumeFlowRate Q_N_CV = 20 / 60000 "Check valve: nominal flow at dp_N (paper: 20 l/min)";
  parameter Units.PressureDifference dp_N = 5e5 "Pressure drop of the nominal flows (paper: 5 bar)";
  parameter Units.Time t_sw = 1e-3 "Switching time: duration of the full stroke ramp (assumed 1 ms)";
  parameter Units.PerUnit overlap = 0.5 "Stroke overlap of the switching valves (paper: 50 %)";
  parameter Units.PressureDifference p_crack = 0 "Cracking pressure of the check valves (assumed 0)";
  parameter Units.PressureDifference dp_open = 0.1e5 "Pressure rise above p_crack to full opening of a check valve (assumed 0.1 bar)";
  parameter Units.Frequency f_plate = 1000 "Natural frequency of the check-valve plate when plateDynamics (assumed; about 0.3 ms rise)";
  parameter Units.DampingRatio D_plate = 0.7 "Damping ratio of the check-valve plate when plateDynamics (assumed)";
  parameter Units.Volume V_0 = 0.5e-6 "Dead volume at node 0 between the four valves and the pipe (assumed 0.5 cm3)";
  parameter Units.Length l_p = 1.15 "Length of the inertance pipe (paper: 1.15 m)";
  parameter Units.Diameter d_p = 3e-3 "Inner diameter of the inertance pipe (paper: 3 mm)";
  parameter Boolean pipeFriction = true "Laminar friction 128 mu l/(pi d^4) lumped at the pipe ends (assumed)";
  parameter Units.Volume V_A = 0.04e-3 "Accumulator volume (paper: 0.04 l)";
  parameter Units.Pressure p_0G = 40e5 "Gas pre-charge pressure of the accumulator (assumed 40 bar)";
  parameter Real kappa_gas(unit = "1") = 1.4 "Polytropic exponent of the accumulator gas (assumed 1.4)";
  parameter Units.Volume V_h = 10e-6 "Hose and port oil volume at node A (assumed 10 cm3)";
  parameter Units.Pressure p_0_start = 63.4e5 "Initial pressure of node 0";
  parameter Units.Pressure p_A_start = 63.4e5 "Initial pressure of node A";
  parameter Boolean fixPressure_A = false "true: the accumulator sets the initial pressure of node A (false: a cylinder at A sets it)";
  HydroSim.Interfaces.HydraulicPort S "Supply port";
  HydroSim.Interfaces.HydraulicPort T "Tank port";
  HydroSim.Interfaces.HydraulicPort A "Output port (accumulator, consumer)";
  HydroSim.Interfaces.RealInput kappa(unit = "1") "Duty ratio: signed in [-1, 1], or in [0, 1] when complementary";
  HydroSim.Blocks.PWM pwm(f_S = f_S, complementary = complementary) "Valve actuation: duty ratio sampled every period";
  HydroSim.Valves.SwitchingValve valveP(Q_N = Q_N_SV, dp_N = dp_N, t_sw = t_sw, overlap = overlap) "V_P: supply S to node 0";
  HydroSim.Valves.SwitchingValve valveT(Q_N = Q_N_SV, dp_N = dp_N, t_sw = t_sw, overlap = overlap) "V_T: node 0 to tank T";
  HydroSim.Valves.CheckValve checkP(Q_N = Q_N_CV, dp_N = dp_N, p_crack = p_crack, dp_open = dp_open) if not plateDynamics "V_CHK,P: node 0 to supply (recuperation), static";
  HydroSim.Valves.CheckValve checkT(Q_N = Q_N_CV, dp_N = dp_N, p_crack = p_crack, dp_open = dp_open) if not plateDynamics "V_CHK,T: tank to node 0 (freewheeling), static";
  HydroSim.Valves.CheckValvePlate plateP(Q_N = Q_N_CV, dp_N = dp_N, p_crack = p_crack, dp_open = dp_open, f_0 = f_plate, D = D_plate) if plateDynamics "V_CHK,P with plate dynamics";
  HydroSim.Valves.CheckValvePlate plateT(Q_N = Q_N_CV, dp_N = dp_N, p_crack = p_crack, dp_open = dp_open, f_0 = f_plate, D = D_plate) if plateDynamics "V_CHK,T with plate dynamics";
  HydroSim.Volumes.Volume node0(oil = oil, V = V_0, p_start = p_0_start) "Dead volume at node 0";
  HydroSim.Lines.TLMLine pipe(oil = oil, l = l_p, d = d_p, friction = pipeFriction) "Inertance pipe node 0 to A: linear waves, method of characteristics";
  HydroSim.Volumes.PistonAccumulator accumulator(oil = oil, V_A = V_A, p_0G = p_0G, kappa = kappa_gas, V_oil = V_h, p_start = p_A_start, fixPressure = fixPressure_A) "Output accumulator with the hose and port volume";
equation
  connect(kappa, pwm.kappa);
  connect(pwm.yP, valveP.command);
  connect(pwm.yT, valveT.command);
  connect(S, valveP.port_a);
  connect(valveP.port_b, node0.port);
  connect(node0.port, valveT.port_a);
  connect(valveT.port_b, T);
  connect(node0.port, checkP.port_a);
  connect(checkP.port_b, S);
  connect(T, checkT.port_a);
  connect(checkT.port_b, node0.port);
  connect(node0.port, plateP.port_a);
  connect(plateP.port_b, S);
  connect(T, plateT.port_a);
  connect(plateT.port_b, node0.port);
  connect(node0.port, pipe.port_a);
  connect(pipe.port_b, accumulator.port);
  connect(accumulator.port, A);
  annotation(Documentation(info = "<html>
<p>The hydraulic buck converter of shared/rigs.md. Node 0 (dead volume V_0) is fed from S
through V_P and drained to T through V_T; the check valves V_CHK,P (node 0 to S) and
V_CHK,T (T to node 0) let the pipe flow go on while both switching valves are closed. The
pipe from node 0 to A is a <code>TLMLine</code> (wave travel time l_p/c = 0.91 ms); node A
is the accumulator (polytropic gas, empty below the pre-charge) with V_h of hose oil; a
cylinder at A adds its chamber volume.</p>
<p>Actuation: <code>HydroSim.Blocks.PWM</code> at f_S samples the duty ratio at the start
of every period. Signed mode: kappa &gt; 0 opens V_P for kappa T_P (lifting), kappa &lt; 0
opens V_T for |kappa| T_P (lowering, the pipe momentum pushes oil back into S through
V_CHK,P), kappa = 0 closes both (no energy at rest). Complementary mode
(<code>complementary = true</code>): V_P for kappa T_P and V_T for the rest of the
period; it never rests. The valve stroke ramps over t_sw, and with 50 % overlap a command
shorter than t_sw/2 never opens the valve (|kappa| &lt; 0.05 is closed in the signed mode).</p>
<p>Check valves: static (<code>HydroSim.Valves.CheckValve</code>) by default as in the
paper's simulation, or with plate dynamics (<code>plateDynamics = true</code>,
<code>HydroSim.Valves.CheckValvePlate</code>, f_plate, D_plate). <code>plateDynamics</code>
and <code>complementary</code> select components and are structural: change them by a
modifier, e.g. <code>HBC030.Converter hbc(plateDynamics = true)</code>, not by --set.</p>
<p>Initialization: node 0 starts at p_0_start; node A at p_A_start when
<code>fixPressure_A</code>, else the component connected at A (the cylinder) sets it.</p>
</html>"));
end Converter;
