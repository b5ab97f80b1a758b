within HBC030.Experiments;
model SteadyStateRecuperation "HBC backward (recuperation) mode: a load pressure source feeds A through a throttle (paper Fig. 6)"
  import HydroSim.Units;
  parameter HydroSim.Fluids.Oil oil "Oil of the whole rig";
  parameter Units.Pressure p_S = 100e5 "Supply pressure (paper: 100 bar)";
  parameter Units.Pressure p_T = 8e5 "Tank pressure (paper: 8 bar)";
  parameter Units.Pressure p_L = 63.4e5 "Load pressure source (assumed: the holding pressure of the drive)";
  parameter Real duty(unit = "1") = -0.5 "Duty ratio kappa (negative: V_T pulses)";
  parameter Units.VolumeFlowRate Q_load = 5 / 60000 "Throttle opening: flow at dp_load (assumed 5 l/min)";
  parameter Units.PressureDifference dp_load = 10e5 "Pressure drop of the throttle's nominal flow (10 bar)";
  parameter Units.Time t_window = 0.2 "Start of the averaging window of E_S and E_L (default: the last 10 periods of the run)";
  parameter Units.Pressure p_start = 50e5 "Initial pressure of node 0 and node A";
  HydroSim.Sources.PressureSource supply(p = p_S) "Constant-pressure supply (takes the recuperated oil)";
  HydroSim.Sources.Tank tank(p = p_T) "Tank line";
  HydroSim.Sources.PressureSource load(p = p_L) "Load pressure (the lowered load)";
  HydroSim.Blocks.Constant command(k = duty) "Constant duty ratio";
  Converter hbc(oil = oil, p_0_start = p_start, p_A_start = p_start, fixPressure_A = true) "The HBC030";
  HydroSim.Restrictions.TurbulentOrifice throttle(Q_N = Q_load, dp_N = dp_load) "Resistive load, load source -> A";
  Units.VolumeFlowRate q_S = -supply.port.q "Net flow out of the supply (negative: recuperated)";
  Units.VolumeFlowRate q_A = throttle.q "Flow from the load into A";
  Units.Pressure p_A = hbc.A.p "Pressure at node A";
  Units.Pressure p_0 = hbc.node0.p "Pressure at node 0";
  Units.Power power_S = -(p_S - p_T) * q_S "Power returned to the supply against p_T";
  Units.Power power_L = (p_L - p_T) * q_A "Power taken from the load against p_T";
  Units.Energy W_S(start = 0, fixed = true) "Energy returned to the supply against p_T: integral of -(p_S - p_T) q_S";
  Units.Energy W_L(start = 0, fixed = true) "Energy taken from the load against p_T: integral of (p_L - p_T) q_A";
  Units.Volume V_A(start = 0, fixed = true) "Volume taken from the load";
  Units.Power power_C = (p_A - p_T) * hbc.accumulator.port.q "Power into the storage of node A (accumulator and hose oil) against p_T";
  Units.Energy E_C(start = 0, fixed = true) "Energy stored at node A over the window from t_window on: zero over whole periods of the periodic steady state";
  Real V_C(unit = "m3", nominal = 1e-6, start = 0, fixed = true) "Net volume stored at node A over the window from t_window on (the settling check of docs/rigs/point.sh)";
  Units.Energy E_S(start = 0, fixed = true) "W_S over the window from t_window on";
  Units.Energy E_L(start = 0, fixed = true) "W_L over the window from t_window on";
equation
  connect(supply.port, hbc.S);
  connect(hbc.T, tank.port);
  connect(command.y, hbc.kappa);
  connect(load.port, throttle.port_a);
  connect(throttle.port_b, hbc.A);
  der(W_S) = power_S;
  der(W_L) = power_L;
  der(E_S) = if time >= t_window then power_S else 0;
  der(E_C) = if time >= t_window then power_C else 0;
  der(V_C) = if time >= t_window then hbc.accumulator.port.q else 0;
  der(E_L) = if time >= t_window then power_L else 0;
  der(V_A) = q_A;
  annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4, Tolerance = 1e-5), Documentation(info = "<html>
<p>Recuperation (paper Fig. 6): the load source at p_L drives oil through the throttle into
A; V_T pulses for |kappa| T_P accelerate the pipe flow, which the check valve V_CHK,P then
pushes into the supply. Recuperation efficiency over whole periods of the periodic steady
state: eta = (W_S(t2) - W_S(t1))/(W_L(t2) - W_L(t1)) = mean(power_S)/mean(power_L), or E_S/E_L at the end of a run
(E_S and E_L integrate from t_window on).</p>
</html>"));
end SteadyStateRecuperation;
