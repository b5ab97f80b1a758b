// When-statements of an algorithm whose condition is a vector (spec 11.2.7), as the MSL's
// RealFFT (`when {sampleTrigger} then`) and RadioButtonSource (`when pre_reset then`).
package Whens
  model Vector
    Boolean a = time > 0.25;
    Boolean b[2] = {time > 0.5, time > 0.75};
    Integer n(start = 0, fixed = true);
    Integer m(start = 0, fixed = true);
  algorithm
    when {a} then
      n := pre(n) + 1;
    end when;
    when b then
      m := pre(m) + 1;
    end when;
  end Vector;
  model TwoWhens "one variable set by two when-statements: one equation (spec 11.1.2)"
    Boolean on(start = false, fixed = true);
  algorithm
    when time > 0.3 then
      on := true;
    end when;
    when {time > 0.6} then
      on := false;
    end when;
  end TwoWhens;
end Whens;
