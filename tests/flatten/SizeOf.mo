// `size` of a state array fixes another array's size when compiling.
model SizeOf
  Real x[3](each start = 1, each fixed = true);
  parameter Integer n = size(x, 1) + 1;
  Real y[n];
equation
  der(x) = -x;
  for i in 1:n loop
    y[i] = i;
  end for;
end SizeOf;
