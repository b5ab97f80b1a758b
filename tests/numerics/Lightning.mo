package Lightning
  model DoubleExp "The double exponential lightning impulse of the Modelica Standard
    Library: its time constants, peak time and amplitude factor are unknowns of the
    initialization, defined by a rise time T1 (10 % to 90 %) and a time to half value T2.
    The peak-time equation is a rate (1e5 1/s), the others are ratios near 1."
    parameter Real T1 = 10e-6;
    parameter Real T2 = 350e-6;
    parameter Real T0 = T2*T1/(T2 - T1)*log(T2/T1);
    parameter Real eta(start = 1, fixed = false);
    parameter Real T(start = T0, fixed = false);
    parameter Real T10(start = 0.01*T0, fixed = false);
    parameter Real tau1(start = T2, fixed = false);
    parameter Real tau2(start = T1, fixed = false);
    Real y;
  initial equation
    exp(-T/tau1)/tau1 = exp(-T/tau2)/tau2;
    eta = exp(-T/tau1) - exp(-T/tau2);
    0.1*eta = exp(-T10/tau1) - exp(-T10/tau2);
    0.9*eta = exp(-(T10 + 0.8*T1)/tau1) - exp(-(T10 + 0.8*T1)/tau2);
    0.5*eta = exp(-(T10 - 0.1*T1 + T2)/tau1) - exp(-(T10 - 0.1*T1 + T2)/tau2);
  equation
    y = (exp(-time/tau1) - exp(-time/tau2))/eta;
    annotation(experiment(StopTime = 1e-4, Interval = 1e-5));
  end DoubleExp;

  model NanOutput "A computed variable that leaves the domain of log at t = 0.5"
    Real x(start = 1, fixed = true);
    Real b;
  equation
    der(x) = -x;
    b = log(1 - 2*time);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end NanOutput;

  model InfOutput "A computed variable that is infinite from t = 0.25 on (no domain
    violation: a division by zero)"
    Real x(start = 1, fixed = true);
    Real b;
  equation
    der(x) = -x;
    b = 1/(if time < 0.25 then 1 - 4*time else 0);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end InfOutput;
end Lightning;
