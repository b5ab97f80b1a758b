within Rig;
package Parts
  model Decay "x' = -x from x(0) = 1"
    Real x(start = 1, fixed = true);
  equation
    der(x) = -x;
  end Decay;
end Parts;
