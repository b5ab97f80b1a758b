// PWM with a discrete on-time (issue 11, first item): `on` is defined by a relation on a
// discrete Real set in a when-clause; the initialization must take `on` and its equation.
// 10 periods of 0.1 s with duty 0.3: the integral of u over 1 s is 10 * 0.03 = 0.3.
model Pwm
  parameter Real f = 10 "switching frequency";
  parameter Real duty = 0.3;
  discrete Real tOn(start = 0, fixed = true) "start of the current period";
  Boolean on;
  Real u;
  Real avg(start = 0, fixed = true) "integral of u";
equation
  when sample(0, 1/f) then
    tOn = time;
  end when;
  on = time - tOn < duty/f;
  u = if on then 1 else 0;
  der(avg) = u;
  annotation(experiment(StopTime = 1));
end Pwm;
