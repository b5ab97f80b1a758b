model PwmSeries "a PWM-switched valve in series with an orifice, no volume between: the node pressure jumps at each edge"
  parameter Real K = 2e-7, dptr = 1e4, pS = 100e5, pT = 2e5;
  parameter Real T = 0.01 "PWM period", duty = 0.3;
  discrete Real tOn(start = 0, fixed = true);
  Boolean open;
  Real pm, q;
equation
  when sample(0, T) then
    tOn = time;
  end when;
  open = time - tOn < duty*T;
  q = if open then K*(pS - pm)/((pS - pm)^2 + dptr^2)^0.25 else 0 "switching valve";
  q = K*(pm - pT)/((pm - pT)^2 + dptr^2)^0.25 "orifice to tank";
  annotation(experiment(StopTime = 0.1, Interval = 1e-3));
end PwmSeries;
