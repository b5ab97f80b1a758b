model SolverClock "E0405: solver clocks are not supported yet"
  Real x(start = 1);
equation
  when Clock(Clock(0.1), "ImplicitEuler") then
    der(x) = -x;
  end when;
end SolverClock;
