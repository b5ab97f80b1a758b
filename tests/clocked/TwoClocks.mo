model TwoClocks "E0429: one partition on Clock(0.1) and on Clock(0.2)"
  Real u = time;
  Real y;
  Real w;
equation
  y = sample(u, Clock(0.1));
  w = y + sample(u, Clock(0.2));
end TwoClocks;
