// A volume drained through a sharp-edged orifice into a tank at higher pressure: the
// orifice law written for one flow direction only, q = k*sqrt(p_a - p_b), fails when the
// pressure difference reaches zero. The error must name the call and the component.
model DrainThroughOrifice
  model Orifice "one-way orifice law (the mistake under test)"
    parameter Real k = 1e-7 "flow coefficient, m3/(s.Pa^0.5)";
    Real p_a "upstream pressure, Pa";
    Real p_b "downstream pressure, Pa";
    Real q "flow from a to b, m3/s";
  equation
    q = k * sqrt(p_a - p_b);
  end Orifice;
  parameter Real V = 1e-3 "m3";
  parameter Real beta = 1.5e9 "Pa";
  parameter Real p_T = 2e5 "tank pressure, Pa";
  Real p(start = 3e5, fixed = true) "Pa";
  Orifice orifice;
equation
  orifice.p_a = p;
  orifice.p_b = p_T;
  V / beta * der(p) = -orifice.q;
  annotation(experiment(StopTime = 0.1));
end DrainThroughOrifice;
