model EdgeChange "edge(), change() and pre() of a Boolean driven by a relation on a state"
  Real x(start = 0, fixed = true);
  Boolean high;
  Integer rises(start = 0, fixed = true), changes(start = 0, fixed = true);
  discrete Real tRise(start = -1, fixed = true);
  Boolean wasHigh(start = false, fixed = true);
equation
  der(x) = cos(2*3.141592653589793*time);
  high = x > 0.1;
  when edge(high) then
    rises = pre(rises) + 1;
    tRise = time;
  end when;
  when change(high) then
    changes = pre(changes) + 1;
    wasHigh = pre(high);
  end when;
  annotation(experiment(StopTime = 2, Interval = 0.01, Tolerance = 1e-8));
end EdgeChange;
