// Item 4: `outer` names resolved through several levels of `inner` (spec 5.4), and an
// `outer` component whose class is declared in a package.
package InnerOuterNested
  package Env
    model Settings
      parameter Real g = 9.81;
      parameter Real T = 293;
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
    Integer k = i + j;
    Integer aj = a.j;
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
    inner Env.Settings settings(g = 10);
    inner Env.Settings settings2(T = 300);
    Mass mass;
  equation
    assert(a.ij == 210, "a sees the outer i and its own j");
    assert(a.b.k == 210, "b's i is Top.i, its j is a.j");
    assert(a.b.aj == 200, "b's outer a is Top.a");
    assert(mass.f == 20, "the settings from the package class");
    assert(mass.t == 300, "the second settings");
  end Top;
  model NoOuterI
    inner A a;
  end NoOuterI;
end InnerOuterNested;
