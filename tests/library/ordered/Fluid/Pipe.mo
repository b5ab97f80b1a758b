within Fluid;
model Pipe "Listed second"
  Real x;
equation
  x = 1;
end Pipe;
