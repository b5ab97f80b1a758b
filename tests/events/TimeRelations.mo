model TimeRelations "relations on time, and on time minus a discrete variable, switch at scheduled instants"
  Real z(start = 0, fixed = true), w(start = 0, fixed = true);
  discrete Real tOn(start = 0, fixed = true);
  Boolean on;
equation
  der(z) = if time >= 0.25 then 1 else 0;
  when sample(0, 0.1) then
    tOn = time;
  end when;
  on = time - tOn < 0.03;
  der(w) = if on then 1 else 0;
  annotation(experiment(StopTime = 0.5, Interval = 0.01));
end TimeRelations;
