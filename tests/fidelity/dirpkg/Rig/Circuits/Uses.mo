within Rig.Circuits;
model Uses "Finds the sibling package `Parts` through the enclosing package `Rig`"
  Parts.Decay d;
end Uses;
