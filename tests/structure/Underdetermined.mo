// Balanced by count, but y appears in no equation that can determine it: x has two.
model Underdetermined
  Real x(start = 1, fixed = true);
  Real y;
  Real z;
equation
  der(x) = -x;
  z = 2 * x;
  z = x + 1 + 0 * y;
end Underdetermined;
