// Covers: number literals: integers (0, 1, 42), reals with a fraction (1.5), with a trailing
// dot (2.), with a leading dot (.5), with exponents (1e5, 1E5, 1.5E-3, 3e+2, 2.e3, .5e-2,
// 1.0e-3); literals in array constructors, modifications and equations.
model Numbers "Number literals"
  constant Integer zero = 0, one = 1, answer = 42;
  constant Real r1 = 1.5, r2 = 2., r3 = .5, r4 = 1e5, r5 = 1.5E-3, r6 = 3e+2, r7 = 2.e3, r8 = .5e-2, r9 = 1E5;
  parameter Real Q_N = 10/60000 "10 l/min in m3/s";
  parameter Real v[3] = {1., .25, 1e-3};
  Real x(start = 1.0e-3, nominal = 1E-4);
equation
  der(x) = -1e2*x + v[1];
end Numbers;
