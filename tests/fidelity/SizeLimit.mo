// Every array that instantiation builds from model data goes through the size limit
// (E0430, 1,000,000 elements): declarations, fill/zeros/ones/identity/linspace, ranges,
// outer and matrix products, the equations of for-loops. The valid twin uses each small.
model Small "the same constructs, small: every value by hand"
  parameter Integer n = 4;
  Real x[3];
  Real y "1 + 2 + 3 + 4 = 10";
  Real z "sum of ones(4) = 4";
  Real w "trace of identity(3) = 3";
  Real v "linspace(0, 1, 5) sums to 2.5";
  Real q[2] "for-loop";
equation
  x = fill(2.0, 3);
  y = sum(1:n);
  z = sum(ones(n)) + sum(zeros(n));
  w = sum(identity(3) * {1, 1, 1});
  v = sum(linspace(0, 1, 5));
  for i in 1:2 loop
    q[i] = i * sum(outerProduct({1, 2}, {1, 1}));
  end for;
end Small;

model Fill "the issue's model: used to abort allocating 56 GB"
  Real x[1000000000];
equation
  x = fill(1.0, 1000000000);
end Fill;

model Constructors
  parameter Integer n = 1000000000;
  Real y;
  Real z;
  Real w;
  Real v;
  Real u;
  Real b = sum(fill(1.0, n)) "a binding";
  parameter Real p = sum(fill(1.0, n)) "a parameter binding, evaluated when compiling";
equation
  y = sum(1:n);
  z = sum(zeros(n));
  u = sum(ones(2, n));
  w = sum(identity(100000));
  v = sum(linspace(0, 1, n));
end Constructors;

model ForLoop "1,001,000 equations written by two nested ranges"
  Real y;
equation
  for i in 1:1000, j in 1:1001 loop
    y = i;
  end for;
end ForLoop;

model Products "a 100 x 100 by 100 x 101 product: 1,010,000 terms"
  Real a[100, 100];
  Real c[100, 101];
  Real b[100, 101];
  Real o;
equation
  b = a * c;
  o = sum(outerProduct(1:1001, 1:1000));
end Products;
