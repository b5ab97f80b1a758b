// Covers: statements: assignment; multi-output assignment with an omitted slot
// `(a, , b) := f(x)`; call statements; if/elseif/else (with an empty else branch); for with
// a range, with two indices and with an implicit range (`for i loop`); while; break;
// return; when/elsewhen in a model's algorithm; string comments on statements.
package Statements "Statement forms"
  function stats "Mean, minimum and maximum"
    input Real x[:];
    output Real mean;
    output Real lo;
    output Real hi;
  algorithm
    mean := sum(x)/size(x, 1);
    lo := min(x);
    hi := max(x);
  end stats;

  function firstAbove "Index of the first element above a limit, 0 if none"
    input Real x[:];
    input Real limit;
    output Integer index = 0;
  algorithm
    for i in 1:size(x, 1) loop
      if x[i] > limit then
        index := i;
        break;
      end if;
    end for;
  end firstAbove;

  function newtonRoot "Square root by Newton iteration"
    input Real a;
    input Real tol = 1e-12;
    output Real y;
  protected
    Integer iter = 0;
    Real y_old;
  algorithm
    if a <= 0 then
      y := 0 "trivial root";
      return;
    end if;
    y := max(a, 1);
    while abs(y*y - a) > tol*a loop
      y_old := y;
      y := 0.5*(y + a/y);
      iter := iter + 1;
      if iter > 100 then
        assert(false, "newtonRoot did not converge");
      elseif abs(y - y_old) < 1e-300 then
        break;
      else
      end if;
    end while;
  end newtonRoot;

  function matrixSum
    input Real A[:, :];
    output Real s = 0;
  algorithm
    for i in 1:size(A, 1), j in 1:size(A, 2) loop
      s := s + A[i, j];
    end for;
  end matrixSum;

  model Monitor "Watches three pressures"
    input Real p[3];
    Real mean;
    Real hi;
    discrete Real peak(start = 0, fixed = true);
    discrete Integer alarms(start = 0, fixed = true);
  algorithm
    (mean, , hi) := stats(p) "the minimum is not needed";
    for i loop
      assert(p[i] > 0, "negative absolute pressure");
    end for;
    when hi > 2e7 then
      alarms := pre(alarms) + 1;
      peak := hi;
    elsewhen hi < 1e7 then
      peak := 0 "reset";
    end when;
  end Monitor;
end Statements;
