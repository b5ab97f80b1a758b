// A bouncing ball: a when-clause with reinit and pre, an initial equation.
model WhenClause
  parameter Real e = 0.8 "Coefficient of restitution";
  parameter Real g = 9.81;
  Real h(start = 1) "Height";
  Real v "Velocity";
  Integer bounces(start = 0);
initial equation
  v = 0;
equation
  der(h) = v;
  der(v) = -g;
  when h < 0 then
    reinit(v, -e * pre(v));
    bounces = pre(bounces) + 1;
  end when;
end WhenClause;
