// expect: a positional argument cannot follow a named argument: `atan2(u1 = 1, 2)`
model NamedBeforePositional
  Real y;
equation
  y = atan2(u1 = 1, 2);
end NamedBeforePositional;
