// Functions with algorithm sections: one evaluated when compiling (it fixes an array size),
// one kept as a call in the equations and printed with the flat model.
package Function
  function segments "Number of line segments for a wave line of length L at step dx"
    input Real L;
    input Real dx = 0.25;
    output Integer n;
  algorithm
    n := 0;
    while n * dx < L loop
      n := n + 1;
    end while;
  end segments;

  function regRoot "Signed square root with a C1 transition at |x| < delta"
    input Real x;
    input Real delta = 0.01;
    output Real y;
  protected
    Real ax;
  algorithm
    ax := abs(x);
    if ax >= delta then
      y := sign(x) * sqrt(ax);
    else
      y := x / sqrt(delta) * (1.25 - 0.25 * (x / delta) ^ 2);
    end if;
  end regRoot;

  model Line
    parameter Real L = 1.15 "Pipe length";
    parameter Integer n = segments(L) "Segments: 5 for 1.15 m at 0.25 m";
    Real p[n];
  equation
    for i in 1:n loop
      der(p[i]) = -regRoot(p[i] - 1e5, 1e3);
    end for;
  end Line;
end Function;
