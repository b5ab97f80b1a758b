package WhenInitial "when-clauses on initial() are active during the initialization (spec 8.6)"
  model ReadByInitialEquation "an initial equation reads what when initial() assigns"
    discrete Real a(start = 1);
    Real x;
  initial equation
    x = 2*a;
  equation
    when initial() then
      a = 5;
    end when;
    der(x) = -x;
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end ReadByInitialEquation;

  model ReadsInitialSolution "when initial() reads what an initial equation determines, and an initial equation reads it back"
    parameter Real x0 = 3;
    discrete Real a(start = 0);
    Real x;
    Real y;
  initial equation
    x = x0;
    y = a + 1;
  equation
    when initial() then
      a = 4*x;
    end when;
    der(x) = -x;
    der(y) = 0;
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end ReadsInitialSolution;

  model CountsOnce "a = pre(a) + 1 in when initial() counts once: pre(a) is a's start"
    discrete Integer n(start = 10);
    Real x;
  initial equation
    x = n;
  equation
    when initial() then
      n = pre(n) + 1;
    end when;
    der(x) = 0;
    annotation(experiment(StopTime = 1, Interval = 0.5));
  end CountsOnce;
end WhenInitial;
