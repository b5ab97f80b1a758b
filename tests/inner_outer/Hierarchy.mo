within;
package Hierarchy "inner outer components and connections through an outer (spec 5.4)"
  model Env "What the components below share"
    parameter Real g = 1;
  end Env;

  model Leaf "Reads the nearest env"
    outer Env env;
    Real y = env.g;
  end Leaf;

  model Stage "An inner outer env: twice the enclosing one's g for the leaves below"
    inner outer Env env(g = 2*env.g) "the modifier's env is the outer one";
    Leaf leaf;
    Real own = env.g "the outer env: local names reach the outer part";
  end Stage;

  model Stages "Two levels: g = 3 at the top, 6 in stage, 12 in stage.sub"
    model Outer
      extends Stage;
      Stage sub;
    end Outer;
    inner Env env(g = 3);
    Leaf top;
    Outer stage;
  end Stages;

  model WithoutInner "No inner env: a default one (g = 1) at the top, 2 inside the stage"
    Stage stage;
  end WithoutInner;

  connector Pin
    Real v;
    flow Real i;
  end Pin;

  model Supply "A 10 V source whose pin the loads share"
    Pin p;
    Real delivered = -p.i "the current leaving the pin";
  equation
    p.v = 10;
  end Supply;

  model Resistor
    parameter Real R;
    Pin p;
  equation
    p.i = p.v/R;
  end Resistor;

  model Load "A resistor connected to the shared supply through the outer"
    outer Supply supply;
    parameter Real R;
    Resistor r(R = R);
  equation
    connect(r.p, supply.p);
  end Load;

  model Loads "Two loads on one supply: 10/5 + 10/10 = 3 A delivered"
    inner Supply supply;
    Load a(R = 5);
    Load b(R = 10);
  end Loads;

  model StagedLoads "The load in the rack reaches its inner part (5 A), the other the top supply (1 A)"
    model Rack
      inner outer Supply supply;
      Load c(R = 2);
    end Rack;
    inner Supply supply;
    Load a(R = 10);
    Rack rack;
  end StagedLoads;
end Hierarchy;
