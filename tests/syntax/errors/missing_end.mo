// expect: the file ends inside model `MissingEnd`: `end MissingEnd;` is missing
model MissingEnd
  Real x;
equation
  x = 1;
