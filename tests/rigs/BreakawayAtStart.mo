model BreakawayAtStart "A mass at rest loaded above its stiction force from the start: it must slip at once"
  HydroSim.Mechanics.ConstantForce push(f = 500) "Push above the breakaway force r_H = 400 N";
  HydroSim.Mechanics.MassWithStickSlip load(m = 20, g = 0) "Paper friction: d_v = 200 N s/m, d_c = 100 N, r_H = 400 N";
equation
  connect(push.flange, load.flange_a);
  annotation(experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-8));
end BreakawayAtStart;
