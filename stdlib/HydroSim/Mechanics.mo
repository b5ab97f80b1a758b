within HydroSim;
package Mechanics "Translational and rotational mechanics: masses, springs, dampers, sources, smooth friction"
  model Mass "Sliding mass with gravity along -s"
    parameter Units.Mass m = 20 "Mass (paper: dead load 20 kg)";
    parameter Units.Acceleration g = 0 "Gravity acting in the -s direction (9.81 for a load lifted in +s, 0 for a horizontal axis)";
    parameter Units.Position s_start = 0 "Initial position";
    parameter Units.Velocity v_start = 0 "Initial velocity";
    Interfaces.Flange_a flange_a "Left flange";
    Interfaces.Flange_b flange_b "Right flange";
    Units.Position s(start = s_start, fixed = true) "Position of the mass";
    Units.Velocity v(start = v_start, fixed = true) "Velocity der(s)";
    Units.Acceleration a "Acceleration der(v)";
  equation
    flange_a.s = s;
    flange_b.s = s;
    v = der(s);
    a = der(v);
    m * a = flange_a.f + flange_b.f - m * g;
    annotation(Documentation(info = "<html>
<p>Newton's law m dv/dt = f_a + f_b - m g for a rigid body of zero length (both flanges at
s). Gravity g acts towards -s; with g = 9.81 and s pointing up the mass is a dead load to be
lifted. Starts at s_start, v_start.</p>
</html>"));
  end Mass;

  model Fixed "Flange fixed in the housing"
    parameter Units.Position s0 = 0 "Position of the fixed point";
    Interfaces.Flange flange "Fixed flange";
  equation
    flange.s = s0;
    annotation(Documentation(info = "<html><p>flange.s = s0: the ground; it takes any force.</p></html>"));
  end Fixed;

  model Spring "Linear spring"
    extends Interfaces.PartialCompliant;
    parameter Units.TranslationalSpringConstant c = 1e4 "Stiffness";
    parameter Units.Position s_rel0 = 0 "Unstretched length";
  equation
    f = c * (s_rel - s_rel0);
    annotation(Documentation(info = "<html><p>f = c (s_rel - s_rel0), tension positive.</p></html>"));
  end Spring;

  model Damper "Linear viscous damper"
    extends Interfaces.PartialCompliant;
    parameter Units.TranslationalDampingConstant d = 200 "Damping coefficient (paper: viscous friction 200 N s/m)";
  equation
    f = d * v_rel;
    annotation(Documentation(info = "<html><p>f = d v_rel.</p></html>"));
  end Damper;

  model SpringDamper "Linear spring and damper in parallel"
    extends Interfaces.PartialCompliant;
    parameter Units.TranslationalSpringConstant c = 1e4 "Stiffness";
    parameter Units.TranslationalDampingConstant d = 10 "Damping coefficient";
    parameter Units.Position s_rel0 = 0 "Unstretched length";
  equation
    f = c * (s_rel - s_rel0) + d * v_rel;
    annotation(Documentation(info = "<html><p>f = c (s_rel - s_rel0) + d v_rel.</p></html>"));
  end SpringDamper;

  model Force "Force given by a signal, acting on the flange in +s"
    Interfaces.RealInput f(unit = "N") "Force on the flange, positive in +s";
    Interfaces.Flange_b flange "Driven flange";
  equation
    flange.f = -f;
    annotation(Documentation(info = "<html><p>An ideal force source: flange.f = -f (the flange is pushed by f in +s).</p></html>"));
  end Force;

  model ConstantForce "Constant force acting on the flange in +s"
    parameter Units.Force f = 100 "Force on the flange, positive in +s";
    Interfaces.Flange_b flange "Driven flange";
  equation
    flange.f = -f;
    annotation(Documentation(info = "<html><p>flange.f = -f.</p></html>"));
  end ConstantForce;

  model StribeckFriction "Smooth viscous, Coulomb and Stribeck friction of paper eq. (3), without stiction"
    extends Interfaces.PartialCompliant;
    parameter Units.TranslationalDampingConstant d_v = 200 "Viscous friction coefficient (paper)";
    parameter Units.Force d_c = 100 "Coulomb friction force (paper)";
    parameter Units.Force r_H = 400 "Breakaway (stiction) force (paper)";
    parameter Units.Velocity v_0 = 0.01 "Stribeck velocity (assumed)";
    parameter Units.Velocity v_reg = 1e-4 "Velocity over which sign(v) is smoothed by tanh(v/v_reg)";
  equation
    f = d_v * v_rel + tanh(v_rel / v_reg) * (d_c + (r_H - d_c) * exp(-(v_rel / v_0) ^ 2));
    annotation(Documentation(info = "<html>
<p>Paper eq. (3), F_F = d_v v + sign(v)(d_c + (r_H - d_c) exp(-(v/v_0)^2)), with sign(v)
replaced by tanh(v/v_reg). Connect it between the moving body (flange_b) and the housing
(flange_a); v = v_rel. This is <em>not</em> stick-slip: near v = 0 it is a steep viscous
damper of slope about r_H/v_reg, so a load creeps instead of sticking. True stiction (a
change of the mechanical degree of freedom) needs events and comes with the event-capable
friction element. Valid for |v| well above v_reg.</p>
</html>"));
  end StribeckFriction;

  model Inertia "Rotating body"
    parameter Units.MomentOfInertia J = 1e-3 "Moment of inertia";
    parameter Units.AngularVelocity w_start = 0 "Initial angular velocity";
    Interfaces.RotFlange flange_a "Flange a";
    Interfaces.RotFlange flange_b "Flange b";
    Units.Angle phi(start = 0, fixed = true) "Rotation angle";
    Units.AngularVelocity w(start = w_start, fixed = true) "Angular velocity";
  equation
    flange_a.phi = phi;
    flange_b.phi = phi;
    w = der(phi);
    J * der(w) = flange_a.tau + flange_b.tau;
    annotation(Documentation(info = "<html><p>J dw/dt = tau_a + tau_b.</p></html>"));
  end Inertia;

  model SpeedSource "Angular velocity given by a signal"
    Interfaces.RealInput w_ref(unit = "rad/s") "Imposed angular velocity";
    Interfaces.RotFlange flange "Driven flange";
    Units.Angle phi(start = 0, fixed = true) "Rotation angle, the integral of w_ref";
  equation
    der(phi) = w_ref;
    flange.phi = phi;
    annotation(Documentation(info = "<html>
<p>Ideal speed source: the flange angle is the integral of w_ref, so the speed is imposed
without differentiating the input. It delivers whatever torque the load needs.</p>
</html>"));
  end SpeedSource;

  model ConstantSpeed "Constant angular velocity"
    parameter Units.AngularVelocity w = 157.07963267948966 "Angular velocity (default 1500 rev/min)";
    Interfaces.RotFlange flange "Driven flange";
    Units.Angle phi(start = 0, fixed = true) "Rotation angle";
  equation
    der(phi) = w;
    flange.phi = phi;
    annotation(Documentation(info = "<html><p>der(phi) = w, flange.phi = phi.</p></html>"));
  end ConstantSpeed;

  model Torque "Torque given by a signal, acting on the flange in +phi"
    Interfaces.RealInput tau(unit = "N.m") "Torque on the flange";
    Interfaces.RotFlange flange "Driven flange";
  equation
    flange.tau = -tau;
    annotation(Documentation(info = "<html><p>flange.tau = -tau.</p></html>"));
  end Torque;

  model FixedRot "Rotational flange fixed in the housing"
    parameter Units.Angle phi0 = 0 "Fixed angle";
    Interfaces.RotFlange flange "Fixed flange";
  equation
    flange.phi = phi0;
    annotation(Documentation(info = "<html><p>flange.phi = phi0.</p></html>"));
  end FixedRot;

  annotation(Documentation(info = "<html>
<p>One-dimensional mechanics with the sign rules of the Modelica Standard Library. The
stick-slip friction of the paper (events) is not here yet; <code>StribeckFriction</code> is
its smooth part.</p>
</html>"));
end Mechanics;
