within Rig.Circuits;
model Misspelt "A class name misspelt: its check fails"
  Parts.Decy d;
end Misspelt;
