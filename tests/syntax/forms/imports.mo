// Covers: the four import forms, in this order: renaming `import A = B.C;`, qualified
// `import B.C;`, unqualified `import B.*;`, multiple `import B.{C, D};`; then a renaming
// import with a description; imported names used in declarations.
model Imports "Constants and functions through imports"
  import SI = Modelica.Units.SI;
  import Modelica.Constants.pi;
  import Modelica.Math.*;
  import Modelica.Units.Conversions.{from_bar, to_bar};
  import g = Modelica.Constants.g_n "Standard gravity";
  parameter SI.Diameter d_P = 0.032 "Piston diameter";
  parameter SI.Pressure p_S = from_bar(100) "Supply pressure";
  SI.Area A_1 = pi*d_P^2/4;
  Real p_bar = to_bar(p_S);
  Real phi = atan2(1, 2);
  Real F_g = 20*g;
end Imports;
