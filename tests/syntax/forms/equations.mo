// Covers: equations: simple; if/elseif/else; for with a range, with an implicit range
// (`for i loop`) and with two indices; connect inside a for loop, between dotted and
// subscripted references, with an annotation; when/elsewhen; call equations assert(...)
// with two and three arguments, terminate(...), reinit(...); a multi-output equation
// `(a, b) = f(x)`; string comments on equations.
package Equations "Equation forms"
  connector Port
    Real p;
    flow Real q;
  end Port;

  model Volume
    parameter Real C = 1e-15 "Hydraulic capacity in m3/Pa";
    Port port;
    Real p(start = 1e5, fixed = true);
  equation
    port.p = p;
    C*der(p) = port.q;
  end Volume;

  function sumAndMax "Sum and maximum of a vector"
    input Real x[:];
    output Real s;
    output Real m;
  algorithm
    s := sum(x);
    m := max(x);
  end sumAndMax;

  model CheckValveStack "Check valves into separate volumes, with a bouncing plate"
    parameter Integer n = 4;
    parameter Real k = 1e-8 "Flow coefficient in m3/(s.Pa)";
    parameter Real p_crack = 1e4 "Cracking pressure in Pa";
    Port inlet[n];
    Volume vol[n];
    Real dp[n];
    Real q[n];
    Real A[2, n];
    Real x(start = 0.01, fixed = true) "Plate position";
    Real v(start = 0, fixed = true) "Plate velocity";
    Real qTot;
    Real qMax;
  equation
    for i in 1:n loop
      connect(inlet[i], vol[i].port) annotation(Line(points = {{-100, 0}, {0, 0}}));
      dp[i] = inlet[i].p - vol[i].p;
      inlet[i].q = q[i];
    end for;
    for i loop
      if dp[i] > p_crack then
        q[i] = k*(dp[i] - p_crack) "open";
      elseif dp[i] > 0 then
        q[i] = 0 "closed, inside the cracking band";
      else
        q[i] = 1e-15*dp[i] "closed, leakage only";
      end if;
    end for;
    for j in 1:2, i in 1:n loop
      A[j, i] = j*q[i];
    end for;
    (qTot, qMax) = sumAndMax(q);
    der(x) = v;
    der(v) = -1e4*x;
    when x < 0 then
      reinit(v, -0.5*pre(v));
    elsewhen x > 0.02 then
      reinit(v, 0);
    end when;
    assert(x > -1e-3, "Plate left its seat");
    assert(qTot >= 0, "Backflow through the stack", AssertionLevel.warning);
    when qTot > 1e-3 then
      terminate("Stack saturated");
    end when;
  end CheckValveStack;
end Equations;
