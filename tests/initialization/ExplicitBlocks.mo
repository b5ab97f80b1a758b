package ExplicitBlocks
  "Initial equations of the form v = f(known) (issue 11): evaluated, not solved by Newton,
  so an Integer unknown is never given a non-integer trial value."
  function oddOf "accepts an Integer only (a Real argument is an error)"
    input Integer k;
    output Integer y;
  algorithm
    y := 2 * k + 1;
  end oddOf;

  function halves "an Integer in, an array of two Integers out"
    input Integer k;
    output Integer y[2];
  algorithm
    y := {div(k, 2), k - div(k, 2)};
  end halves;

  model IntegerSeed "GlobalSeed's pattern: seed, then a function of the seed"
    parameter Integer fixedSeed = 67867967;
    final parameter Integer seed(fixed = false);
    final parameter Integer id(fixed = false);
    Real x(start = 0, fixed = true);
  initial equation
    seed = fixedSeed;
    id = oddOf(seed);
  equation
    der(x) = id;
  end IntegerSeed;

  model DiscreteState "PartialNoise's pattern: pre(state) from a function of the seed"
    parameter Integer fixedSeed = 1001;
    final parameter Integer localSeed(fixed = false);
    Integer state[2];
    discrete Real r;
  initial equation
    localSeed = fixedSeed;
    pre(state) = halves(localSeed);
    r = oddOf(pre(state[1])) / 10;
  equation
    when sample(0.5, 0.5) then
      state = halves(pre(state[1]) + pre(state[2]) + 1);
      r = oddOf(pre(state[1])) / 10;
    end when;
  end DiscreteState;

  model Reversed "f(known) = v written the other way round, and a Real one"
    parameter Real p(fixed = false);
    parameter Integer k(fixed = false);
    Real x(start = 0, fixed = true);
  initial equation
    3 = k;
    oddOf(k) / 3 + 1e-17 = p;
  equation
    der(x) = p;
  end Reversed;
end ExplicitBlocks;
