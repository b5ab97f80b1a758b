// A function with Integer and Boolean inputs called from a parameter binding and from a
// simulated equation: the flat model's numbers reach the function as Integer and Boolean
// values (it refused them as Real before: E0503 / E0537 with E0306).
model IntegerInputs
  function count "n ones added up, negated if flip"
    input Integer n;
    input Boolean flip = false;
    output Real y;
  algorithm
    y := sum(fill(1.0, n));
    if flip then
      y := -y;
    end if;
  end count;
  parameter Real p = count(3) "3";
  parameter Real q = count(4, true) "-4";
  Real y "floor(10 t) + 1";
  Real pq = p * 10 + q "30 - 4 = 26";
equation
  y = count(integer(10 * time) + 1, time < 0);
  annotation(experiment(StopTime = 1));
end IntegerInputs;
