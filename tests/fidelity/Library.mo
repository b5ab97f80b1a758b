// Defects the library authors hit (issue 11).

// `import HydroSim.Mechanics;` of the embedded library: `Mechanics.Mass` is
// HydroSim.Mechanics.Mass, loaded on demand.
model ImportLibrary
  import HydroSim.Mechanics;
  Mechanics.Mass mass(m = 2);
  annotation(experiment(StopTime = 0.1));
end ImportLibrary;

// Short connectors with a causality (spec 4.5.1): RealInput's `input` makes g.u an input
// of Gain, which the local balance check counts as given from outside.
package Signals
  connector RealInput = input Real;
  connector RealOutput = output Real;
  block Gain
    parameter Real k = 2;
    RealInput u;
    RealOutput y;
  equation
    y = k * u;
  end Gain;
  model Use "y = 2 time"
    Gain g;
  equation
    g.u = time;
    annotation(experiment(StopTime = 1));
  end Use;
  block BadGain "two unknowns, one equation: y and the protected z"
    RealInput u;
    RealOutput y;
  protected
    Real z;
  equation
    y = 2 * u;
  end BadGain;
  model BadUse
    BadGain g;
  equation
    g.u = time;
  end BadUse;
end Signals;

// Array sizes from the binding, reductions and array comprehensions in equations.
model Arrays "table: 3 rows; s = 0 + 1 + 2 = 3; v = {1, 4, 9}; p = 1 * 3 * 5 = 15"
  parameter Real table[:, 2] = [0, 1; 1, 3; 2, 5];
  parameter Integer n = size(table, 1);
  Real y = table[n, 2] + n "5 + 3 = 8";
  Real s = sum(table[i, 1] for i in 1:n);
  Real p = product(table[i, 2] for i in 1:n);
  Real m = max(table[i, 2] - i for i in 1:n) "max(0, 1, 2) = 2";
  Real v[3] = {i * i for i in 1:3};
  Real w[2, 3] = {i + 10 * j for i in 1:3, j in 1:2} "w[j, i] = i + 10 j";
  Real w13 = w[1, 3] "13";
  Real w21 = w[2, 1] "21";
  Real x[:] = {1, 2, 3} "3 elements";
  Real total = sum(x) + sum(w[2, k] for k in 1:3) "6 + 21 + 22 + 23 = 72";
end Arrays;

model UnknownSize "`:` with a binding that is not known when compiling"
  Real u = time;
  Real x[:] = {u, u};
end UnknownSize;
