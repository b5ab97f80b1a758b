package TransitiveCalls "functions called only from other functions' bodies run at run time"
  package Lib
    function exlin "exponential linearly continued above xmax"
      input Real x;
      input Real xmax;
      output Real y;
    algorithm
      y := if x > xmax then exp(xmax)*(1 + x - xmax) else exp(x);
    end exlin;

    function exlinPlain "calls exlin through a name found in the enclosing package"
      input Real x;
      output Real y;
    protected
      Real z = exlin(x, 40);
    algorithm
      y := Lib.exlin(x, 40) + z - z;
    end exlinPlain;
  end Lib;

  model Decay "x' = -k x with k = exlinPlain(ln 2) = 2: x = exp(-2 t)"
    Real x(start = 1, fixed = true);
    Real k = Lib.exlinPlain(log(2.0));
  equation
    der(x) = -k*x;
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end Decay;
end TransitiveCalls;
