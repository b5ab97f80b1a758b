model Runaway "an unstable growth that leaves the declared range at t = log(10)"
  Real x(start = 1, fixed = true, max = 10);
equation
  der(x) = x;
end Runaway;
