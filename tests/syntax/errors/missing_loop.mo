// expect: `loop` is missing after the range of the `for` on line 5 (found `equation`)
model MissingLoop
  Real x[3];
equation
  for i in 1:3 equation
    x[i] = i;
  end for;
end MissingLoop;
