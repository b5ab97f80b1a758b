// expect: a `)` is missing: the `(` opened after `=` on line 5 is never closed
model UnbalancedParen
  Real x;
equation
  x = (1 + 2*(3 - 1);
end UnbalancedParen;
