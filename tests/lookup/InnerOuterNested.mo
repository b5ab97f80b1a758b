// Item 4: `outer` names resolved through several levels of `inner` (spec 5.4), and an
// `outer` component whose class is declared in a package.
package InnerOuterNested
  package Env
    model Settings
      parameter Real g = 9.81;
      parameter Real T = 293;
      parameter Integer n = 1;
      function twice
        input Real x;
        output Real y;
      algorithm
        y := 2 * x;
      end twice;
    end Settings;
  end Env;
  model A
    outer constant Integer i;
    inner constant Integer j = 100;
    B b;
    Integer ij = i + j;
  end A;
  model B
    outer constant Integer i;
    outer constant Integer j;
    outer A a;
    outer Env.Settings settings "declared in Top after `inner A a`";
    Integer k = i + j;
    Integer aj = a.j;
    Real u[settings.n];
    Real g2 = settings.twice(settings.g);
  equation
    for m in 1:settings.n loop
      u[m] = m;
    end for;
  end B;
  model Mass
    outer Env.Settings settings;
    outer InnerOuterNested.Env.Settings settings2;
    parameter Real m = 2;
    Real f = m * settings.g;
    Real t = settings2.T;
  end Mass;
  model Top
    inner constant Integer i = 10;
    inner A a(j = 200);
    inner Env.Settings settings(g = 10, n = 3);
    inner Env.Settings settings2(T = 300);
    Mass mass;
  equation
    assert(a.ij == 210, "a sees the outer i and its own j");
    assert(a.b.k == 210, "b's i is Top.i, its j is a.j");
    assert(a.b.aj == 200, "b's outer a is Top.a");
    assert(mass.f == 20, "the settings from the package class");
    assert(mass.t == 300, "the second settings");
    assert(a.b.u[3] == 3, "the array sized by the outer settings");
    assert(a.b.g2 == 20, "a function called through the outer component");
  end Top;
  model NoOuterI
    inner A a;
  end NoOuterI;
end InnerOuterNested;
