// Broken models, one mistake each, for the rendered error snapshots.
package Errors
  model UnknownName
    Real pressure;
  equation
    der(presure) = 1;
  end UnknownName;

  model Unbalanced
    Real x;
    Real y;
  equation
    der(x) = -x;
  end Unbalanced;

  model Part
    parameter Real k = 1;
    Real y;
  equation
    y = k;
  end Part;

  model BadModifier
    Part part(kk = 2);
  end BadModifier;

  model SizeMismatch
    Real a[3];
    Real b[2];
  equation
    a = b;
    der(b) = {1, 2};
  end SizeMismatch;

  model CyclicBinding
    parameter Integer n = m + 1;
    parameter Integer m = n;
    Real x[n];
  equation
    for i in 1:n loop
      der(x[i]) = 1;
    end for;
  end CyclicBinding;

  model FinalModified
    type Pressure = Real(final unit = "Pa");
    Pressure p(unit = "bar");
  equation
    p = 1e5;
  end FinalModified;

  model LocallyUnbalanced "r has 2 unknowns and 1 equation; D's own equation pins r"
    model R
      Real x;
      Real y;
    equation
      x = 1;
    end R;
    R r;
  equation
    r.y = r.x;
    r.y = 2;
  end LocallyUnbalanced;

  connector Pin
    Real v;
    flow Real i;
  end Pin;
  model Load "Balanced: its pin's flow is given from outside"
    Pin p;
    parameter Real R = 1;
  equation
    p.v = R * p.i;
  end Load;
  model Leaky "One equation short"
    Pin p;
    Real extra;
  equation
    p.v = 0;
  end Leaky;
  model Rig
    Load loads[2];
    Leaky leaky;
  equation
    connect(loads[1].p, loads[2].p);
    connect(loads[2].p, leaky.p);
  end Rig;
  model DeepUnbalanced "Only the deepest component that does not balance is named"
    Rig rig;
  end DeepUnbalanced;
end Errors;
