// expect: `1e` is not a number: the exponent after `e` has no digits
model BadNumber
  Real x = 1e;
end BadNumber;
