model StickSlip "a mass that sticks and slips: the elsewhen condition reads pre()"
  constant Real pi = 3.141592653589793;
  Real F, v(start = 0, fixed = true), x(start = 0, fixed = true);
  Boolean stuck(start = true, fixed = true);
equation
  F = 600*sin(2*pi*time);
  der(x) = v;
  der(v) = if stuck then 0 else F/20 - 5*sign(v);
  when F > 400 then
    stuck = false;
  elsewhen not pre(stuck) and v < 0 then
    stuck = true;
    reinit(v, 0);
  end when;
  annotation(experiment(StopTime = 2, Interval = 0.01, Tolerance = 1e-8));
end StickSlip;
