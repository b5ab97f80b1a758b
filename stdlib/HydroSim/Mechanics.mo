within HydroSim;
package Mechanics "Translational and rotational mechanics: masses, springs, dampers, sources, smooth and stick-slip friction"
  model Mass "Sliding mass with gravity along -s, on an axis of any inclination"
    parameter Units.Mass m = 20 "Mass (paper: dead load 20 kg)";
    parameter Units.Acceleration g = 0 "Gravity acting in the -s direction (9.81 for a load lifted in +s, 0 for a horizontal axis)";
    parameter Units.Angle inclination = 1.5707963267948966 "Angle of the +s axis above the horizontal: gravity along the axis is g sin(inclination) (default 90 deg, vertical)";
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
    m * a = flange_a.f + flange_b.f - m * g * sin(inclination);
    annotation(Documentation(info = "<html>
<p>Newton's law m dv/dt = f_a + f_b - m g sin(inclination) for a rigid body of zero length
(both flanges at s). Gravity g acts towards -s along an axis inclined by
<code>inclination</code> above the horizontal: with g = 9.81 and the default 90 deg (s
pointing up) the mass is a dead load to be lifted; on a ramp of 30 deg the axis takes
g sin(30 deg) = g/2; a negative inclination points +s downhill. Starts at s_start,
v_start. Frictionless (add a friction element, or use <code>MassWithStickSlip</code>).</p>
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
change of the mechanical degree of freedom) needs events: use
<code>MassWithStickSlip</code>. Valid for |v| well above v_reg.</p>
</html>"));
  end StribeckFriction;

  model MassWithStickSlip "Sliding mass with the stick-slip friction of paper eq. (3): true stiction while stuck (events)"
    parameter Units.Mass m = 20 "Mass (paper: dead load 20 kg)";
    parameter Units.Acceleration g = 0 "Gravity acting in the -s direction (9.81 for a load lifted in +s, 0 for a horizontal axis)";
    parameter Units.Position s_start = 0 "Initial position";
    parameter Units.Velocity v_start = 0 "Initial velocity (0: starts stuck)";
    parameter Units.TranslationalDampingConstant d_v = 200 "Viscous friction coefficient (paper)";
    parameter Units.Force d_c = 100 "Coulomb friction force (paper)";
    parameter Units.Force r_H = 400 "Stiction (breakaway) force, r_H >= d_c (paper)";
    parameter Units.Velocity v_0 = 0.01 "Stribeck velocity (assumed)";
    parameter Boolean prescribedMotion = false "true when a position source drives the mass: the velocity is given, the friction follows it";
    Interfaces.Flange_a flange_a "Left flange";
    Interfaces.Flange_b flange_b "Right flange";
    Units.Position s(start = s_start, fixed = not prescribedMotion) "Position of the mass";
    Units.Velocity v(start = v_start, fixed = not prescribedMotion) "Velocity der(s)";
    Units.Acceleration a "Acceleration der(v)";
    Units.Force f_load "Driving force: f_a + f_b - m g, all forces on the mass except friction";
    Units.Force f_F "Friction force on the mass, acting in -s (the holding force f_load while stuck)";
    discrete Integer mode(start = if v_start > 0 then 1 else if v_start < 0 then -1 else 0, fixed = true) "0 stuck, +1 slipping forward, -1 slipping backward";
    Boolean stuck "true while the mass sticks (mode = 0)";
  equation
    assert(r_H >= d_c and d_c >= 0, "MassWithStickSlip: needs r_H >= d_c >= 0");
    assert(v_0 > 0, "MassWithStickSlip: the Stribeck velocity v_0 must be positive");
    flange_a.s = s;
    flange_b.s = s;
    v = der(s);
    a = der(v);
    f_load = flange_a.f + flange_b.f - m * g;
    f_F = if mode == 0 and not prescribedMotion then f_load else d_v * v + mode * (d_c + (r_H - d_c) * exp(-(v / v_0) ^ 2));
    m * a = f_load - f_F;
    stuck = mode == 0;
    if prescribedMotion then
      when initial() then
        mode = if v > 0 then 1 else if v < 0 then -1 else 0;
      elsewhen v > 0 then
        mode = 1;
      elsewhen v < 0 then
        mode = -1;
      end when;
    else
      when initial() then
        mode = if pre(mode) <> 0 then pre(mode) else if f_load > r_H then 1 else if f_load < -r_H then -1 else 0;
      elsewhen pre(mode) == 0 and f_load > r_H then
        mode = 1;
      elsewhen pre(mode) == 0 and f_load < -r_H then
        mode = -1;
      elsewhen pre(mode) == 1 and v < 0 then
        mode = 0;
        reinit(v, 0);
      elsewhen pre(mode) == -1 and v > 0 then
        mode = 0;
        reinit(v, 0);
      end when;
    end if;
    annotation(Documentation(info = "<html>
<p>Newton's law of a rigid body of zero length, m dv/dt = f_load - F_F with the driving
force f_load = f_a + f_b - m g (gravity towards -s, as <code>Mass</code>), and the friction
of paper eq. (3) as a change of the mechanical degree of freedom:</p>
<ul>
<li>slipping (mode = &plusmn;1, the sign of v): F_F = d_v v + mode (d_c + (r_H - d_c)
exp(-(v/v_0)^2)), the viscous, Coulomb and Stribeck terms;</li>
<li>stuck (mode = 0): F_F = f_load, so dv/dt = 0 and v stays exactly 0: the friction
balances the load;</li>
<li>breakaway: while stuck, when f_load rises above r_H (or falls below -r_H) the mass slips
in that direction; at v = 0 the Stribeck term gives F_F = r_H, so the motion starts
continuously;</li>
<li>re-stick: while slipping, when v crosses 0 the velocity is reset to 0 exactly
(<code>reinit</code>) and the mass sticks; if then |f_load| &gt; r_H it breaks away again at
the same instant, in the direction of the load (event iteration).</li>
<li>at the start (<code>when initial()</code>) a mass that starts at rest with
|f_load| &gt; r_H slips at once in the direction of the load; without this branch the
breakaway condition, already true at the start, would never become true and the mass would
stay stuck for good.</li>
</ul>
<p>The sign of the slip is the mode, not sign(v), so the law is smooth within a mode and the
zero crossing of v is the event that ends it. Why a mass with friction and not a separate
friction element between two flanges: while stuck the friction force is the constraint force
that keeps the acceleration at zero, and re-sticking resets the velocity state of the mass,
which a separate element cannot do. This is why the Modelica Standard Library has
MassWithStopAndFriction as well. Connect the driving components (cylinder, force, spring) to
either flange; the friction acts against the housing. Defaults: the paper's drive (20 kg,
d_v = 200 N s/m, d_c = 100 N, r_H = 400 N; v_0 = 0.01 m/s assumed). Valid for r_H &ge; d_c;
with r_H = d_c the slip law is constant Coulomb plus viscous friction. Starts stuck when
v_start = 0.</p>
<p>Driven by a prescribed motion (a <code>Position</code> source on a flange), set
<code>prescribedMotion = true</code>. The velocity is then the derivative of the prescribed
position (index reduction), not a state: it cannot be reset, and a stuck mode with the
acceleration held at zero would contradict the prescribed acceleration (the system would be
singular). So the mode is the direction of the prescribed velocity (events at its zero
crossings), the friction is the slip law of that velocity, F_F = d_v v + mode (d_c +
(r_H - d_c) exp(-(v/v_0)^2)), jumping from r_H to -r_H when the motion reverses, and the
source's force is the result: f = m (dv/dt + g) + F_F. The start values of s and v are then
not fixed (the source determines them). If the prescribed motion stops (v = 0 over an
interval), the friction keeps its value of the last direction of motion, &plusmn;r_H: how a
held rigid mass shares its load between source and friction is not determined by rigid-body
mechanics. With a prescribed force (a <code>Force</code> source) leave it false: stick and
slip are as above.</p>
</html>"));
  end MassWithStickSlip;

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

  model Position "Position given by a signal: the flange follows s_ref exactly"
    Interfaces.RealInput s_ref(unit = "m") "Imposed position of the flange";
    Interfaces.Flange_b flange "Driven flange";
  equation
    flange.s = s_ref;
    annotation(Documentation(info = "<html>
<p>An ideal position source: flange.s = s_ref for any force; it delivers whatever force the
load needs. Drive compliant elements with it (a spring, a spring-damper, a cylinder rod
through a spring): a base excitation. Connected straight to a <code>Mass</code>, the
prescribed position fixes the mass's position and its acceleration is the second derivative
of s_ref (a system of differential index 3, which index reduction differentiates twice): the
force is f = m (d&sup2;s_ref/dt&sup2; + g). The position and velocity of the mass are then
given by the source, so release their start values: <code>Mass mass(s(fixed = false),
v(fixed = false))</code> (otherwise E0510 names them as conditions too many). On a
<code>MassWithStickSlip</code> set <code>prescribedMotion = true</code>. s_ref must be
twice differentiable (a sine, not a step or a table).</p>
</html>"));
  end Position;

  annotation(Documentation(info = "<html>
<p>One-dimensional mechanics with the sign rules of the Modelica Standard Library. The
stick-slip friction of the paper is <code>MassWithStickSlip</code> (a mass with true stiction,
by events); <code>StribeckFriction</code> is its smooth part, a separate element without
stiction.</p>
</html>"));
end Mechanics;
