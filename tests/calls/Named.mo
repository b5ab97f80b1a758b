package Named "Named arguments of calls in bindings and equations (spec 12.4.1)"
  function weigh "a + 100 b + 10000 c: each input's place shows in the result"
    input Real a;
    input Real b = 2;
    input Real c = 10;
    output Real y;
  algorithm
    y := a + 100 * b + 10000 * c;
  end weigh;

  model Calls
    Real skipped = weigh(1, c = 3) "b takes its default";
    Real reordered = weigh(c = 3, a = 1, b = 5);
    Real defaults = weigh(1);
    Real named = weigh(a = time);
    Real later;
    Real delayed = delay(time, delayTime = 0.5);
    Real smoothed = smooth(expr = 2 * time, p = 1);
  equation
    later = weigh(b = time, a = 1);
    annotation(experiment(StopTime = 1, Interval = 0.25));
  end Calls;

  model Unknown
    Real x = weigh(1, d = 3);
  end Unknown;

  model Twice
    Real x = weigh(1, a = 3);
  end Twice;

  model TwiceNamed
    Real x = weigh(1, c = 3, c = 4);
  end TwiceNamed;

  model Missing
    Real x = weigh(b = 3);
  end Missing;

  model TooMany
    Real x = weigh(1, 2, 3, 4);
  end TooMany;

  model UnknownBuiltin
    Real x = delay(time, delaytime = 0.5);
  end UnknownBuiltin;
end Named;
