within HydroSim;
package Examples "Small circuits, one or more per package, each compared with an analytic solution in the tests"
  model OrificeCharacteristics "Turbulent, laminar orifice and fitting swept through -10 .. +10 bar"
    Blocks.Ramp ramp(offset = 0, height = 20e5, duration = 1) "Pressure at port_a: 0 .. 20 bar";
    Sources.PressureSignal source "Swept pressure";
    Sources.PressureSource back(p = 10e5) "Pressure at port_b: 10 bar";
    Restrictions.TurbulentOrifice turbulent(Q_N = 10 / 60000, dp_N = 5e5, dp_tr = 5e3) "10 l/min at 5 bar";
    Restrictions.LaminarOrifice laminar(Q_N = 1 / 60000, dp_N = 10e5) "1 l/min at 10 bar";
    Restrictions.Fitting bend(d = 3e-3, zeta = 0.3) "Bend in the 3 mm pipe";
  equation
    connect(ramp.y, source.p_in);
    connect(source.port, turbulent.port_a);
    connect(turbulent.port_b, back.port);
    connect(source.port, laminar.port_a);
    connect(laminar.port_b, back.port);
    connect(source.port, bend.port_a);
    connect(bend.port_b, back.port);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>Every restriction sits between a pressure ramping from 0 to 20 bar and 10 bar, so the
pressure drop sweeps from -10 to +10 bar in one second and the flows are the static laws:
q = K sign(dp) sqrt(|dp|) (turbulent, fitting) outside the transition band, q = G dp.</p>
</html>"));
  end OrificeCharacteristics;

  model VolumeCharging "Volume charged through a laminar orifice: first-order exponential"
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Restrictions.LaminarOrifice throttle(Q_N = 1 / 60000, dp_N = 100e5) "Laminar throttle";
    Volumes.Volume volume(V = 1e-4, p_start = 1e5) "Volume 0.1 l, starts at 1 bar";
    Restrictions.LaminarOrifice throttle2(Q_N = 1 / 60000, dp_N = 100e5) "Second throttle";
    Volumes.Volume steady(V = 1e-4, steadyState = true) "Volume that starts at steady state";
  equation
    connect(supply.port, throttle.port_a);
    connect(throttle.port_b, volume.port);
    connect(supply.port, throttle2.port_a);
    connect(throttle2.port_b, steady.port);
    annotation(experiment(StartTime = 0, StopTime = 0.5, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>(V/E) dp/dt = G (p_S - p): p(t) = p_S + (p_0 - p_S) exp(-t/tau), tau = V/(E G)
= 1e-4 / (1.4e9 * 1.667e-12) = 0.0429 s. The second volume starts at steady state, i.e. at
p_S, and stays there.</p>
</html>"));
  end VolumeCharging;

  model AccumulatorCharging "Piston accumulator filled by a constant flow from below its pre-charge"
    Sources.FlowSource pump(q = 2e-6) "0.12 l/min into the accumulator";
    Volumes.PistonAccumulator accumulator(V_A = 0.04e-3, p_0G = 40e5, kappa = 1.4, V_oil = 1e-6, p_start = 20e5) "HBC accumulator, starts empty at 20 bar";
  equation
    connect(pump.port, accumulator.port);
    annotation(experiment(StartTime = 0, StopTime = 8, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>Below the pre-charge only the port volume V_oil takes oil: the pressure rises at
q E / V_oil and reaches p_0G after V_oil (p_0G - p_start)/(E q) = 0.71 ms. Then the gas is
compressed: with the stored oil volume V(t) the gas follows p V_G^kappa = p_0G V_A^kappa.</p>
</html>"));
  end AccumulatorCharging;

  model PipeStartUp "Inertance pipe switched onto a pressure difference: the flow builds up with L/R"
    Sources.PressureSource supply(p = 50e5) "50 bar";
    Lines.InertancePipe pipe(l = 1.15, d = 3e-3) "HBC inertance pipe";
    Sources.Tank tank(p = 1e5) "Tank at 1 bar";
    Sources.PressureSource supply2(p = 50e5) "50 bar";
    Lines.SegmentedLine line(n = 4, l = 1.15, d = 3e-3, p_start = 1e5) "Same pipe as 4 segments";
    Sources.Tank tank2(p = 1e5) "Tank at 1 bar";
    Sources.PressureSource supply3(p = 50e5) "50 bar";
    Lines.InertancePipe turbulentPipe(l = 1.15, d = 3e-3, turbulent = true) "Same pipe with Blasius friction";
    Sources.Tank tank3(p = 1e5) "Tank at 1 bar";
    Sources.PressureSource supply4(p = 50e5) "50 bar";
    Lines.SegmentedLine turbulentLine(n = 4, l = 1.15, d = 3e-3, p_start = 1e5, turbulent = true) "Segmented pipe with Blasius friction";
    Sources.Tank tank4(p = 1e5) "Tank at 1 bar";
  equation
    connect(supply4.port, turbulentLine.port_a);
    connect(turbulentLine.port_b, tank4.port);
    connect(supply.port, pipe.port_a);
    connect(pipe.port_b, tank.port);
    connect(supply2.port, line.port_a);
    connect(line.port_b, tank2.port);
    connect(supply3.port, turbulentPipe.port_a);
    connect(turbulentPipe.port_b, tank3.port);
    annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>L dq/dt = dp - R q: q(t) = dp/R (1 - exp(-t R/L)); L/R = 18.8 ms for the HBC pipe. The
segmented line reaches the same steady flow dp/R. With Blasius friction the steady mean
velocity solves dp = 0.3164 Re^-0.25 (l/d) rho v^2/2.</p>
</html>"));
  end PipeStartUp;

  model CylinderLift "Dead load lifted by the paper's cylinder through a throttle, up to the end stop"
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Restrictions.TurbulentOrifice throttle(Q_N = 2 / 60000, dp_N = 5e5) "Metering throttle 2 l/min at 5 bar";
    Cylinders.CylinderRigidAnnulus cylinder(p_A_start = 100e5 * (0.032 ^ 2 - 0.020 ^ 2) / 0.032 ^ 2 + 20 * 9.81 / (3.141592653589793 / 4 * 0.032 ^ 2), V_0A = 1e-6) "Cylinder, annulus on the supply";
    Mechanics.Mass load(m = 20, g = 9.81, s_start = 0) "Dead load";
    Mechanics.Damper friction(d = 200) "Viscous friction (paper)";
    Mechanics.Fixed ground "Housing";
  equation
    connect(supply.port, throttle.port_a);
    connect(throttle.port_b, cylinder.port_A);
    connect(cylinder.port_B, supply.port);
    connect(cylinder.flange, load.flange_a);
    connect(load.flange_b, friction.flange_b);
    connect(friction.flange_a, ground.flange);
    annotation(experiment(StartTime = 0, StopTime = 3, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>The load starts at rest on the lower stop with p_A at the holding pressure
(p_S A_2 + m g)/A_1. Supply pressure on both sides makes it rise at the steady velocity where
A_1 v = K sqrt(p_S - p_A) and p_A A_1 = p_S A_2 + m g + d v, until the upper stop at 0.2 m
holds it with the force (p_S (A_1 - A_2) - m g).</p>
</html>"));
  end CylinderLift;

  model CylinderTwoChambers "Differential cylinder metered in and out, moving a horizontal damped load"
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
    Restrictions.TurbulentOrifice meterIn(Q_N = 2 / 60000, dp_N = 5e5) "P -> A";
    Restrictions.TurbulentOrifice meterOut(Q_N = 2 / 60000, dp_N = 5e5) "B -> T";
    Cylinders.DifferentialCylinder cylinder(x(start = 0.05), p_A_start = 1e5, p_B_start = 1e5) "Cylinder of the rigs";
    Mechanics.Mass load(m = 20, g = 0, s_start = 0.05) "Horizontal load";
    Mechanics.Damper friction(d = 2000) "Viscous friction";
    Mechanics.Fixed ground "Housing";
  equation
    connect(supply.port, meterIn.port_a);
    connect(meterIn.port_b, cylinder.port_A);
    connect(cylinder.port_B, meterOut.port_a);
    connect(meterOut.port_b, tank.port);
    connect(cylinder.flange, load.flange_a);
    connect(load.flange_b, friction.flange_b);
    connect(friction.flange_a, ground.flange);
    annotation(experiment(StartTime = 0, StopTime = 0.5, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>Steady extension at the velocity v where A_1 v = K sqrt(p_S - p_A),
A_2 v = K sqrt(p_B - p_T) and p_A A_1 - p_B A_2 = d v.</p>
</html>"));
  end CylinderTwoChambers;

  model MassSpring "Mass hanging on a spring under gravity: oscillation about the static deflection"
    Mechanics.Fixed ceiling "Fixed point";
    Mechanics.Spring spring(c = 1e4, s_rel0 = 0) "Spring";
    Mechanics.Mass mass(m = 1, g = 9.81, s_start = 0) "Mass";
  equation
    connect(ceiling.flange, spring.flange_a);
    connect(spring.flange_b, mass.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>s(t) = -(m g/c)(1 - cos(w t)), w = sqrt(c/m) = 100 rad/s.</p>
</html>"));
  end MassSpring;

  model MassOnARamp "Masses on a frictionless 30 deg ramp: one sliding freely, one held by a spring"
    Mechanics.Mass slider(m = 2, g = 9.81, inclination = 0.5235987755982988) "2 kg on a 30 deg ramp, released at rest";
    Mechanics.Fixed anchor "Anchor of the spring up the ramp";
    Mechanics.Spring spring(c = 1e4) "Spring 10 N/mm along the ramp";
    Mechanics.Mass held(m = 1, g = 9.81, inclination = 0.5235987755982988) "1 kg on the same ramp, on the spring";
  equation
    connect(anchor.flange, spring.flange_a);
    connect(spring.flange_b, held.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>Along the ramp only g sin(30 deg) = g/2 acts: the slider moves down as
s = -g sin(alpha) t^2/2, the held mass oscillates about the static deflection
-m g sin(alpha)/c = -0.49 mm, s = -(m g sin(alpha)/c)(1 - cos(w t)), w = sqrt(c/m).</p>
</html>"));
  end MassOnARamp;

  model FilterSteps "PT1, PT2 and PI step responses"
    Blocks.Step step(height = 1, startTime = 0.1) "Unit step at 0.1 s";
    Blocks.PT1 pt1(k = 2, T = 0.05) "First-order lag";
    Blocks.PT2 pt2(k = 1, f_c = 30, D = 0.7) "Spool dynamics of the HPD valve";
    Blocks.PI pi(k = 2, T_i = 0.1, yMax = 5) "PI controller, limited to 5";
    Blocks.Limiter limiter(uMax = 0.5) "Limiter";
  equation
    connect(step.y, pt1.u);
    connect(step.y, pt2.u);
    connect(step.y, pi.u);
    connect(step.y, limiter.u);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>PT1: k (1 - exp(-t/T)). PT2: overshoot exp(-pi D/sqrt(1 - D^2)) = 4.60 % at
t = pi/(w sqrt(1 - D^2)). PI: y = k (1 + t/T_i) until it reaches 5 at t = 0.15 s after the
step; the back-calculation then holds the integrator at yMax/k.</p>
</html>"));
  end FilterSteps;

  model PumpAndMotor "Pumps at constant and signal speed against a supply; fixed and variable motors accelerating inertias"
    Mechanics.ConstantSpeed drive(w = 157.07963267948966) "1500 rev/min";
    PumpsMotors.FixedPump pump(D = 10e-6 / (2 * 3.141592653589793), eta_v = 0.95, eta_hm = 0.9) "10 cm3/rev";
    Sources.Tank tank(p = 1e5) "Suction";
    Sources.PressureSource supply(p = 100e5) "Delivery at 100 bar";
    Sources.PressureSource supply2(p = 100e5) "Motor supply";
    Sources.Tank tank2(p = 1e5) "Motor return";
    PumpsMotors.FixedMotor motor(D = 10e-6 / (2 * 3.141592653589793), eta_v = 0.9, eta_hm = 0.85) "10 cm3/rev";
    Mechanics.Inertia inertia(J = 0.1) "Flywheel";
    Blocks.Constant half(k = 0.5) "Half displacement";
    PumpsMotors.VariableMotor variableMotor(D_max = 10e-6 / (2 * 3.141592653589793), eta_v = 0.9, eta_hm = 0.85) "10 cm3/rev at full displacement";
    Mechanics.Inertia inertia2(J = 0.1) "Flywheel of the variable motor";
    Blocks.Constant speed(k = 100) "100 rad/s";
    Mechanics.SpeedSource speedDrive "Speed given as a signal";
    PumpsMotors.FixedPump pump2(D = 10e-6 / (2 * 3.141592653589793), eta_v = 0.95, eta_hm = 0.9) "Pump at a signal speed";
  equation
    connect(half.y, variableMotor.epsilon);
    connect(supply2.port, variableMotor.port_A);
    connect(variableMotor.port_B, tank2.port);
    connect(variableMotor.flange, inertia2.flange_a);
    connect(speed.y, speedDrive.w_ref);
    connect(speedDrive.flange, pump2.flange);
    connect(tank.port, pump2.port_S);
    connect(pump2.port_P, supply.port);
    connect(drive.flange, pump.flange);
    connect(tank.port, pump.port_S);
    connect(pump.port_P, supply.port);
    connect(supply2.port, motor.port_A);
    connect(motor.port_B, tank2.port);
    connect(motor.flange, inertia.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>Pump: q = eta_v D w, tau = D dp / eta_hm (a second pump runs at a speed signal of
100 rad/s into the same supply). Motor: J dw/dt = eta_hm D dp, so w = eta_hm D dp t / J and
q = D w / eta_v; the variable motor at half displacement accelerates at half that rate.</p>
</html>"));
  end PumpAndMotor;

  model EnergyOfARamp "Energy meter on a laminar throttle fed by a pressure ramp"
    Blocks.Ramp ramp(offset = 1e5, height = 100e5, duration = 1) "1 .. 101 bar";
    Sources.PressureSignal source "Ramped supply";
    Sensors.EnergyMeter meter "Energy delivered";
    Sensors.PowerSensor power "Power delivered";
    Restrictions.LaminarOrifice throttle(Q_N = 1 / 60000, dp_N = 100e5) "Load";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
  equation
    connect(ramp.y, source.p_in);
    connect(source.port, meter.port_a);
    connect(meter.port_b, power.port_a);
    connect(power.port_b, throttle.port_a);
    connect(throttle.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>p = p_T + r t, q = G r t: W(t) = G (p_T r t^2/2 + r^2 t^3/3).</p>
</html>"));
  end EnergyOfARamp;

  model SwitchingValveStep "Switching valve opened by a step command, feeding a volume with a laminar load"
    Blocks.Step command(height = 1, startTime = 0.01) "Open at 10 ms";
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Valves.SwitchingValve valve "HBC switching valve: 10 l/min at 5 bar, 1 ms, 50 % overlap";
    Volumes.Volume volume(V = 1e-5, p_start = 1e5) "Volume 10 cm3";
    Restrictions.LaminarOrifice load(Q_N = 5 / 60000, dp_N = 50e5) "Laminar load 5 l/min at 50 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
  equation
    connect(command.y, valve.command);
    connect(supply.port, valve.port_a);
    connect(valve.port_b, volume.port);
    connect(volume.port, load.port_a);
    connect(load.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 0.05, Interval = 1e-5, Tolerance = 1e-8), Documentation(info = "<html>
<p>The stroke ramps from 0 to 1 in 1 ms after the command; the metering opens only after
half of it (0.5 ms). Steady state: Q_N sqrt((p_S - p)/dp_N) = G (p - p_T).</p>
</html>"));
  end SwitchingValveStep;

  model CheckValveVolume "Check valve between a sinusoidal pressure and a volume drained by a throttle"
    Blocks.Sine sine(amplitude = 50e5, f = 5, offset = 50e5) "0 .. 100 bar at 5 Hz";
    Sources.PressureSignal source "Pulsating supply";
    Valves.CheckValve check "Check valve 20 l/min at 5 bar, no cracking pressure";
    Volumes.Volume volume(V = 1e-5, p_start = 1e5) "Volume 10 cm3";
    Restrictions.LaminarOrifice drain(Q_N = 1 / 60000, dp_N = 50e5) "Drain 1 l/min at 50 bar";
    Sources.Tank tank(p = 1e5) "Tank";
  equation
    connect(sine.y, source.p_in);
    connect(source.port, check.port_a);
    connect(check.port_b, volume.port);
    connect(volume.port, drain.port_a);
    connect(drain.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 0.4, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>The volume is pumped up to near the peak pressure and held there by the check valve, which
never lets oil flow back while the source pressure falls.</p>
</html>"));
  end CheckValveVolume;

  model ReliefValveVolume "Constant flow into a volume protected by a static and a dynamic relief valve"
    Sources.FlowSource pump(q = 10 / 60000) "10 l/min";
    Volumes.Volume volume(V = 1e-4, p_start = 1e5) "Volume 0.1 l";
    Valves.ReliefValve relief(p_set = 100e5, dp_band = 5e5, Q_N = 20 / 60000, dp_N = 5e5) "Static relief valve 100 bar";
    Sources.Tank tank(p = 1e5) "Tank";
    Sources.FlowSource pump2(q = 10 / 60000) "10 l/min";
    Volumes.Volume volume2(V = 1e-4, p_start = 1e5) "Volume 0.1 l";
    Valves.ReliefValveDynamic relief2(p_set = 100e5, dp_band = 5e5, Q_N = 20 / 60000, dp_N = 5e5, T = 2e-3) "Relief valve with a 2 ms lag";
    Sources.Tank tank2(p = 1e5) "Tank";
  equation
    connect(pump.port, volume.port);
    connect(volume.port, relief.port_a);
    connect(relief.port_b, tank.port);
    connect(pump2.port, volume2.port);
    connect(volume2.port, relief2.port_a);
    connect(relief2.port_b, tank2.port);
    annotation(experiment(StartTime = 0, StopTime = 0.5, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>The pump fills the volume at q E/V = 2.3e9 Pa/s until the valve cracks at 100 bar (after
4.2 ms); the pressure then settles where the valve passes the whole flow:
q = a(p) K sqrt(p - p_T), a the smoothstep over the band. The dynamic valve overshoots
first and settles at the same pressure.</p>
</html>"));
  end ReliefValveVolume;

  model ReliefValvePoppetRamp "Slow flow ramp into volumes protected by the poppet and by the static relief valve: the pressure override"
    Blocks.Ramp ramp(height = 20 / 60000, duration = 2) "Pump flow 0 -> 20 l/min over 2 s";
    Sources.FlowSignal pump "Pump";
    Volumes.Volume volume(V = 1e-4, p_start = 1e5) "Volume 0.1 l";
    Valves.ReliefValvePoppet relief "Poppet relief valve, cracking at 100 bar (defaults)";
    Sources.Tank tank(p = 1e5) "Tank";
    Sources.FlowSignal pump2 "Second pump, the same ramp";
    Volumes.Volume volume2(V = 1e-4, p_start = 1e5) "Volume 0.1 l";
    Valves.ReliefValve staticRelief(p_set = 100e5, dp_band = 5e5, Q_N = 20 / 60000, dp_N = 5e5) "Static relief valve 100 bar";
  equation
    connect(ramp.y, pump.q_in);
    connect(pump.port, volume.port);
    connect(volume.port, relief.port_a);
    connect(relief.port_b, tank.port);
    connect(ramp.y, pump2.q_in);
    connect(pump2.port, volume2.port);
    connect(volume2.port, staticRelief.port_a);
    connect(staticRelief.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 2, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>The pump flow rises slowly; the volume fills (closed valve, no flow) until dp = p_crack
= 100 bar after 92 ms, then the poppet lifts and the inlet pressure follows the valve's
steady characteristic, the lift x = A (dp - p_crack)/(k + K_f dp) with
q = K_x x sqrt(dp): 105.8 bar at 5 l/min, 111.8 bar at 10 l/min, 124.1 bar at 20 l/min.
The ramp is slow enough (dq/dt = 10 l/min per s) that the volume's compressibility flow and
the poppet's lag are below 0.2 % of the override. The static valve beside it follows its
smoothstep characteristic q = a((dp - p_set)/dp_band) K sqrt(dp), a far stiffer one (its
override at 20 l/min is 1.5 bar) that has no dynamics of its own.</p>
</html>"));
  end ReliefValvePoppetRamp;

  model ReliefValvePoppetStep "Flow step into a small volume with the poppet relief valve: overshoot, impacts, settling"
    Sources.FlowSource pump(q = 10 / 60000) "10 l/min from the start";
    Volumes.Volume volume(V = 1e-5, p_start = 1e5) "Volume 10 cm3";
    Valves.ReliefValvePoppet relief "Poppet relief valve, cracking at 100 bar (defaults)";
    Sources.Tank tank(p = 1e5) "Tank";
  equation
    connect(pump.port, volume.port);
    connect(volume.port, relief.port_a);
    connect(relief.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 0.05, Interval = 1e-5, Tolerance = 1e-8), Documentation(info = "<html>
<p>10 l/min into 10 cm3 raises the pressure at q E/V = 2300 bar/s: the valve cracks after
0.42 ms, the pressure overshoots while the poppet accelerates, and with the default damping
(150 N s/m, above the Routh limit of 64.5 N s/m at this flow and volume, see
<code>Valves.ReliefValvePoppet</code>) the poppet settles at the steady lift of 0.134 mm and
111.8 bar instead of chattering on its seat.</p>
</html>"));
  end ReliefValvePoppetStep;

  model PumpValveCylinder "Pump, poppet relief valve and 4/3 valve lifting a load with a cylinder, up to its end stop"
    Mechanics.ConstantSpeed motor(w = 157.07963267948966) "Electric motor 1500 rev/min";
    PumpsMotors.FixedPump pump(D = 5e-6 / (2 * 3.141592653589793), eta_v = 0.95, eta_hm = 0.9) "Pump 5 cm3/rev: 7.1 l/min";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
    Volumes.Volume pumpLine(V = 1e-4, p_start = 1e5) "Pump line 0.1 l";
    Valves.ReliefValvePoppet relief "Poppet relief valve, cracking at 100 bar (defaults)";
    Blocks.Constant command(k = 1) "Spool fully shifted: P -> A, B -> T";
    Valves.DirectionalValve43 valve(Q_N = 10 / 60000, dp_N = 5e5) "4/3 valve, closed centre, 10 l/min at 5 bar per edge";
    Cylinders.DifferentialCylinder cylinder(stroke = 0.1) "Cylinder 32/20 mm, stroke 100 mm";
    Mechanics.Mass load(m = 100, g = 9.81) "Load 100 kg lifted in +s";
    Mechanics.Damper friction(d = 2e4) "Viscous friction of the guide";
    Mechanics.Fixed ground "Housing";
  equation
    connect(motor.flange, pump.flange);
    connect(tank.port, pump.port_S);
    connect(pump.port_P, pumpLine.port);
    connect(pumpLine.port, relief.port_a);
    connect(relief.port_b, tank.port);
    connect(pumpLine.port, valve.port_P);
    connect(valve.port_T, tank.port);
    connect(command.y, valve.command);
    connect(valve.port_A, cylinder.port_A);
    connect(valve.port_B, cylinder.port_B);
    connect(cylinder.flange, load.flange_a);
    connect(load.flange_b, friction.flange_b);
    connect(friction.flange_a, ground.flange);
    annotation(experiment(StartTime = 0, StopTime = 1.2, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>The pump delivers q_P = eta_v D w = 7.1 l/min. While the cylinder extends, the relief
valve stays on its seat and all of q_P enters chamber A: v = q_P/A_1 = 0.148 m/s, with
p_B = p_T + (A_2 v/K)^2 and p_A = (m g + d v + p_B A_2)/A_1 from the force balance and the pump
pressure p_A + (q_P/K)^2 (K = Q_N/sqrt(dp_N) per edge): about 52 bar (the viscous guide damps the oil-spring oscillation of the load within 0.1 s). At x = stroke
(after 0.68 s) the end stop holds the piston and the pump flow goes over the relief
valve, whose inlet pressure then is the steady poppet characteristic at q_P (108.3 bar
above the tank).</p>
</html>"));
  end PumpValveCylinder;

  model LineBranch "Supply, a replaceable line and a laminar load to the tank (the branch of LinesInterchanged)"
    replaceable Lines.InertancePipe line constrainedby Interfaces.PartialLine "The line: any class of Lines (default the HBC inertance pipe)";
    Sources.PressureSource supply(p = 51e5) "Supply 51 bar";
    Restrictions.LaminarOrifice load(Q_N = 5 / 60000, dp_N = 50e5) "Laminar load, 5 l/min at 50 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
  equation
    connect(supply.port, line.port_a);
    connect(line.port_b, load.port_a);
    connect(load.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 0.1, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>From rest the flow rises to the steady q = (p_S - p_T)/(R + 1/G): the line's
Hagen-Poiseuille resistance R = 128 mu l/(pi d^4) = 7.55e9 Pa s/m3 in series with the load,
G = 5 l/min / 50 bar, so q = 4.44 l/min.</p>
</html>"));
  end LineBranch;

  model LinesInterchanged "One branch with each of the three lines, swapped by redeclare: the same steady flow"
    LineBranch pipe "Inertance pipe (the default line)";
    LineBranch segmented(redeclare Lines.SegmentedLine line(n = 4)) "The line as 4 segments";
    LineBranch tlm(redeclare Lines.TLMLine line) "Transmission line with laminar friction";
    annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>The three lines of <code>Lines</code> share the interface <code>Interfaces.PartialLine</code>,
so one circuit takes each by <code>redeclare</code>. They differ in the transient (the
inertance pipe rises with L/(R + 1/G) = 2.1 ms, the transmission line in steps of its
round trip 2 l/c = 1.8 ms, the segmented line in between) and agree in the steady flow
(p_S - p_T)/(R + 1/G).</p>
</html>"));
  end LinesInterchanged;

  model SpringDamperRelease "Mass released from a deflected spring-damper: a damped oscillation"
    Mechanics.Fixed wall "Wall";
    Mechanics.SpringDamper suspension(c = 1e4, d = 20) "Spring 10 N/mm with a damper 20 N s/m";
    Mechanics.Mass body(m = 1, s_start = 0.01) "Mass 1 kg released at 10 mm";
  equation
    connect(wall.flange, suspension.flange_a);
    connect(suspension.flange_b, body.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 0.2, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>m x'' + d x' + c x = 0 from x(0) = 10 mm at rest: w_0 = sqrt(c/m) = 100 rad/s,
zeta = d/(2 sqrt(c m)) = 0.1, x(t) = x_0 e^(-zeta w_0 t) (cos w_d t + zeta/sqrt(1 - zeta^2)
sin w_d t), w_d = w_0 sqrt(1 - zeta^2).</p>
</html>"));
  end SpringDamperRelease;

  model TorqueAndHeldMotor "A torque accelerating an inertia; a hydraulic motor held by a fixed flange"
    Blocks.Constant torque(k = 2) "2 N m";
    Mechanics.Torque drive "Torque source";
    Mechanics.Inertia flywheel(J = 0.01) "Flywheel 0.01 kg m2";
    Sources.PressureSource supply(p = 101e5) "101 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
    PumpsMotors.FixedMotor motor(D = 10e-6 / (2 * 3.141592653589793), eta_v = 0.9, eta_hm = 0.85) "Motor 10 cm3/rev";
    Mechanics.FixedRot brake "Shaft held in the housing";
  equation
    connect(torque.y, drive.tau);
    connect(drive.flange, flywheel.flange_a);
    connect(supply.port, motor.port_A);
    connect(motor.port_B, tank.port);
    connect(motor.flange, brake.flange);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>The flywheel accelerates at tau/J = 200 rad/s2 from rest (w = 200 t, phi = 100 t^2). The
held motor turns no shaft, so it takes no flow (q = D w/eta_v = 0), and the housing takes
its stall torque eta_hm D (p_A - p_B) = 13.5 N m.</p>
</html>"));
  end TorqueAndHeldMotor;

  model BladderCharging "Bladder accumulator filled by a constant flow from its pre-charge"
    Sources.FlowSource pump(q = 1 / 60000) "1 l/min";
    Volumes.BladderAccumulator accumulator(p_start = 40e5) "Bladder accumulator 0.16 l pre-charged to 40 bar, starts at the pre-charge";
  equation
    connect(pump.port, accumulator.port);
    annotation(experiment(StartTime = 0, StopTime = 4, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>The gas of the bladder (V_A = 0.16 l, p_0G = 40 bar, kappa = 1.4) is compressed by the
oil taken in, p V_G^kappa = p_0G V_A^kappa, and the pressure rises with the capacitance
C = V_G/(kappa p) + (V_A - V_G)/E + V_oil/E.</p>
</html>"));
  end BladderCharging;

  model ProportionalValveRest "3/3 proportional valve at rest with port A blocked: leakage only"
    Blocks.Constant command(k = 0) "Spool at rest";
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Sources.Tank tank(p = 8e5) "Tank 8 bar";
    Valves.ProportionalValve33 valve "HPD valve";
    Volumes.Volume chamber(V = 1e-5, p_start = 1e5) "Blocked consumer volume";
  equation
    connect(command.y, valve.command);
    connect(supply.port, valve.port_P);
    connect(valve.port_T, tank.port);
    connect(valve.port_A, chamber.port);
    annotation(experiment(StartTime = 0, StopTime = 0.2, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>Both edges leak with G = 0.2 l/min / 100 bar: p_A tends to (p_S + p_T)/2 = 54 bar with the
time constant V/(2 G E) = 10.7 ms, and the valve then takes G (p_S - p_T)/2 = 0.092 l/min
from the supply: the energy the HPD consumes at rest.</p>
</html>"));
  end ProportionalValveRest;

  model ProportionalValveMetering "3/3 proportional valve at half stroke feeding a laminar load"
    Blocks.Constant command(k = 0.5) "Half stroke P -> A";
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Sources.Tank tank(p = 8e5) "Tank 8 bar";
    Valves.ProportionalValve33 valve "HPD valve";
    Volumes.Volume chamber(V = 1e-5, p_start = 8e5) "Consumer volume";
    Restrictions.LaminarOrifice load(Q_N = 5 / 60000, dp_N = 50e5) "Laminar load to the tank";
  equation
    connect(command.y, valve.command);
    connect(supply.port, valve.port_P);
    connect(valve.port_T, tank.port);
    connect(valve.port_A, chamber.port);
    connect(chamber.port, load.port_a);
    connect(load.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>Steady state: 0.5 K sqrt(p_S - p) + G_leak (p_S - p) = G_leak (p - p_T) + G_load (p - p_T).</p>
</html>"));
  end ProportionalValveMetering;

  model EntrainedAir "Oil drawn out of a closed volume: free air keeps the absolute pressure positive"
    Volumes.Volume volume(V = 1e-5, p_start = 10e5, oil(alpha = 0.005)) "10 cm3 with 0.5 % free air at 1 bar";
    Sources.FlowSource suction(q = -1e-6) "Draws 0.06 l/min out of the volume";
  equation
    connect(suction.port, volume.port);
    annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>Without air the pressure would fall at q E/V = 1.4e8 Pa/s and pass zero after 7 ms. With
0.5 % free air the modulus falls with the pressure, E_eff tends to n p, and p decays towards
zero without reaching it; the cavitation indicator marks the volume below oil.p_cav.</p>
</html>"));
  end EntrainedAir;

  model GasSpringCylinder "Dead load on the paper's cylinder with the HBC accumulator at the piston chamber: gas spring and mass"
    parameter Units.Pressure p_S = 100e5 "Supply pressure on the annulus";
    parameter Units.Pressure p_hold = (p_S * cylinder.A_2 + load.m * 9.81) / cylinder.A_1 "Pressure that holds the load (63.4 bar)";
    Sources.PressureSource supply(p = p_S) "Annulus supply";
    Cylinders.CylinderRigidAnnulus cylinder(p_A_start = p_hold, V_0A = 1e-6) "Cylinder of the rigs, piston chamber sets the node pressure";
    Volumes.PistonAccumulator accumulator(V_A = 0.04e-3, p_0G = 40e5, kappa = 1.4, V_oil = 10e-6, fixPressure = false) "HBC accumulator with 10 cm3 of hose volume";
    Mechanics.Mass load(m = 20, g = 9.81, s_start = 0.1, v_start = 0.01) "Dead load at mid-stroke, pushed at 10 mm/s";
  equation
    connect(cylinder.port_B, supply.port);
    connect(cylinder.port_A, accumulator.port);
    connect(cylinder.flange, load.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>The piston chamber and the accumulator share one node: the cylinder sets its initial
pressure, the accumulator has <code>fixPressure = false</code>. Linearised about the holding
pressure the load oscillates at f = (1/2 pi) sqrt(A_1^2/(m C)) with
C = V_G/(kappa p) + (V_A - V_G)/E + (V_oil + V_0A + A_1 x)/E (compare
<code>Examples.GasSpringMass</code>, 15.9 Hz without the oil volumes).</p>
</html>"));
  end GasSpringCylinder;

  model FrictionSlide "Load pushed over the smooth Stribeck friction of paper eq. (3)"
    Mechanics.ConstantForce push(f = 500) "Push above the breakaway force";
    Mechanics.Mass load(m = 20, g = 0) "Horizontal load";
    Mechanics.StribeckFriction friction "Paper friction d_v = 200 N s/m, d_c = 100 N, r_H = 400 N, v_0 = 0.01 m/s";
    Mechanics.Fixed ground "Housing";
  equation
    connect(push.flange, load.flange_a);
    connect(load.flange_b, friction.flange_b);
    connect(friction.flange_a, ground.flange);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>At the terminal velocity F = d_v v + d_c + (r_H - d_c) exp(-(v/v_0)^2) (tanh(v/v_reg) = 1
there): v = (500 - 100)/200 = 2 m/s, the Stribeck term having vanished.</p>
</html>"));
  end FrictionSlide;

  model SensorCheck "Every sensor on a throttled flow and a spring-loaded mass"
    Sources.PressureSource supply(p = 50e5) "Supply 50 bar";
    Sensors.FlowSensor flowMeter "Flow into the throttle";
    Sensors.PowerSensor power "Power into the throttle";
    Restrictions.LaminarOrifice throttle(Q_N = 1 / 60000, dp_N = 10e5) "1 l/min at 10 bar";
    Sensors.DifferentialPressureSensor dp "Across the throttle";
    Sensors.PressureSensor p_in "Inlet pressure";
    Sources.Tank tank(p = 1e5) "Tank";
    Mechanics.Fixed wall "Wall";
    Mechanics.Spring spring(c = 1e4) "Spring";
    Sensors.ForceSensor force "Force in the link between spring and mass";
    Mechanics.Mass mass(m = 1, s_start = 0.01) "Mass displaced by 10 mm";
    Sensors.PositionSensor position "Position of the mass";
    Sensors.VelocitySensor velocity "Velocity of the mass";
  equation
    connect(supply.port, flowMeter.port_a);
    connect(flowMeter.port_b, power.port_a);
    connect(power.port_b, throttle.port_a);
    connect(throttle.port_b, tank.port);
    connect(dp.port_a, throttle.port_a);
    connect(dp.port_b, throttle.port_b);
    connect(p_in.port, throttle.port_a);
    connect(wall.flange, spring.flange_a);
    connect(spring.flange_b, force.flange_a);
    connect(force.flange_b, mass.flange_a);
    connect(position.flange, mass.flange_b);
    connect(velocity.flange, mass.flange_b);
    annotation(experiment(StartTime = 0, StopTime = 0.2, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>Hydraulics: q = G dp with dp = 49 bar, P = p q. Mechanics: s = 0.01 cos(w t),
w = sqrt(c/m) = 100 rad/s; the force sensor reads the spring force acting on the mass.</p>
</html>"));
  end SensorCheck;

  model BlockedCylinder "Differential cylinder with both ports blocked: the oil columns are a spring"
    parameter Units.Pressure p_A0 = 50e5 "Initial pressure in chamber A";
    Cylinders.DifferentialCylinder cylinder(p_A_start = p_A0, p_B_start = p_A0 * cylinder.A_1 / cylinder.A_2, V_0A = 5e-6, V_0B = 5e-6) "Both ports left unconnected (no flow)";
    Mechanics.Mass load(m = 20, g = 0, s_start = 0.1, v_start = 0.01) "Horizontal load at mid-stroke";
  equation
    connect(cylinder.flange, load.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 0.2, Interval = 1e-5, Tolerance = 1e-9), Documentation(info = "<html>
<p>The chambers start in force equilibrium, p_B = p_A A_1/A_2. With no flow the load rides on
the two oil springs, hydraulic stiffness k = E (A_1^2/V_A + A_2^2/V_B) with the chamber
volumes V_A = V_0A + A_1 x, V_B = V_0B + A_2 (L - x): f = (1/2 pi) sqrt(k/m).</p>
</html>"));
  end BlockedCylinder;

  model CylinderLeakage "Differential cylinder held at mid-stroke with blocked ports: the chambers equalise through the piston leakage"
    Cylinders.DifferentialCylinder cylinder(p_A_start = 100e5, p_B_start = 1e5, V_0A = 5e-6, V_0B = 5e-6, G_leak = 1e-12) "Both ports blocked, leakage 0.06 l/min per 10 bar across the piston";
    Mechanics.Fixed clamp(s0 = 0.1) "Rod clamped at mid-stroke";
  equation
    connect(cylinder.flange, clamp.flange);
    annotation(experiment(StartTime = 0, StopTime = 0.5, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>With the piston held the chamber volumes V_A = V_0A + A_1 x and V_B = V_0B + A_2 (L - x)
are constant and the leakage q = G (p_A - p_B) alone moves oil from A to B:
V_A/E dp_A/dt = -q, V_B/E dp_B/dt = q. The difference decays as
exp(-G E (1/V_A + 1/V_B) t) (time constant 23.6 ms) towards the volume-weighted mean
(V_A p_A0 + V_B p_B0)/(V_A + V_B).</p>
</html>"));
  end CylinderLeakage;

  model DirectionalValveCircuits "4/3 valve: metering at half stroke (closed centre), open and tandem centre at rest"
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
    Blocks.Constant half(k = 0.5) "Half stroke";
    Valves.DirectionalValve43 closedCentre(centre = Valves.Centre.closed) "Closed centre at s = 0.5";
    Volumes.Volume vA(V = 1e-5, p_start = 1e5) "Volume at A";
    Volumes.Volume vB(V = 1e-5, p_start = 1e5) "Volume at B";
    Restrictions.LaminarOrifice loadA(Q_N = 2 / 60000, dp_N = 50e5) "A -> tank";
    Restrictions.LaminarOrifice loadB(Q_N = 2 / 60000, dp_N = 50e5) "supply -> B";
    Blocks.Constant rest(k = 0) "Spool centred";
    Valves.DirectionalValve43 openCentre(centre = Valves.Centre.open) "Open centre at rest";
    Volumes.Volume oA(V = 1e-5, p_start = 1e5) "Volume at A";
    Volumes.Volume oB(V = 1e-5, p_start = 1e5) "Volume at B";
    Sources.FlowSource pump(q = 5 / 60000) "Pump 5 l/min";
    Volumes.Volume vP(V = 1e-5, p_start = 1e5) "Pump line volume";
    Valves.DirectionalValve43 tandemCentre(centre = Valves.Centre.tandem) "Tandem centre at rest: pump unloaded";
    Volumes.Volume tA(V = 1e-5, p_start = 30e5) "Blocked volume at A";
    Volumes.Volume tB(V = 1e-5, p_start = 20e5) "Blocked volume at B";
  equation
    connect(half.y, closedCentre.command);
    connect(supply.port, closedCentre.port_P);
    connect(closedCentre.port_T, tank.port);
    connect(closedCentre.port_A, vA.port);
    connect(vA.port, loadA.port_a);
    connect(loadA.port_b, tank.port);
    connect(closedCentre.port_B, vB.port);
    connect(supply.port, loadB.port_a);
    connect(loadB.port_b, vB.port);
    connect(rest.y, openCentre.command);
    connect(supply.port, openCentre.port_P);
    connect(openCentre.port_T, tank.port);
    connect(openCentre.port_A, oA.port);
    connect(openCentre.port_B, oB.port);
    connect(rest.y, tandemCentre.command);
    connect(pump.port, vP.port);
    connect(vP.port, tandemCentre.port_P);
    connect(tandemCentre.port_T, tank.port);
    connect(tandemCentre.port_A, tA.port);
    connect(tandemCentre.port_B, tB.port);
    annotation(experiment(StartTime = 0, StopTime = 0.2, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>Closed centre at s = 0.5: 0.5 K sqrt(p_S - p_A) = G (p_A - p_T) and
G (p_S - p_B) = 0.5 K sqrt(p_B - p_T). Open centre at rest: A and B sit between equal
edges to P and T, p = (p_S + p_T)/2. Tandem centre at rest: the pump flow returns to the
tank, Q = K_c sqrt(p_P - p_T), while A and B stay blocked.</p>
</html>"));
  end DirectionalValveCircuits;

  model DirectionalValveLap "4/3 valve with an overlap inside and outside its dead band, and an underlapped one centred"
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
    Blocks.Constant small(k = 0.05) "Spool at 5 % stroke, inside the overlap";
    Blocks.Constant half(k = 0.5) "Half stroke";
    Blocks.Constant rest(k = 0) "Spool centred";
    Valves.DirectionalValve43 inside(lap = 0.1) "Overlap 10 % at s = 0.05";
    Volumes.Volume iA(V = 1e-5, p_start = 50e5) "Volume at A";
    Restrictions.LaminarOrifice iLoad(Q_N = 2 / 60000, dp_N = 50e5) "A -> tank";
    Valves.DirectionalValve43 outside(lap = 0.1) "Overlap 10 % at s = 0.5";
    Volumes.Volume oA(V = 1e-5, p_start = 1e5) "Volume at A";
    Restrictions.LaminarOrifice oLoad(Q_N = 2 / 60000, dp_N = 50e5) "A -> tank";
    Valves.DirectionalValve43 underlapped(lap = -0.05) "Underlap 5 % centred";
    Volumes.Volume uA(V = 1e-5, p_start = 1e5) "Blocked volume at A";
    Volumes.Volume uB(V = 1e-5, p_start = 1e5) "Blocked volume at B";
  equation
    connect(small.y, inside.command);
    connect(supply.port, inside.port_P);
    connect(inside.port_T, tank.port);
    connect(inside.port_A, iA.port);
    connect(iA.port, iLoad.port_a);
    connect(iLoad.port_b, tank.port);
    connect(half.y, outside.command);
    connect(supply.port, outside.port_P);
    connect(outside.port_T, tank.port);
    connect(outside.port_A, oA.port);
    connect(oA.port, oLoad.port_a);
    connect(oLoad.port_b, tank.port);
    connect(rest.y, underlapped.command);
    connect(supply.port, underlapped.port_P);
    connect(underlapped.port_T, tank.port);
    connect(underlapped.port_A, uA.port);
    connect(underlapped.port_B, uB.port);
    annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>Overlap 0.1: at s = 0.05 no edge opens, so volume A drains through its load to the tank
pressure (time constant V/(G E) = 21 ms from 50 bar); at s = 0.5 P -> A opens by
(0.5 - 0.1)/0.9 = 0.444, and p_A settles where 0.444 K sqrt(p_S - p_A) = G (p_A - p_T).
Underlap 0.05, centred: all edges open by 0.05/1.05, so the blocked volumes settle at
(p_S + p_T)/2 and the valve passes 2 (0.05/1.05) K sqrt((p_S - p_T)/2) from P to T
(the centre flow of an underlapped spool).</p>
</html>"));
  end DirectionalValveLap;

  model PressureAndFlowControl "Reducing valve feeding a laminar load; flow control valve against a rising pressure"
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Valves.PressureReducingValve reducer(p_set = 50e5, dp_band = 2e5) "Reduces to 50 bar";
    Volumes.Volume reduced(V = 1e-5, p_start = 1e5) "Reduced-pressure line";
    Restrictions.LaminarOrifice consumer(Q_N = 5 / 60000, dp_N = 50e5) "Consumer 5 l/min at 50 bar";
    Sources.Tank tank(p = 1e5) "Tank";
    Blocks.Ramp back(offset = 1e5, height = 98e5, duration = 1) "Back pressure 1 .. 99 bar";
    Sources.PressureSignal load "Ramped back pressure";
    Valves.FlowControlValve flowControl(Q_set = 2 / 60000, dp_min = 5e5) "2 l/min above 5 bar";
  equation
    connect(supply.port, reducer.port_a);
    connect(reducer.port_b, reduced.port);
    connect(reduced.port, consumer.port_a);
    connect(consumer.port_b, tank.port);
    connect(back.y, load.p_in);
    connect(supply.port, flowControl.port_a);
    connect(flowControl.port_b, load.port);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>Reducer steady state: a(p) K sqrt(p_S - p) = G (p - p_T), a the smoothstep of
(p_set - p)/dp_band. Flow control: q = Q_set while p_S - p_load &gt; dp_min, then
Q_set sqrt(dp/dp_min).</p>
</html>"));
  end PressureAndFlowControl;

  model LineCompliance "Closed-end segmented line charged from a pressure source: the oil it takes"
    Sources.PressureSource supply(p = 50e5) "50 bar";
    Sensors.FlowSensor flowMeter "Flow into the line";
    Blocks.Integrator volumeIn(k = 1) "Oil volume taken in";
    Lines.SegmentedLine line(n = 6, l = 1.15, d = 3e-3, p_start = 1e5) "HBC pipe as 6 segments";
    Volumes.Volume endVolume(V = 1e-6, p_start = 1e5) "Dead volume of the closed end, 1 cm3";
  equation
    connect(line.port_b, endVolume.port);
    connect(supply.port, flowMeter.port_a);
    connect(flowMeter.port_b, line.port_a);
    connect(flowMeter.q_out, volumeIn.u);
    annotation(experiment(StartTime = 0, StopTime = 0.5, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>Port b is closed by a dead volume of 1 cm3 (an inertive end cannot be left open: its flow
would be a state fixed at zero). The line rings and its laminar friction damps the waves;
finally every node is at 50 bar and the line and the end volume have taken the oil
(A l + V_end) (p_S - p_0)/E.</p>
</html>"));
  end LineCompliance;

  model ControllerSteps "PID step response with the derivative kick, and a table source"
    Blocks.Step step(height = 1, startTime = 0.1) "Unit step at 0.1 s";
    Blocks.PID pid(k = 2, T_i = 0.5, T_d = 0.02, N = 5, yMax = 100) "PID, limits out of reach";
    Blocks.TimeTable table(n = 4, table = [0, 0; 1, 2; 2, 2; 3, -1]) "Ramp, hold, ramp down";
  equation
    connect(step.y, pid.u);
    annotation(experiment(StartTime = 0, StopTime = 4, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>PID: y = k (1 + (t - t0)/T_i + N exp(-(t - t0) N/T_d)) after the step at t0. Table: the
straight lines through its rows.</p>
</html>"));
  end ControllerSteps;

  model CheckValvePlateStep "Check valve plate opened by a pressure step between two sources"
    Blocks.Step pressure(offset = 1e5, height = 49e5, startTime = 1e-3) "1 bar, 50 bar from 1 ms on";
    Sources.PressureSignal source "Stepped inlet pressure";
    Valves.CheckValvePlate check "Plate check valve 20 l/min at 5 bar, 1 kHz, D = 0.7";
    Sources.Tank tank(p = 1e5) "Outlet 1 bar";
  equation
    connect(pressure.y, source.p_in);
    connect(source.port, check.port_a);
    connect(check.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 5e-3, Interval = 1e-6, Tolerance = 1e-9), Documentation(info = "<html>
<p>After the step the static opening is 1 and the plate follows the PT2 step response
x = 1 - exp(-D w t)(cos(w_d t) + D/sqrt(1 - D^2) sin(w_d t)) until it reaches the stroke
limiter, which then holds it at 1.</p>
</html>"));
  end CheckValvePlateStep;

  model ProportionalDrive "The HPD rig without stick-slip: P position control of the dead load through the 3/3 valve"
    parameter Units.Pressure p_S = 100e5 "Supply pressure (paper)";
    parameter Units.Pressure p_T = 8e5 "Tank pressure (paper)";
    parameter Real K_P(unit = "1/m") = 20 "Position gain: spool stroke per metre of error (not the tuned rig gain)";
    parameter Units.Pressure p_hold = (p_S * cylinder.A_2 + load.m * 9.81) / cylinder.A_1 "Holding pressure (63.4 bar)";
    Sources.PressureSource supply(p = p_S) "Supply";
    Sources.Tank tank(p = p_T) "Tank line";
    Valves.ProportionalValve33 valve "HPD valve: 10 l/min at 5 bar per edge, 30 Hz spool, 0.2 l/min leakage";
    Volumes.Volume hose(V = 50e-6, fixPressure = false) "Hose and port volume V_h = 50 cm3 (assumed)";
    Cylinders.CylinderRigidAnnulus cylinder(p_A_start = p_hold, V_0A = 1e-6) "Cylinder of the rigs, annulus on the supply";
    Mechanics.Mass load(m = 20, g = 9.81, s_start = 0.1) "Dead load at mid-stroke";
    Mechanics.StribeckFriction friction "Smooth friction of paper eq. (3) (no stick-slip)";
    Mechanics.Fixed ground "Housing";
    Sensors.PositionSensor position "Piston position";
    Blocks.Step reference(offset = 0.1, height = 0.01, startTime = 0.1) "x_ref: 0.1 m, + 10 mm at 0.1 s";
    Blocks.Feedback error "x_ref - x";
    Blocks.P controller(k = K_P, yMax = 1) "Spool command clamp(K_P (x_ref - x), -1, 1)";
    Sensors.EnergyMeter energy "Energy taken from the supply by the valve";
  equation
    connect(supply.port, energy.port_a);
    connect(energy.port_b, valve.port_P);
    connect(valve.port_T, tank.port);
    connect(valve.port_A, hose.port);
    connect(hose.port, cylinder.port_A);
    connect(cylinder.port_B, supply.port);
    connect(cylinder.flange, load.flange_a);
    connect(load.flange_b, friction.flange_b);
    connect(friction.flange_a, ground.flange);
    connect(position.flange, load.flange_a);
    connect(reference.y, error.u1);
    connect(position.s, error.u2);
    connect(error.y, controller.u);
    connect(controller.y, valve.command);
    annotation(experiment(StartTime = 0, StopTime = 3, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>The hydraulic proportional drive of shared/rigs.md with the smooth part of the friction
(so a load at rest feels no friction force). At rest the spool must stay slightly open,
y_ss K sqrt(p_S - p_A) + G (p_S - p_A) = G (p_A - p_T) with p_A = p_hold, to make up for
the leakage of the A -> T edge; the P controller needs the position error y_ss/K_P for it.
The valve then takes G (p_hold - p_T) from the supply.</p>
</html>"));
  end ProportionalDrive;

  model CircuitOil "One oil record for the whole circuit, passed to the components"
    parameter Fluids.Oil oil(E = 1.0e9, rho = 850) "Circuit oil: a softer, lighter oil than the default";
    Sources.FlowSource pump(q = 1e-6) "0.06 l/min";
    Volumes.Volume volume(V = 1e-5, p_start = 1e5, oil = oil) "10 cm3 of the circuit oil";
    Sources.PressureSource supply(p = 20e5) "20 bar";
    Lines.InertancePipe pipe(oil = oil) "HBC pipe with the circuit oil";
    Sources.Tank tank(p = 1e5) "Tank";
  equation
    connect(pump.port, volume.port);
    connect(supply.port, pipe.port_a);
    connect(pipe.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 0.01, Interval = 1e-4, Tolerance = 1e-9), Documentation(info = "<html>
<p>Declare one <code>Fluids.Oil</code> at the top and bind it, <code>oil = oil</code>, in every
component. Here p = p_0 + E q t / V with E = 1.0e9 Pa, and the pipe inertance is
rho l / A with rho = 850 kg/m3.</p>
</html>"));
  end CircuitOil;

  model SignalBlocks "Sine through gain, add, dead zone and integrator; a variable pump and a flow signal"
    Blocks.Sine sine(amplitude = 1, f = 2, phase = 0.5, offset = 0.2) "Sine 2 Hz";
    Blocks.Constant one(k = 1) "Constant 1";
    Blocks.Gain gain(k = 3) "Gain 3";
    Blocks.Add add(k1 = 2, k2 = -1) "2 sine - 1";
    Blocks.DeadZone deadZone(uMax = 0.5) "Dead zone +-0.5";
    Blocks.Integrator integrator(k = 2) "Integral of 2 sine";
    Blocks.Ramp displacement(offset = 0, height = 1, duration = 1) "Displacement fraction 0 .. 1";
    Mechanics.ConstantSpeed drive(w = 100) "100 rad/s";
    PumpsMotors.VariablePump pump(D_max = 2e-6, eta_v = 0.9, eta_hm = 0.8) "Variable pump";
    Sources.Tank tank(p = 1e5) "Suction";
    Sources.PressureSource load(p = 51e5) "Delivery 51 bar";
    Sources.FlowSignal injector "Flow from the gain output, in 1e-6 m3/s";
    Blocks.Gain scale(k = 1e-6) "Scale to m3/s";
    Volumes.Volume volume(V = 1e-5, p_start = 1e5) "Fed by the flow signal";
  equation
    connect(sine.y, gain.u);
    connect(sine.y, add.u1);
    connect(one.y, add.u2);
    connect(sine.y, deadZone.u);
    connect(sine.y, integrator.u);
    connect(displacement.y, pump.epsilon);
    connect(drive.flange, pump.flange);
    connect(tank.port, pump.port_S);
    connect(pump.port_P, load.port);
    connect(one.y, scale.u);
    connect(scale.y, injector.q_in);
    connect(injector.port, volume.port);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-10), Documentation(info = "<html>
<p>Every output is a closed-form function of time: u = 0.2 + sin(4 pi t + 0.5), 3 u,
2 u - 1, the dead zone of u, 2 integral of u; the pump delivers 0.9 e D_max w with e = t;
the volume rises at E 1e-6 / V.</p>
</html>"));
  end SignalBlocks;

  model CushionedRetraction "Cylinder retracting into its cushion under the supply pressure on the annulus"
    Sources.PressureSource supply(p = 100e5) "Supply on the annulus";
    Sources.Tank tank(p = 1e5) "Piston chamber to the tank";
    Cylinders.CushionedCylinder cylinder(p_A_start = 1e5, p_B_start = 100e5, l_c = 0.02) "Cushioned cylinder";
    Mechanics.Mass load(m = 2, g = 0, s_start = 0.06) "Light horizontal load";
    Mechanics.Damper friction(d = 500) "Viscous friction";
    Mechanics.Fixed ground "Housing";
  equation
    connect(supply.port, cylinder.port_B);
    connect(cylinder.port_A, tank.port);
    connect(cylinder.flange, load.flange_a);
    connect(load.flange_b, friction.flange_b);
    connect(friction.flange_a, ground.flange);
    annotation(experiment(StartTime = 0, StopTime = 2, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>Quasi-statically, with the chamber A outflow A_1 |v| = K_A(x) sqrt(p_A - p_T), the inflow
A_2 |v| = K_o sqrt(p_S - p_B) and the force balance p_B A_2 - p_A A_1 = d |v|, the
piston retracts fast outside the cushion and slowly at its end, where K_A = K_c.</p>
</html>"));
  end CushionedRetraction;

  model CylinderSteadyStart "Differential cylinder whose chambers start at steady state"
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
    Restrictions.TurbulentOrifice meterIn(Q_N = 2 / 60000, dp_N = 5e5) "P -> A";
    Restrictions.TurbulentOrifice meterOut(Q_N = 2 / 60000, dp_N = 5e5) "B -> T";
    Cylinders.DifferentialCylinder cylinder(steadyState_A = true, steadyState_B = true) "Chambers start with der(p) = 0";
    Mechanics.Mass load(m = 20, g = 0, s_start = 0.05) "Horizontal load at rest";
  equation
    connect(supply.port, meterIn.port_a);
    connect(meterIn.port_b, cylinder.port_A);
    connect(cylinder.port_B, meterOut.port_a);
    connect(meterOut.port_b, tank.port);
    connect(cylinder.flange, load.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 0.01, Interval = 1e-5, Tolerance = 1e-9), Documentation(info = "<html>
<p>With the load at rest, der(p) = 0 in both chambers means no flow through the throttles:
the chambers start at p_A = p_S and p_B = p_T, and the load starts to accelerate at
(p_S A_1 - p_T A_2)/m.</p>
</html>"));
  end CylinderSteadyStart;

  model PWMCommands "PWM generators in the signed and the complementary mode, driven by a ramp of the duty ratio"
    Blocks.Ramp ramp(offset = -0.95, height = 2, duration = 0.2) "Duty ratio -0.95 .. 1.05 over 20 periods";
    Blocks.PWM signed(f_S = 100) "Signed mode, 100 Hz";
    Blocks.PWM complementary(f_S = 100, complementary = true) "Complementary mode, 100 Hz";
    Blocks.Constant zero(k = 0) "Duty ratio 0";
    Blocks.PWM rest(f_S = 100) "Signed mode at kappa = 0: both valves closed";
    Blocks.Constant one(k = 1) "Duty ratio 1";
    Blocks.Constant minusOne(k = -1) "Duty ratio -1";
    Blocks.PWM fullP(f_S = 100) "Signed mode at kappa = 1: P open all the time";
    Blocks.PWM fullT(f_S = 100) "Signed mode at kappa = -1: T open all the time";
    Blocks.PWM fullCompl(f_S = 100, complementary = true) "Complementary mode at kappa = 1: P open all the time";
    Blocks.Integrator onP_signed "Time the signed P command is on";
    Blocks.Integrator onT_signed "Time the signed T command is on";
    Blocks.Integrator onP_compl "Time the complementary P command is on";
    Blocks.Integrator onT_compl "Time the complementary T command is on";
  equation
    connect(ramp.y, signed.kappa);
    connect(ramp.y, complementary.kappa);
    connect(zero.y, rest.kappa);
    connect(one.y, fullP.kappa);
    connect(minusOne.y, fullT.kappa);
    connect(one.y, fullCompl.kappa);
    connect(signed.yP, onP_signed.u);
    connect(signed.yT, onT_signed.u);
    connect(complementary.yP, onP_compl.u);
    connect(complementary.yT, onT_compl.u);
    annotation(experiment(StartTime = 0, StopTime = 0.2, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>The ramp gives kappa_k = -0.95 + 0.1 k at the start of period k = 0 .. 19 (T = 10 ms).
Signed mode: T open for |kappa_k| T in the periods with kappa_k &lt; 0, P open for kappa_k T
in the others. Complementary mode (kappa clamped to [0, 1]): P open for kappa_k T, T for the
rest of each period. The integrators give the time each command is on: per period the duty
ratio times T. At kappa = 0 the signed mode closes both valves; at kappa = +-1 one valve
stays open the whole run.</p>
</html>"));
  end PWMCommands;

  model PWMValve "PWM-driven switching valve filling a volume drained through a laminar orifice"
    Blocks.Constant duty(k = 0.3) "Duty ratio 0.3";
    Blocks.PWM pwm(f_S = 100) "Signed mode, 100 Hz";
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Valves.SwitchingValve valve "HBC switching valve: 10 l/min at 5 bar, 1 ms, 50 % overlap";
    Volumes.Volume volume(V = 1e-4, p_start = 1e5) "Volume 0.1 l";
    Restrictions.LaminarOrifice load(Q_N = 5 / 60000, dp_N = 50e5) "Laminar load 5 l/min at 50 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
  equation
    connect(duty.y, pwm.kappa);
    connect(pwm.yP, valve.command);
    connect(supply.port, valve.port_a);
    connect(valve.port_b, volume.port);
    connect(volume.port, load.port_a);
    connect(load.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 0.05, Interval = 1e-5, Tolerance = 1e-8), Documentation(info = "<html>
<p>In each period the command is on for kappa T = 3 ms: the stroke ramps up over t_sw = 1 ms
and back down 3 ms later; the valve meters only above the 50 % overlap, from 0.5 ms to
3.5 ms into the period. While it is closed the volume discharges through the load,
p - p_T = (p_1 - p_T) exp(-G E (t - t_1)/V).</p>
</html>"));
  end PWMValve;

  model StickSlipSine "Masses with stick-slip friction under sinusoidal forces of 0.9 and 1.1 times the stiction force"
    parameter Units.Force r_H = 400 "Stiction force of both masses (paper)";
    parameter Units.Frequency f = 1 "Frequency of the forces";
    Blocks.Sine below(amplitude = 0.9 * r_H, f = f) "0.9 r_H: never breaks away";
    Blocks.Sine above(amplitude = 1.1 * r_H, f = f) "1.1 r_H: breaks away twice per period";
    Mechanics.Force pushBelow "Force on the first mass";
    Mechanics.Force pushAbove "Force on the second mass";
    Mechanics.MassWithStickSlip held(r_H = r_H) "Paper friction, load below the stiction force";
    Mechanics.MassWithStickSlip slides(r_H = r_H) "Paper friction, load above the stiction force";
  equation
    connect(below.y, pushBelow.f);
    connect(above.y, pushAbove.f);
    connect(pushBelow.flange, held.flange_b);
    connect(pushAbove.flange, slides.flange_b);
    annotation(experiment(StartTime = 0, StopTime = 2, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>Two 20 kg masses with the paper's friction (d_v = 200 N s/m, d_c = 100 N, r_H = 400 N,
v_0 = 0.01 m/s), starting stuck, under F = A sin(2 pi f t). With A = 0.9 r_H the first never
moves (x = 0 exactly, the friction equals the load). With A = 1.1 r_H the second breaks
away where A sin(2 pi f t) = r_H, at t_b = asin(1/1.1)/(2 pi f), slips, sticks again when
its velocity returns to zero, and slips back half a period later. With r_H = d_c and
d_v = 0 (set them) the slip is under a constant force and has a closed form.</p>
</html>"));
  end StickSlipSine;

  model StickSlipReversal "Masses sliding backwards against constant forces above and below the stiction force"
    Mechanics.ConstantForce strong(f = 500) "500 N, above the stiction force";
    Mechanics.MassWithStickSlip reverses(v_start = -0.5, d_v = 0, d_c = 400, r_H = 400) "Coulomb friction 400 N, starts at -0.5 m/s";
    Mechanics.ConstantForce weak(f = 300) "300 N, below the stiction force";
    Mechanics.MassWithStickSlip stops(v_start = -0.5, d_v = 0, d_c = 400, r_H = 400) "Coulomb friction 400 N, starts at -0.5 m/s";
  equation
    connect(strong.flange, reverses.flange_b);
    connect(weak.flange, stops.flange_b);
    annotation(experiment(StartTime = 0, StopTime = 0.05, Interval = 1e-4, Tolerance = 1e-8), Documentation(info = "<html>
<p>20 kg sliding at -0.5 m/s against a constant force F and Coulomb friction of 400 N that
acts in +s while it slides backwards: m v' = F + 400 until v = 0 at t_0 = 0.5 m/(F + 400).
With F = 500 N above the stiction force the mass sticks and breaks away forward at the same
instant, m v' = F - 400 afterwards; with F = 300 N it stays stuck.</p>
</html>"));
  end StickSlipReversal;

  model CylinderBreakaway "The paper's cylinder and dead load with stick-slip friction: the chamber pressure builds up until the load breaks away"
    Sources.PressureSource supply(p = 100e5) "Supply 100 bar";
    Restrictions.TurbulentOrifice throttle(Q_N = 2 / 60000, dp_N = 5e5) "Metering throttle 2 l/min at 5 bar";
    Cylinders.CylinderRigidAnnulus cylinder(p_A_start = (100e5 * 3.141592653589793 / 4 * (0.032 ^ 2 - 0.020 ^ 2) + 20 * 9.81) / (3.141592653589793 / 4 * 0.032 ^ 2), V_0A = 1e-6) "Cylinder, annulus on the supply, chamber A at the holding pressure";
    Mechanics.MassWithStickSlip load(m = 20, g = 9.81, s_start = 0.1) "Dead load with the paper's friction, stuck at mid-stroke";
  equation
    connect(supply.port, throttle.port_a);
    connect(throttle.port_b, cylinder.port_A);
    connect(cylinder.port_B, supply.port);
    connect(cylinder.flange, load.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 0.3, Interval = 1e-5, Tolerance = 1e-8), Documentation(info = "<html>
<p>The load starts stuck at x = 0.1 m with p_A at the holding pressure (p_S A_2 + m g)/A_1,
so the friction holds nothing. While it is stuck the chamber volume V = V_0A + A_1 x is
constant and (V/E) dp_A/dt = K sqrt(p_S - p_A): sqrt(p_S - p_A) falls linearly at E K/(2 V).
The load breaks away when p_A A_1 - p_S A_2 - m g reaches r_H = 400 N and is then lifted,
settling at the velocity where A_1 v = K sqrt(p_S - p_A) and
p_A A_1 = p_S A_2 + m g + F_F(v).</p>
</html>"));
  end CylinderBreakaway;

  model WaterHammer "Valve closing fast at the end of transmission lines fed by a stiff supply: Joukowsky surge and its return"
    Sources.PressureSource supply(p = 50e5) "Supply 50 bar";
    Lines.TLMLine lossless(friction = false) "HBC pipe, lossless";
    Lines.TLMLine lossy "HBC pipe with laminar friction";
    Blocks.Step closing(offset = 1, height = -1, startTime = 2e-3) "Valve closes at once at t = 2 ms";
    Restrictions.VariableOrifice valve(Q_N = 0.75 / 60000, dp_N = 49e5) "0.75 l/min at 49 bar";
    Restrictions.VariableOrifice valve2(Q_N = 0.75 / 60000, dp_N = 49e5) "0.75 l/min at 49 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
    Volumes.Volume left(V = 1e-5, p_start = 60e5) "10 cm3 at 60 bar";
    Lines.TLMLine atRest "HBC pipe between two volumes at equal pressure";
    Volumes.Volume right(V = 1e-5, p_start = 60e5) "10 cm3 at 60 bar";
  equation
    connect(supply.port, lossless.port_a);
    connect(lossless.port_b, valve.port_a);
    connect(valve.port_b, tank.port);
    connect(supply.port, lossy.port_a);
    connect(lossy.port_b, valve2.port_a);
    connect(valve2.port_b, tank.port);
    connect(closing.y, valve.opening);
    connect(closing.y, valve2.opening);
    connect(left.port, atRest.port_a);
    connect(atRest.port_b, right.port);
    annotation(experiment(StartTime = 0, StopTime = 0.01, Interval = 1e-5, Tolerance = 1e-8), Documentation(info = "<html>
<p>The lossless line starts with the valve flow q_0 = Q_N (the valve sees 49 bar). Closing
in 0.1 ms, much faster than 2T = 1.81 ms, it raises the valve pressure to
p_S + Z q_0 (Joukowsky, rho c v_0); the wave reaches the supply after T, is reflected with
the opposite sign and brings the valve pressure to p_S - Z q_0 at 2T after the closure:
a square wave of period 4T. The lossy line starts in steady flow with p_a - p_b = R q_0 and
its surge is (Z - R/2) q_0 above the supply. The third line joins two volumes at equal
pressure and stays at rest.</p>
</html>"));
  end WaterHammer;

  model CheckValveRipple "Check valve with hysteresis under a slowly varying pressure with a ripple around its cracking pressure"
    Blocks.Sine slow(amplitude = 1e5, f = 0.5, phase = -3.141592653589793 / 2, offset = 1e5 + 1e5) "Tank pressure plus cracking pressure +- 1 bar at 0.5 Hz, starting at its minimum";
    Blocks.Sine ripple(amplitude = 0.05e5, f = 200) "Ripple +- 0.05 bar at 200 Hz";
    Blocks.Add sum "Upstream pressure";
    Sources.PressureSignal source "Upstream pressure";
    Valves.CheckValveHysteresis check(p_crack = 1e5, dp_hyst = 0.2e5, Q_N = 1 / 60000, dp_N = 1e5) "Opens at 1 bar, closes at 0.8 bar";
    Sources.Tank tank(p = 1e5) "Tank 1 bar";
  equation
    connect(slow.y, sum.u1);
    connect(ripple.y, sum.u2);
    connect(sum.y, source.p_in);
    connect(source.port, check.port_a);
    connect(check.port_b, tank.port);
    annotation(experiment(StartTime = 0, StopTime = 4, Interval = 1e-3, Tolerance = 1e-8), Documentation(info = "<html>
<p>dp = 1 bar - 1 bar cos(pi t) + 0.05 bar sin(2 pi 200 t). The ripple (0.1 bar peak to
peak) is smaller than the hysteresis (0.2 bar): the valve opens once and closes once per
period of 2 s, where dp first rises above 1 bar and first falls below 0.8 bar. With
dp_hyst = 0 it switches at every crossing of 1 bar by the ripple, a dozen times per
passage.</p>
</html>"));
  end CheckValveRipple;

  model TrajectorySources "A repeated trapezoid and a table trajectory with their integrals"
    Blocks.Trapezoid trapezoid(amplitude = 2, rising = 0.1, width = 0.2, falling = 0.1, period = 0.5, nperiod = 2, offset = 1, startTime = 0.1) "Two trapezoids of height 2 on an offset of 1";
    Blocks.Integrator area "Integral of the trapezoid output";
    Blocks.TableTrajectory path(n = 4, table = [0, 0; 0.2, 0.1; 0.5, 0.1; 0.7, 0], startTime = 0.1) "Out by 0.1 m in 0.2 s, hold, back in 0.2 s";
    Blocks.Integrator stroke "Integral of the trajectory's velocity: must equal its position";
  equation
    connect(trapezoid.y, area.u);
    connect(path.dy, stroke.u);
    annotation(experiment(StartTime = 0, StopTime = 1.5, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>The trapezoid rises from 1 to 3 over 0.1 s, holds for 0.2 s and falls over 0.1 s,
starting at 0.1 s and 0.6 s; from 1.1 s on it stays at 1. Its integral at t is t plus
2 (0.2 + 0.1) = 0.6 per finished trapezoid. The table trajectory's velocity is 0.5 m/s
from 0.1 s to 0.3 s, 0 until 0.6 s and -0.5 m/s until 0.8 s; its integral equals the
position.</p>
</html>"));
  end TrajectorySources;

  model SampledControl "Sampled P control of an integrator and a sampled PI controller into its limit"
    Blocks.Constant reference(k = 1) "Reference r = 1";
    Blocks.Feedback error "r - x";
    Blocks.SampledP slow(k = 20, T_s = 0.01, yMax = 100) "k T_s = 0.2: monotonic";
    Blocks.Integrator plant "dx/dt = command of the slow loop";
    Blocks.Feedback error2 "r - x2";
    Blocks.SampledP fast(k = 150, T_s = 0.01, yMax = 1000) "k T_s = 1.5: alternating, decaying";
    Blocks.Integrator plant2 "dx2/dt = command of the fast loop";
    Blocks.Step e(height = -0.2, offset = 0.1, startTime = 0.605) "Constant error 0.1, -0.1 from 0.605 s";
    Blocks.SampledPI pi(k = 2, T_i = 0.1, T_s = 0.01, yMax = 1) "PI into its upper limit and out of it";
  equation
    connect(reference.y, error.u1);
    connect(plant.y, error.u2);
    connect(error.y, slow.u);
    connect(slow.y, plant.u);
    connect(reference.y, error2.u1);
    connect(plant2.y, error2.u2);
    connect(error2.y, fast.u);
    connect(fast.y, plant2.u);
    connect(e.y, pi.u);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>An integrator under sampled P control moves linearly between the samples and follows
x_j = 1 - (1 - k T_s)^j at t_j = j T_s: (0.8)^j for the slow loop, (-0.5)^j for the fast
one. The sampled PI controller sees e = 0.1: y_j = 0.2 (1 + 0.1 j) up to the limit 1 at
j = 40; after the error turns to -0.1 its output leaves the limit at the next sample, since
the back-calculation kept the integrator from winding up.</p>
</html>"));
  end SampledControl;

  model PositionDrive "Base excitation: a position source moves a spring that carries a mass"
    Blocks.Sine motion(amplitude = 0.01, f = 2) "s_ref = 10 mm sin(4 pi t)";
    Mechanics.Position source "Prescribed position of the spring's end";
    Mechanics.Spring spring(c = 1e4) "Spring 1e4 N/m";
    Mechanics.Mass mass(m = 10) "Mass 10 kg, at rest at 0";
  equation
    connect(motion.y, source.s_ref);
    connect(source.flange, spring.flange_a);
    connect(spring.flange_b, mass.flange_a);
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-9), Documentation(info = "<html>
<p>m x'' + c x = c A sin(w t) from rest: x = A c/(c - m w^2) (sin(w t) - (w/w_0) sin(w_0 t)),
w_0 = sqrt(c/m) = 31.6 rad/s, w = 4 pi rad/s. The source delivers the spring force.</p>
</html>"));
  end PositionDrive;

  annotation(Documentation(info = "<html>
<p>Each example is simulated by <code>tests/hydro_library/</code> and compared with its
analytic solution given in its documentation.</p>
</html>"));
end Examples;
