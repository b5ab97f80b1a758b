// expect: a sign cannot follow `*`: write `2*(-3)` instead of `2*-3`
model UnaryAfterMul
  Real x;
equation
  x = 2*-3;
end UnaryAfterMul;
