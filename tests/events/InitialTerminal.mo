model InitialTerminal "when initial() acts once at the start, when terminal() once at the end"
  discrete Real x0(start = 0, fixed = true);
  discrete Real xEnd(start = 0, fixed = true);
  Real x(start = 2, fixed = true);
equation
  der(x) = -x;
  when initial() then
    x0 = 2*x;
  end when;
  when terminal() then
    xEnd = x;
  end when;
  annotation(experiment(StopTime = 1, Interval = 0.1, Tolerance = 1e-8));
end InitialTerminal;
