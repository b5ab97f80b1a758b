// Arrays: a parameter size, for-equations, slices, `end`, sum, element-wise modifiers.
model Arrays
  parameter Integer n = 3 "Number of segments";
  parameter Real L = 1.5 "Line length";
  parameter Real dx = L / n;
  Real p[n](each start = 1e5, each fixed = true) "Segment pressures";
  Real q[n + 1] "Flows between segments";
  Real w[2](start = {1, 2}) "Element-wise start values";
  Real total;
equation
  q[1] = 1e-4;
  q[end] = 0;
  for i in 2:n loop
    q[i] = (p[i - 1] - p[i]) * 1e-9 / dx;
  end for;
  for i in 1:n loop
    der(p[i]) = 1e9 * (q[i] - q[i + 1]);
  end for;
  der(w) = -w;
  total = sum(p);
end Arrays;
