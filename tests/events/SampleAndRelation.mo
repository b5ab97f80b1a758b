model SampleAndRelation "a relation on time - tOn scheduled for the instant where a sample sets tOn again"
  discrete Real tOn(start = 0, fixed = true);
  Boolean on;
  Real w(start = 0, fixed = true);
equation
  when sample(0, 0.1) then
    tOn = time;
  end when;
  on = time - tOn < 0.1 "always true: each sample restarts the window as it ends";
  der(w) = if on then 1 else 0;
  annotation(experiment(StopTime = 0.5, Interval = 0.01));
end SampleAndRelation;
