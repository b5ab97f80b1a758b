package Purity "Impure functions (spec 12.3): where they may be called and where not"
  impure function counter "Impure: a fresh value at each call"
    input Real u;
    output Real y;
  algorithm
    y := u + 1;
  end counter;

  pure function pureCaller "A function declared pure that calls an impure one: E0492"
    input Real u;
    output Real y;
  algorithm
    y := 2 * counter(u);
  end pureCaller;

  pure function pureWrapped "A pure function that calls an impure one inside pure(...): allowed"
    input Real u;
    output Real y;
  algorithm
    y := 2 * pure(counter(u));
  end pureWrapped;

  impure function impureCaller "An impure function may call impure ones"
    input Real u;
    output Real y;
  algorithm
    y := 2 * counter(u);
  end impureCaller;

  model InEquation "An impure call in a continuous equation: E0493"
    Real x;
  equation
    x = counter(time);
    annotation(experiment(StopTime = 1));
  end InEquation;

  model FromPure "A pure function calling an impure one, used in an equation: E0492"
    Real x;
  equation
    x = pureCaller(time);
    annotation(experiment(StopTime = 1));
  end FromPure;

  model InBinding "An impure call in the binding of a continuous variable (an equation): E0493"
    Real x = impureCaller(time);
    annotation(experiment(StopTime = 1));
  end InBinding;

  function unprefixed "No purity prefix, calls an impure function: not refused (the MSL's FastFourierTransform.realFFTwriteToFile does so)"
    input Real u;
    output Real y;
  algorithm
    y := counter(u);
  end unprefixed;

  model InWhen "Valid twin: an impure call in a when-equation, in a parameter binding, in pure(...)"
    parameter Real p = counter(1);
    discrete Real d(start = 0, fixed = true);
    Real w;
    Real c;
  equation
    when sample(0, 0.25) then
      d = impureCaller(time);
    end when;
    w = pureWrapped(time);
    c = pure(counter(time)) + unprefixed(time);
    annotation(experiment(StopTime = 1));
  end InWhen;

  model InInitial "Valid twin: an impure call in an initial equation"
    Real x(fixed = false);
  initial equation
    x = counter(0);
  equation
    der(x) = 1;
    annotation(experiment(StopTime = 1));
  end InInitial;
end Purity;
