package Redundant
  partial model Lines "Two inductive lines in series: the two currents are one (after
    index reduction, one state), as in the library's CompareLineTrunks"
    parameter Real R = 1, L = 0.5, V = 1;
    Real i1, i2, vm;
    Real vc;
  equation
    L*der(i1) = V - vm - R*i1;
    L*der(i2) = vm - R*i2;
    i1 = i2;
    der(vc) = i1 - vc;
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end Lines;

  model Consistent "Each line sets its current to zero at the start: a repeated,
    consistent condition"
    extends Lines;
  initial equation
    i1 = 0;
    i2 = 0;
    vc = 0;
  end Consistent;

  model Inconsistent "One line starts at 0 A, the other at 1 A"
    extends Lines;
  initial equation
    i1 = 0;
    i2 = 1;
    vc = 0;
  end Inconsistent;
end Redundant;
