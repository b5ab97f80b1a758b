model NoHold "E0432: a clocked variable read by a continuous-time equation without hold"
  Real y;
  Real x(start = 0, fixed = true);
equation
  y = sample(time, Clock(0.1));
  der(x) = y;
end NoHold;
