within HydroSim;
package Fluids "Oil properties and the effective bulk modulus with entrained air"
  record Oil "Properties of a hydraulic mineral oil (default: the oil of the HBC/HPD rigs)"
    parameter Units.Density rho = 870 "Density (assumed, Shell Tellus T15 class)";
    parameter Units.KinematicViscosity nu = 15e-6 "Kinematic viscosity (paper: 15 cSt)";
    parameter Units.BulkModulus E = 1.4e9 "Bulk modulus of the air-free oil (assumed)";
    parameter Units.PerUnit alpha(min = 0, max = 1) = 0 "Volume fraction of free (entrained) air at p_ref; 0 = pure oil";
    parameter Units.Pressure p_ref = 1e5 "Reference pressure of the free air fraction (atmospheric)";
    parameter Real n_air(unit = "1", min = 1) = 1.4 "Polytropic exponent of the entrained air (1 isothermal, 1.4 adiabatic)";
    parameter Units.Pressure p_cav = 1e4 "Absolute pressure below which a volume is marked as cavitating (assumed)";
    parameter Units.Pressure p_min = 1 "Lowest absolute pressure used in the air law (guards the power law against p <= 0)";
    annotation(Documentation(info = "<html>
<p>Density, viscosity and compressibility of the oil. The defaults are those of
<code>shared/rigs.md</code>: rho = 870 kg/m3 (assumed), nu = 15 cSt (paper), E = 1.4e9 Pa
(assumed), no free air. The dynamic viscosity is mu = rho nu.</p>
<p>With <code>alpha &gt; 0</code> the oil carries a fraction alpha of free air (volume at
p_ref) that is compressed polytropically; see <code>effectiveBulkModulus</code>. A typical
choice for the rigs is alpha = 0.005 at 1 bar.</p>
</html>"));
  end Oil;

  function effectiveBulkModulus "Bulk modulus of oil with entrained free air at absolute pressure p"
    input Units.Pressure p "Absolute pressure";
    input Units.BulkModulus E "Bulk modulus of the air-free oil";
    input Units.PerUnit alpha "Free air volume fraction at p_ref";
    input Units.Pressure p_ref "Reference pressure of alpha";
    input Real n_air "Polytropic exponent of the air";
    input Units.Pressure p_min "Lower guard of the pressure";
    output Units.BulkModulus E_eff "Effective bulk modulus";
  protected
    Units.Pressure pc "Guarded pressure";
    Real x_air(unit = "1") "Air volume per unit mixture volume at p_ref";
  algorithm
    if alpha <= 0 then
      E_eff := E;
    else
      pc := max(p, p_min);
      x_air := alpha * (p_ref / pc) ^ (1 / n_air);
      E_eff := ((1 - alpha) + x_air) / ((1 - alpha) / E + x_air / (n_air * pc));
    end if;
    annotation(smoothOrder = 1, Documentation(info = "<html>
<p>A mixture that holds the volume fraction alpha of free air at p_ref. Per unit of its
volume at p_ref the oil occupies 1 - alpha (its own compression is small and left out of
the volume ratio) and the air, compressed polytropically,
x(p) = alpha (p_ref/p)^(1/n). The mixture modulus is the volume over the compliance:</p>
<pre>  E_eff = (1 - alpha + x) / ((1 - alpha)/E + x/(n p))</pre>
<p>For alpha = 0 it is E. As p tends to 0 the air dominates and E_eff tends to n p, so a
volume integrating dp/dt = E_eff(p)/V q approaches zero absolute pressure exponentially and
never crosses it: this is the library's cavitation limit. Assumptions: air stays entrained
(no dissolution dynamics), isothermal oil. Validity: alpha below a few per cent; p from
p_min (1 Pa) upwards.</p>
</html>"));
  end effectiveBulkModulus;

  annotation(Documentation(info = "<html>
<p>The oil record <code>Oil</code> used by every component (parameter <code>oil</code>) and
the effective bulk modulus with free air. To use another oil in a whole circuit, declare one
<code>parameter Fluids.Oil oil(...)</code> at the top and pass it on, e.g.
<code>Volumes.Volume vol(oil = oil)</code>.</p>
</html>"));
end Fluids;
