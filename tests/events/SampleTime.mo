model SampleTime "a discrete Real takes the time of each sample instant, with no relation on time in the model"
  discrete Real tOn(start = 0, fixed = true);
  Real x(start = 0.1, fixed = true);
equation
  der(x) = 0.001 + tOn;
  when sample(0, 0.01) then
    tOn = time;
  end when;
  annotation(experiment(StopTime = 0.05, Interval = 0.005));
end SampleTime;
