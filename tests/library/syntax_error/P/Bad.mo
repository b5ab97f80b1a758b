within P;
model Bad
  Real x
equation
  x = 1;
end Bad;
