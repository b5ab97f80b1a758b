// expect: the class `A` is closed with `end B;`: the name after `end` must be `A`
model A
  Real x;
equation
  x = 1;
end B;
