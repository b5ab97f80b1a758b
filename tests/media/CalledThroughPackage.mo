// Functions of a medium package called through a package that extends it (spec 5.3,
// 7.3.1): the inputs a `redeclare function extends` inherits, and the constants a function
// inherited from the base package reads, which are the calling package's (its extends
// modifier sets them).
package CalledThroughPackage
  partial package Base
    constant Real R = 1;
    replaceable record State
      Real p;
      Real T;
    end State;
    replaceable partial function density
      input State state;
      output Real d;
    end density;
    function pressureTimesR "Written in Base, reads R: called as Gas.pressureTimesR it reads Gas.R"
      input State state;
      output Real y;
    algorithm
      y := state.p * R;
    end pressureTimesR;
    function scaled "A function without records, called at run time"
      input Real x;
      output Real y;
    algorithm
      y := x * R;
    end scaled;
    function twice "Calls scaled by a simple name: through Gas it is Gas.scaled"
      input Real x;
      output Real y;
    algorithm
      y := 2 * scaled(x);
    end twice;
  end Base;

  package Gas
    extends Base(R = 287);
    redeclare function extends density
    algorithm
      d := state.p / (R * state.T);
    end density;
  end Gas;

  package Other
    extends Base(R = 5);
  end Other;

  model Calls
    package Medium = Gas;
    Medium.State s(p = 1e5 * (1 + time), T = 300);
    Real d = Medium.density(s);
    Real pR = Medium.pressureTimesR(s);
    Real gasScaled = Medium.scaled(2);
    Real otherScaled = Other.scaled(2);
    Real baseScaled = Base.scaled(2);
  end Calls;

  model Replaced "The medium a component's replaceable package is redeclared to"
    replaceable package Medium = Base;
    Medium.State s(p = 2e5, T = 350);
    Real d = Medium.density(s);
    Real y = Medium.scaled(time);
  end Replaced;

  model TwiceThroughGas "twice through one package: its callee reads that package's R"
    Real y = Gas.twice(time);
  end TwiceThroughGas;

  model TwiceThroughTwo "twice through Gas and Other: refused (E0405), not one of them silently"
    Real g = Gas.twice(time);
    Real o = Other.twice(time);
  end TwiceThroughTwo;

  model UsesReplaced
    Replaced gas(redeclare package Medium = Gas);
  end UsesReplaced;
end CalledThroughPackage;
