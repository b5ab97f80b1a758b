model DecayToBound "a fast decay onto its lower bound: the solver's overshoot stays inside the slack"
  Real x(start = 1, fixed = true, min = 0);
equation
  der(x) = -50*x;
  annotation(experiment(StopTime = 1));
end DecayToBound;
