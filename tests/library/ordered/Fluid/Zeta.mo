within Fluid;
model Zeta "Not listed, sorted last"
  model Part "Nested in a file class"
  end Part;
end Zeta;
