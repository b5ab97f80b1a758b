model NoClock "E0433: previous of a variable that no clock reaches"
  Real x(start = 0);
equation
  x = previous(x) + 1;
end NoClock;
