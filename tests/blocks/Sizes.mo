// Array sizes from bindings (spec 10.1), as the MSL's StateSpace and RadioButtonSource
// write them.
package Sizes
  block StateSpace "x' = A x + B u, y = C x + D u"
    parameter Real A[:, size(A, 1)] = [1, 0; 0, 1];
    parameter Real B[size(A, 1), :] = [1; 1];
    parameter Real C[:, size(A, 1)] = [1, 1];
    parameter Real D[size(C, 1), size(B, 2)] = zeros(size(C, 1), size(B, 2));
    input Real u[size(B, 2)];
    output Real y[size(C, 1)];
    output Real x[size(A, 1)](each start = 1, each fixed = true);
  equation
    der(x) = A*x + B*u;
    y = C*x + D*u;
  end StateSpace;

  model Decay "two decoupled modes, x1' = -x1, x2' = -2 x2 + 1"
    StateSpace s(A = [-1, 0; 0, -2], B = [0; 1], C = [1, 1], u = {1});
    Real y = s.y[1];
    Integer n = size(s.A, 1);
  end Decay;

  model OwnSizeWithoutBinding "`size(A, 1)` of a matrix whose binding is not known"
    input Real v;
    parameter Real A[:, size(A, 1)];
  end OwnSizeWithoutBinding;

  block Buttons
    input Boolean reset[:] = {false};
    parameter Integer n = size(reset, 1);
    output Integer count;
  equation
    count = sum(if reset[i] then 1 else 0 for i in 1:n);
  end Buttons;

  model TwoButtons "a `:` sized from an array constructor of variables"
    Boolean a = time > 0.5;
    Boolean b = time > 0.75;
    Buttons buttons(reset = {a, b});
    Integer count = buttons.count;
    Integer n = buttons.n;
  end TwoButtons;
  connector BooleanOutput = output Boolean;

  block Sender
    BooleanOutput pressed = time > 0.5;
  end Sender;

  model Later "a `:` sized from a component declared after it (the MSL's Interaction1)"
    Buttons first(reset = {second.pressed});
    Sender second;
    Integer n = first.n;
    Integer count = first.count;
  end Later;
end Sizes;
