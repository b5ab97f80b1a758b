package Transistor
  model DiodeResistor "A diode in series with a resistor, driven by a ramp: the current
    solves V(t) = R i + Vt log(1 + i/Is) (an algebraic loop through an exponential)"
    parameter Real R = 100;
    parameter Real Is = 1e-14;
    parameter Real Vt = 0.025;
    Real v "diode voltage";
    Real i(start = 0);
    Real V;
  equation
    V = 10*time;
    i = Is*(exp(v/Vt) - 1);
    V = R*i + v;
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end DiodeResistor;

  model Stage "Two Ebers-Moll NPN transistors of a difference amplifier with picofarad
    junction capacitances: the derivatives of the junction voltages form one linear loop
    whose entries span 1e-12 F to 1 A/A, driven by a 0.2 GHz sine on one base"
    parameter Real Is = 1e-16, Vt = 0.025, Bf = 50, Br = 0.1;
    parameter Real Cje = 0.4e-12, Cjc = 0.5e-12, Ce = 1e-10, Rc = 1e4, Rb = 100, Ie = 1e-4;
    Real vb1(start = 0, fixed = true), vb2(start = 0, fixed = true);
    Real ve(start = 0, fixed = true);
    Real vc1(start = 0, fixed = true), vc2(start = 0, fixed = true);
    Real ibe1, ibc1, ibe2, ibc2, ib1, ib2, ic1, ic2;
    Real u1, u2;
  equation
    u1 = 0.2*sin(2*3.141592653589793*0.2e9*time);
    u2 = 0;
    ibe1 = Is*(exp(min((vb1 - ve)/Vt, 40)) - 1);
    ibc1 = Is*(exp(min((vb1 - vc1)/Vt, 40)) - 1);
    ibe2 = Is*(exp(min((vb2 - ve)/Vt, 40)) - 1);
    ibc2 = Is*(exp(min((vb2 - vc2)/Vt, 40)) - 1);
    ib1 = ibe1/Bf + ibc1/Br + Cje*(der(vb1) - der(ve)) + Cjc*(der(vb1) - der(vc1));
    ib2 = ibe2/Bf + ibc2/Br + Cje*(der(vb2) - der(ve)) + Cjc*(der(vb2) - der(vc2));
    ic1 = ibe1 - ibc1 - ibc1/Br - Cjc*(der(vb1) - der(vc1));
    ic2 = ibe2 - ibc2 - ibc2/Br - Cjc*(der(vb2) - der(vc2));
    (u1 - vb1)/Rb = ib1;
    (u2 - vb2)/Rb = ib2;
    (5 - vc1)/Rc = ic1 + 1e-12*der(vc1);
    (5 - vc2)/Rc = ic2 + 1e-12*der(vc2);
    Ce*der(ve) = ib1 + ic1 + ib2 + ic2 - Ie;
    annotation(experiment(StopTime = 1e-8, Interval = 2e-11));
  end Stage;
end Transistor;
