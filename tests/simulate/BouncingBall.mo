// A bouncing ball: when-clause with reinit and pre.
model BouncingBall
  parameter Real e = 0.8 "Coefficient of restitution";
  parameter Real g = 9.81;
  parameter Real h0 = 1;
  Real h(start = h0, fixed = true) "Height";
  Real v(start = 0, fixed = true) "Velocity";
  Integer bounces(start = 0);
equation
  der(h) = v;
  der(v) = -g;
  when h < 0 then
    reinit(v, -e * pre(v));
    bounces = pre(bounces) + 1;
  end when;
  annotation(experiment(StopTime = 2.5, Interval = 0.01));
end BouncingBall;
