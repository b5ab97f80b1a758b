// An enumeration type for a mode parameter, and its literals in an equation.
model E
  type Mode = enumeration(signed "kappa in [-1, 1]", complementary "V_P and V_T alternate");
  parameter Mode mode = Mode.complementary;
  Real x(start = 1, fixed = true);
equation
  der(x) = if mode == Mode.signed then -x else -2 * x;
end E;
