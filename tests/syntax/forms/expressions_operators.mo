// Covers: every operator: + - * / ^ and the element-wise .+ .- .* ./ .^; unary minus and plus
// and the element-wise unary .- at the start of an expression and of a relation operand;
// not/and/or; every relation < <= > >= == <>; precedence and associativity (-a^2,
// +a - b - c, a/b*c, 2*u + v/2); parenthesised operands `2*(-3)`, `a^(-2)`, `-(-b)`;
// if-expressions with elseif, parenthesised in a product; string concatenation with `+`.
model Operators "All operators"
  parameter Real a = 2;
  parameter Real b = 3;
  parameter Real c = 4;
  parameter Integer n = 3;
  Real x = -a^2 "minus binds weaker than ^";
  Real y = +a - b - c "left associative";
  Real z = a/b*c;
  Real w = 2*(-3) + a^(-2) - (-b);
  Real[3] u = {1, 2, 3};
  Real[3] v = {4, 5, 6};
  Real[3] e1 = u .+ v, e2 = u .- v, e3 = u .* v, e4 = u ./ v, e5 = u .^ 2;
  Real[3] e6 = .-u;
  Real[3] e7 = 2*u + v/2 - u*3;
  Real dot = u*v "scalar product";
  Boolean r1 = a < b, r2 = a <= b, r3 = a > b, r4 = a >= b, r5 = n == 3, r6 = n <> 3;
  Boolean l1 = not r1 and r2 or r3;
  Boolean l2 = not (r1 or r2) and (r3 or not r4);
  Boolean l3 = a < -b or -a > b;
  Real s = if a > b then a elseif a > c then c else -b "if-expression with elseif";
  Real t = (if r1 then 1 else 2)*3;
  String msg = "a = " + String(a) + ", b = " + String(b);
end Operators;
