// Vector and matrix algebra in equations and bindings (spec 10.3, 10.4, 10.6): every array
// expression expands to scalar equations.
package Matrix
  model Algebra
    parameter Real k = 2;
    parameter Real A0[2, 2] = [1, 2; 3, 4];
    parameter Real B0[2, 2] = A0 * A0;
    Real x[3];
    Real s;
    Real A[2, 2];
    Real y[2] = A * {1, 1};
    Real z[2];
    Real c[3];
    Real M[2, 3];
    Real w[4];
    Real P[2, 2] = A ^ 2 + A ^ 0;
  equation
    sum(x) + max(x) + x * x = s;
    x = {1, 2, 3} * time;
    A = [1, 2; 3, k] + B0;
    z = {1, 1} * A + transpose(A) * y;
    c = cross(x, {0, 0, 1});
    M = [outerProduct({1, 2}, {1, 2, 3})] + [identity(2), zeros(2, 1)] + fill(k, 2, 3);
    w = cat(1, linspace(0, 1, 3), {ndims(A)}) + vector([1; 2; 3; 4])
      + {scalar([1]), size(A, 1), min(x), product(y)};
  end Algebra;
  model RowsMisfit
    Real A[2, 3];
  equation
    A = [1, 2; 3, 4, 5];
  end RowsMisfit;
  model ProductMisfit
    Real A[2, 3];
    Real y[2];
  equation
    A = fill(1, 2, 3);
    y = A * {1, 1};
  end ProductMisfit;
  model BindingMisfit
    Real x[3] = {1, 2, 3} * time;
    Real y[2] = 2 * x;
  end BindingMisfit;
end Matrix;
