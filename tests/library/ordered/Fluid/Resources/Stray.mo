within Fluid;
model Stray "A directory without package.mo is not a package"
end Stray;
