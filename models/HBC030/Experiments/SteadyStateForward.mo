within HBC030.Experiments;
model SteadyStateForward "HBC forward (lifting) mode on a purely resistive load: throttle A -> T (paper Fig. 5)"
  import HydroSim.Units;
  parameter HydroSim.Fluids.Oil oil "Oil of the whole rig";
  parameter Units.Pressure p_S = 100e5 "Supply pressure (paper: 100 bar)";
  parameter Units.Pressure p_T = 8e5 "Tank pressure (paper: 8 bar)";
  parameter Real duty(unit = "1") = 0.5 "Duty ratio kappa (constant)";
  parameter Units.VolumeFlowRate Q_load = 5 / 60000 "Throttle opening: flow of the load throttle at dp_load (assumed 5 l/min)";
  parameter Units.PressureDifference dp_load = 50e5 "Pressure drop of the throttle's nominal flow (50 bar)";
  parameter Units.Time t_window = 0.2 "Start of the averaging window of E_S, E_A and E_R (default: the last 10 periods of the run)";
  parameter Units.Pressure p_start = p_T + 0.9 * duty * (p_S - p_T) "Initial pressure of node 0 and node A (a guess near the steady state)";
  HydroSim.Sources.PressureSource supply(p = p_S) "Constant-pressure supply";
  HydroSim.Sources.Tank tank(p = p_T) "Tank line";
  HydroSim.Blocks.Constant command(k = duty) "Constant duty ratio";
  Converter hbc(oil = oil, p_0_start = p_start, p_A_start = p_start, fixPressure_A = true) "The HBC030";
  HydroSim.Restrictions.TurbulentOrifice throttle(Q_N = Q_load, dp_N = dp_load) "Resistive load A -> T";
  Units.VolumeFlowRate q_S = -supply.port.q "Net flow out of the supply";
  Units.VolumeFlowRate q_A = throttle.q "Load flow";
  Units.Pressure p_A = hbc.A.p "Load pressure at node A";
  Units.Pressure p_0 = hbc.node0.p "Pressure at node 0";
  Units.Power power_S = (p_S - p_T) * q_S "Power from the supply against p_T";
  Units.Power power_A = (p_A - p_T) * q_A "Power into the load against p_T";
  Units.Power power_R = (p_S - p_T) * q_A "Power resistance control would take for the same load flow";
  Units.Energy W_S(start = 0, fixed = true) "Energy from the supply against p_T: integral of (p_S - p_T) q_S";
  Units.Energy W_A(start = 0, fixed = true) "Energy into the load against p_T: integral of (p_A - p_T) q_A";
  Units.Volume V_A(start = 0, fixed = true) "Volume passed to the load";
  Units.Energy W_R(start = 0, fixed = true) "Energy resistance control would take for the same load flow: integral of (p_S - p_T) q_A";
  Units.Power power_C = (p_A - p_T) * hbc.accumulator.port.q "Power into the storage of node A (accumulator and hose oil) against p_T";
  Units.Energy E_C(start = 0, fixed = true) "Energy stored at node A over the window from t_window on: zero over whole periods of the periodic steady state";
  Real V_C(unit = "m3", nominal = 1e-6, start = 0, fixed = true) "Net volume stored at node A over the window from t_window on (the settling check of docs/rigs/point.sh)";
  Units.Energy E_S(start = 0, fixed = true) "W_S over the window from t_window on";
  Units.Energy E_A(start = 0, fixed = true) "W_A over the window from t_window on";
  Units.Energy E_R(start = 0, fixed = true) "W_R over the window from t_window on";
equation
  connect(supply.port, hbc.S);
  connect(hbc.T, tank.port);
  connect(command.y, hbc.kappa);
  connect(hbc.A, throttle.port_a);
  connect(throttle.port_b, tank.port);
  der(W_S) = power_S;
  der(W_A) = power_A;
  der(V_A) = q_A;
  der(W_R) = power_R;
  der(E_S) = if time >= t_window then power_S else 0;
  der(E_C) = if time >= t_window then power_C else 0;
  der(V_C) = if time >= t_window then hbc.accumulator.port.q else 0;
  der(E_A) = if time >= t_window then power_A else 0;
  der(E_R) = if time >= t_window then power_R else 0;
  annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4, Tolerance = 1e-5), Documentation(info = "<html>
<p>The cylinder replaced by an adjustable throttle from A to the tank (paper Sec. 2.2).
Over whole switching periods of the periodic steady state the forward efficiency is
eta = (W_A(t2) - W_A(t1))/(W_S(t2) - W_S(t1)), against resistance control
eta_R = (p_A - p_T)/(p_S - p_T), i.e. W_A/W_R over the same periods, or as means of the
powers: eta = mean(power_A)/mean(power_S), eta_R = mean(power_A)/mean(power_R). E_S, E_A
and E_R integrate from t_window on, so eta = E_A/E_S and eta_R = E_A/E_R at the end of the
run (exact, where means of the sampled powers miss their fast changes at the switchings).
Sweep duty and Q_load; see docs/rigs.md.</p>
</html>"));
end SteadyStateForward;
