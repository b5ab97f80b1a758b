// A hose inertance straight onto an incompressible piston chamber: two differentiated
// variables tied by q = A1*v (index 2). Index reduction must give the dynamics of the
// hand-reduced model with the transformed mass m~ = m + L*A1^2 (paper Sec. 4.1):
// x(t) = (p A1/k)(1 - cos(w t)), w = sqrt(k/(m + L A1^2)).
model HoseOnPiston
  parameter Real p = 50e5 "Supply pressure, applied at t = 0";
  parameter Real d = 0.032 "Piston diameter";
  parameter Real A1 = 3.141592653589793 / 4 * d ^ 2 "Piston area";
  parameter Real k = 1e5 "Spring rate";
  parameter Real m = 20 "Moving mass";
  parameter Real L = 1.42e8 "Hose inertance rho*l/A";
  Real q(start = 0, fixed = true) "Flow in the hose";
  Real v(start = 0) "Piston velocity";
  Real x(start = 0, fixed = true) "Piston position";
  Real p2 "Chamber pressure";
equation
  L * der(q) = p - p2;
  m * der(v) = A1 * p2 - k * x;
  der(x) = v;
  q = A1 * v;
  annotation(experiment(StopTime = 1, Interval = 1e-3, Tolerance = 1e-8));
end HoseOnPiston;
