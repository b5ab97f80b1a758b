// Broken models, one mistake each, for the rendered error snapshots.
package Errors
  model UnknownName
    Real pressure;
  equation
    der(presure) = 1;
  end UnknownName;

  model Unbalanced
    Real x;
    Real y;
  equation
    der(x) = -x;
  end Unbalanced;

  model Part
    parameter Real k = 1;
    Real y;
  equation
    y = k;
  end Part;

  model BadModifier
    Part part(kk = 2);
  end BadModifier;

  model SizeMismatch
    Real a[3];
    Real b[2];
  equation
    a = b;
    der(b) = {1, 2};
  end SizeMismatch;

  model CyclicBinding
    parameter Integer n = m + 1;
    parameter Integer m = n;
    Real x[n];
  equation
    for i in 1:n loop
      der(x[i]) = 1;
    end for;
  end CyclicBinding;

  model FinalModified
    type Pressure = Real(final unit = "Pa");
    Pressure p(unit = "bar");
  equation
    p = 1e5;
  end FinalModified;
end Errors;
