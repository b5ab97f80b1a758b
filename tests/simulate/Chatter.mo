// A relay that switches its own input: the flow reverses as soon as the pressure crosses
// the set point, so the events come ever faster (chattering).
model Chatter
  parameter Real p_set = 1e5;
  Real p(start = 0.5e5, fixed = true);
  Real q;
equation
  q = if p < p_set then 1e5 else -1e5;
  der(p) = q;
  annotation(experiment(StopTime = 1, Interval = 0.01));
end Chatter;
