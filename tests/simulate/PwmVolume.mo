// A volume fed by a 100 Hz PWM valve and drained by a laminar resistance.
// The valve opens at every sample instant and closes duty*period later.
model PwmVolume
  parameter Real period = 0.01;
  parameter Real duty = 0.3;
  parameter Real E = 1.4e9 "Bulk modulus";
  parameter Real V = 1e-4 "Volume";
  parameter Real q_in = 1e-4 "Flow through the open valve";
  parameter Real R = 2.8e10 "Laminar resistance to tank (time constant V R / E = 2 ms)";
  discrete Real tOn(start = 0, fixed = true) "Instant the valve last opened";
  Real u "Valve open (1) or closed (0)";
  Real p(start = 0, fixed = true);
equation
  when sample(0, period) then
    tOn = time;
  end when;
  u = if time - tOn < duty * period then 1 else 0;
  der(p) = E / V * (u * q_in - p / R);
  annotation(experiment(StopTime = 0.1, Interval = 0.001, Tolerance = 1e-8));
end PwmVolume;
