// A parameter computed by a user function of another parameter: A = pi d^2 / 4. The
// volume's pressure decays as p = p0 exp(-c A t); `--set d=...` changes A through the call.
model ParameterFunction
  function circleArea
    input Real d "diameter, m";
    output Real A "m2";
  algorithm
    A := 3.141592653589793 * d ^ 2 / 4;
  end circleArea;
  parameter Real d = 1e-3 "m";
  parameter Real A = circleArea(d) "m2";
  parameter Real c = 1e6 "1/(m2 s)";
  Real p(start = 1e5, fixed = true);
equation
  der(p) = -c * A * p;
  annotation(experiment(StopTime = 1, Interval = 0.1, Tolerance = 1e-8));
end ParameterFunction;
