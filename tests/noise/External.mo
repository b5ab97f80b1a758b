// The random number generators of ModelicaRandom (Modelica.Math.Random), called through
// external "C" clauses as the MSL declares them, and getInstanceName() (spec 3.7.4).
package External
  function random128 "As Modelica.Math.Random.Generators.Xorshift128plus.random"
    input Integer stateIn[4];
    output Real result;
    output Integer stateOut[4];
    external "C" ModelicaRandom_xorshift128plus(stateIn, stateOut, result);
  end random128;

  model OneDraw
    Real r;
    Integer s[4];
  equation
    (r, s) = random128({1, 2, 3, 4});
  end OneDraw;

  model Sampled "Three draws at t = 0, 0.1, 0.2, each from the state the last one left"
    discrete Integer state[4](start = {1, 2, 3, 4}, each fixed = true);
    discrete Real r(start = 0, fixed = true);
  equation
    when sample(0, 0.1) then
      (r, state) = random128(pre(state));
    end when;
  end Sampled;

  function len
    input String s;
    output Integer n;
    external "C" n = ModelicaStrings_length(s);
  end len;

  model Controller
    Integer n;
  equation
    n = len(getInstanceName());
  end Controller;

  model Engine
    Controller controller;
  end Engine;

  model Vehicle
    Engine engine;
    Integer n;
  equation
    n = len(getInstanceName());
  end Vehicle;
  function automatic "As Modelica.Math.Random.Utilities.automaticGlobalSeed"
    input Real dummy = 0;
    output Integer seed;
    external "C" seed = ModelicaRandom_automaticGlobalSeed(dummy);
  end automatic;

  model SeedChain "The initialization of Modelica.Blocks.Noise.GlobalSeed and PartialNoise"
    parameter Boolean useAutomatic = false;
    parameter Integer fixedSeed = 5;
    final parameter Integer seed(fixed = false);
    parameter Integer actual = if fixedSeed > 0 then seed else 0;
    final parameter Integer localSeed(fixed = false);
    Real y;
  initial equation
    seed = if useAutomatic then automatic() else fixedSeed;
    localSeed = len(getInstanceName());
  equation
    y = actual + localSeed;
  end SeedChain;
end External;
