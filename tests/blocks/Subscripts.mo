// A subscript that is an Integer variable (spec 10.5), as the MSL's MultiSwitch writes it:
// `y = if firstActiveIndex == 0 then y_default else expr[firstActiveIndex]`.
package Subscripts
  model Switch
    Real expr[3] = {10, 20, 30*time};
    Integer i = if time < 0.3 then 0 elseif time < 0.6 then 2 else 3;
    Real y = if i == 0 then -1 else expr[i];
  end Switch;
end Subscripts;
