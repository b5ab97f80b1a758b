within;
package Fluid "Fluid components, stored as a directory"
  constant Real g = 9.81 "Listed in package.order: a constant, not a class";
  type Pressure = Real(unit = "Pa") "Written in package.mo, not listed";
  model Inline "Written in package.mo, listed"
  end Inline;
end Fluid;
