// expect: `^` cannot be chained: `a^b^c` needs parentheses, `(a^b)^c` or `a^(b^c)`
model PowerChain
  Real a = 2, b = 3, c = 2;
  Real y = a^b^c;
end PowerChain;
