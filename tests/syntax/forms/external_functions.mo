// Covers: external functions: `external "C" y = f(x) annotation(...)` with an output
// binding and Library/Include annotations (escaped quotes in a string); `external "C"
// f(x, n, y)` without an output binding; `external "FORTRAN 77"` with a protected section;
// bare `external;`; `external "C";` followed by the class annotation.
package ExternalFunctions "Functions implemented outside Modelica"
  function bulkModulus "Effective bulk modulus of oil with entrained air"
    input Real p "Pressure in Pa";
    input Real airFraction = 0.005 "Volume fraction of free air";
    output Real E "Bulk modulus in Pa";
  external "C" E = hs_bulk_modulus(p, airFraction) annotation(Library = "hydrosimFluids", Include = "#include \"hs_fluids.h\"");
  end bulkModulus;

  function fillTable
    input Real x[:];
    output Real y[size(x, 1)];
  external "C" hs_fill_table(x, size(x, 1), y);
  end fillTable;

  function solve "Solves A*x = b with LAPACK dgesv"
    input Real A[:, size(A, 1)];
    input Real b[size(A, 1)];
    output Real x[size(A, 1)] = b;
  protected
    Real Awork[size(A, 1), size(A, 1)] = A;
    Integer ipiv[size(A, 1)];
    Integer info;
  external "FORTRAN 77" dgesv(size(A, 1), 1, Awork, size(A, 1), ipiv, x, size(A, 1), info) annotation(Library = "lapack");
  end solve;

  function hs_viscosity "Implemented in C under the same name"
    input Real T;
    output Real nu;
  external;
  end hs_viscosity;

  function hs_density
    input Real T;
    output Real rho;
  external "C";
    annotation(Documentation(info = "<html>Default mapping of inputs and output.</html>"));
  end hs_density;
end ExternalFunctions;
