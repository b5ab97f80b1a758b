model PreOfWhenAssigned
  "An initial equation gives pre(y) of a when-assigned Integer (spec 8.6: its when-clause is
   not active at the initialization, so y = pre(y)); as MathInteger.TriggeredAdd's
   `pre(y) = y_start`"
  parameter Integer y_start = 7;
  Integer y "start 0: the initial equation, not the start, gives its first value";
  Boolean trigger = sample(0.25, 0.5);
initial equation
  pre(y) = y_start;
equation
  when trigger then
    y = pre(y) + 2;
  end when;
  annotation(experiment(StopTime = 1, Interval = 0.125));
end PreOfWhenAssigned;
