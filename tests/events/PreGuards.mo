model PreGuards "pre() of the clause's own Boolean in the when and in the elsewhen condition: a relay with hysteresis"
  Real x(start = 0, fixed = true);
  Boolean on(start = true, fixed = true);
equation
  der(x) = if on then 1 else -1;
  when pre(on) and x > 0.3 then
    on = false;
  elsewhen not pre(on) and x < 0.1 then
    on = true;
  end when;
  annotation(experiment(StopTime = 1.2, Interval = 0.01, Tolerance = 1e-8));
end PreGuards;
