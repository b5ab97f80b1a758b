model PreAtStart "pre() in a when-clause whose sample fires at the start time"
  discrete Real c(start = 0, fixed = true);
  Real x(start = 0.1, fixed = true);
equation
  der(x) = 0.001;
  when sample(0, 0.01) then
    c = pre(c) + 1;
  end when;
  annotation(experiment(StopTime = 0.05, Interval = 0.005));
end PreAtStart;
