// A valve that closes completely, modelled with a division by its opening: at the closing
// event the flow is infinite. The error must name the equation, the variable and the values
// it read.
model ClosingValve
  parameter Real k = 2 "rate, 1/s: p decays to 1/e by the closing";
  Real opening "relative opening";
  Real p(start = 1e5, fixed = true) "Pa";
  Real q "m3/s";
equation
  opening = if time < 0.5 then 1 else 0;
  q = k * p / opening;
  der(p) = -q;
end ClosingValve;
