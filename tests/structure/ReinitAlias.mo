// `up` is an alias of the state `v` (negated): reinit of it is reinit of `v`.
model ReinitAlias
  Real h(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
  Real up;
equation
  up = -v;
  der(h) = v;
  der(v) = -9.81;
  when h < 0 then
    reinit(up, 0.8 * pre(v));
  end when;
end ReinitAlias;
