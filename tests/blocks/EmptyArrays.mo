// Zero-size arrays (spec 10.1: a dimension may be 0): the MSL's MultiSum with no input
// connection (`u[nu]`, nu = 0) and TransferFunction with `a = {1}` (`x[size(a, 1) - 1]`).
package EmptyArrays
  block MultiSum
    parameter Integer nu = 0;
    input Real u[nu];
    output Real y;
    parameter Real k[nu] = fill(1, nu);
  equation
    if size(u, 1) > 0 then
      y = k*u;
    else
      y = 0;
    end if;
  end MultiSum;

  model NoInputs
    MultiSum s;
    Real z(start = 1, fixed = true);
  equation
    der(z) = -z + s.y;
  end NoInputs;

  model TwoInputs
    MultiSum s(nu = 2, k = {2, 3}, u = {time, 1});
    Real y = s.y;
  end TwoInputs;

  model Gain
    parameter Real b[:] = {2};
    parameter Real a[:] = {1};
    Real x[size(a, 1) - 1] "no states when a has one coefficient";
    input Real u = time;
    Real y;
  equation
    der(x) = zeros(size(x, 1));
    y = b[1]/a[1]*u + sum(x);
  end Gain;

  model EmptyProduct
    parameter Integer n = 0;
    Real v[n];
    Real p = product(v) "the empty product is 1";
    Real s = sum(v) "the empty sum is 0";
  end EmptyProduct;
end EmptyArrays;
