// User functions in simulated equations, evaluated exactly (not approximated): a valve
// characteristic with an algorithm section, and a recursive one. der(V) = q with
// q = a(t) * c, a(t) = a_max * t^2 on [0, 1]: V(t) = a_max c t^3 / 3. y = exp(-t) by its
// Taylor series in Horner form, computed by recursion.
model Functions
  function area "valve area from the opening, clamped to [0, 1], quadratic"
    input Real y "opening";
    input Real a_max "area at full opening, m2";
    output Real a "m2";
  protected
    Real s;
  algorithm
    s := max(0, min(1, y));
    a := a_max * s * s;
  end area;
  function taylorExp "1 + x/k (1 + x/(k+1) (1 + ...)) up to the n-th term"
    input Real x;
    input Real k;
    input Real n;
    output Real y;
  algorithm
    y := if k > n then 1 else 1 + x / k * taylorExp(x, k + 1, n);
  end taylorExp;
  parameter Real a_max = 1e-5;
  parameter Real c = 1e5 "flow per area, m/s";
  Real V(start = 0, fixed = true) "m3";
  Real q "m3/s";
  Real y;
equation
  q = area(time, a_max) * c;
  der(V) = q;
  y = taylorExp(-time, 1, 25);
  annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
end Functions;
