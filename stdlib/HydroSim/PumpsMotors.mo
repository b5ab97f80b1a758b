within HydroSim;
package PumpsMotors "Displacement pumps and motors with volumetric and hydro-mechanical efficiency"
  model FixedPump "Fixed displacement pump driven by a rotational flange"
    parameter Units.Displacement D = 1e-6 / (2 * 3.141592653589793) "Displacement per radian (default 1 cm3/rev)";
    parameter Units.Efficiency eta_v = 0.95 "Volumetric efficiency";
    parameter Units.Efficiency eta_hm = 0.9 "Hydro-mechanical efficiency";
    Interfaces.HydraulicPort port_S "Suction port";
    Interfaces.HydraulicPort port_P "Pressure port";
    Interfaces.RotFlange flange "Drive shaft";
    Units.AngularVelocity w "Shaft speed der(flange.phi)";
    Units.VolumeFlowRate q "Delivered flow eta_v D w";
    Units.Torque tau "Driving torque D (p_P - p_S)/eta_hm";
  equation
    w = der(flange.phi);
    q = eta_v * D * w;
    port_S.q = q;
    port_P.q = -q;
    tau = D * (port_P.p - port_S.p) / eta_hm;
    flange.tau = tau;
    annotation(Documentation(info = "<html>
<p>q = eta_v D w delivered from port_S to port_P; the shaft needs tau = D (p_P - p_S)/eta_hm.
The mechanical input power tau w exceeds the hydraulic power (p_P - p_S) q by the factor
1/(eta_v eta_hm). Constant efficiencies; valid in pumping operation (w &gt; 0,
p_P &gt; p_S). D in m3/rad: 1 cm3/rev = 1e-6/(2 pi) m3/rad.</p>
</html>"));
  end FixedPump;

  model VariablePump "Variable displacement pump: displacement fraction as a signal"
    parameter Units.Displacement D_max = 1e-6 / (2 * 3.141592653589793) "Maximum displacement per radian (default 1 cm3/rev)";
    parameter Units.Efficiency eta_v = 0.95 "Volumetric efficiency";
    parameter Units.Efficiency eta_hm = 0.9 "Hydro-mechanical efficiency";
    Interfaces.RealInput epsilon(unit = "1") "Displacement fraction (clamped to [0, 1])";
    Interfaces.HydraulicPort port_S "Suction port";
    Interfaces.HydraulicPort port_P "Pressure port";
    Interfaces.RotFlange flange "Drive shaft";
    Units.AngularVelocity w "Shaft speed";
    Units.VolumeFlowRate q "Delivered flow";
    Units.Torque tau "Driving torque";
    Units.PerUnit e "Displacement fraction used";
  equation
    e = noEvent(max(0, min(1, epsilon)));
    w = der(flange.phi);
    q = eta_v * e * D_max * w;
    port_S.q = q;
    port_P.q = -q;
    tau = e * D_max * (port_P.p - port_S.p) / eta_hm;
    flange.tau = tau;
    annotation(Documentation(info = "<html>
<p>As <code>FixedPump</code> with the displacement e D_max, e = clamp(epsilon, 0, 1):
q = eta_v e D_max w, tau = e D_max (p_P - p_S)/eta_hm.</p>
</html>"));
  end VariablePump;

  model FixedMotor "Fixed displacement motor driving a rotational flange"
    parameter Units.Displacement D = 1e-6 / (2 * 3.141592653589793) "Displacement per radian (default 1 cm3/rev)";
    parameter Units.Efficiency eta_v = 0.95 "Volumetric efficiency";
    parameter Units.Efficiency eta_hm = 0.9 "Hydro-mechanical efficiency";
    Interfaces.HydraulicPort port_A "Inlet (high pressure)";
    Interfaces.HydraulicPort port_B "Outlet";
    Interfaces.RotFlange flange "Output shaft";
    Units.AngularVelocity w "Shaft speed";
    Units.VolumeFlowRate q "Flow taken in, D w / eta_v";
    Units.Torque tau "Output torque eta_hm D (p_A - p_B)";
  equation
    w = der(flange.phi);
    q = D * w / eta_v;
    port_A.q = q;
    port_B.q = -q;
    tau = eta_hm * D * (port_A.p - port_B.p);
    flange.tau = -tau;
    annotation(Documentation(info = "<html>
<p>The motor takes q = D w / eta_v and delivers tau = eta_hm D (p_A - p_B) to its shaft.
Constant efficiencies; valid in motoring operation (w &gt; 0, p_A &gt; p_B).</p>
</html>"));
  end FixedMotor;

  model VariableMotor "Variable displacement motor: displacement fraction as a signal"
    parameter Units.Displacement D_max = 1e-6 / (2 * 3.141592653589793) "Maximum displacement per radian (default 1 cm3/rev)";
    parameter Units.Efficiency eta_v = 0.95 "Volumetric efficiency";
    parameter Units.Efficiency eta_hm = 0.9 "Hydro-mechanical efficiency";
    Interfaces.RealInput epsilon(unit = "1") "Displacement fraction (clamped to [0, 1])";
    Interfaces.HydraulicPort port_A "Inlet (high pressure)";
    Interfaces.HydraulicPort port_B "Outlet";
    Interfaces.RotFlange flange "Output shaft";
    Units.AngularVelocity w "Shaft speed";
    Units.VolumeFlowRate q "Flow taken in, e D_max w / eta_v";
    Units.Torque tau "Output torque eta_hm e D_max (p_A - p_B)";
    Units.PerUnit e "Displacement fraction used";
  equation
    e = noEvent(max(0, min(1, epsilon)));
    w = der(flange.phi);
    q = e * D_max * w / eta_v;
    port_A.q = q;
    port_B.q = -q;
    tau = eta_hm * e * D_max * (port_A.p - port_B.p);
    flange.tau = -tau;
    annotation(Documentation(info = "<html>
<p>As <code>FixedMotor</code> with the displacement e D_max, e = clamp(epsilon, 0, 1):
q = e D_max w / eta_v, tau = eta_hm e D_max (p_A - p_B). At e = 0 it takes no flow and gives
no torque. Valid in motoring operation (w &gt; 0, p_A &gt; p_B).</p>
</html>"));
  end VariableMotor;

  annotation(Documentation(info = "<html>
<p>Ideal displacement machines with constant volumetric and hydro-mechanical efficiency,
driven by (or driving) a rotational flange; drive them at a given speed with
<code>Mechanics.SpeedSource</code> or <code>Mechanics.ConstantSpeed</code>.</p>
</html>"));
end PumpsMotors;
