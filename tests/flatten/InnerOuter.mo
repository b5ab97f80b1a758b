// `inner`/`outer`: components refer to the environment declared by an enclosing model.
package InnerOuter
  model Environment
    parameter Real p_amb = 1e5;
    parameter Integer n = 2;
    Real T;
  equation
    T = 293 + time;
  end Environment;
  model Tank
    outer Environment env;
    Real p[env.n];
  equation
    for i in 1:env.n loop
      p[i] = env.p_amb + i * env.T;
    end for;
  end Tank;
  model Group
    Tank a;
    inner Environment env(p_amb = 2e5, n = 1) "Shadows the outer environment";
  end Group;
  model System
    Tank tank;
    Group group;
    inner Environment env(n = 3);
  end System;
  model NoInner
    Tank tank;
  end NoInner;
  model Small
    parameter Real p_amb = 1;
  end Small;
  model Mismatch
    Tank tank;
    inner Small env;
  end Mismatch;
  model Modified
    model Part
      outer Environment env(n = 4);
      Real x = env.T;
    end Part;
    Part part;
    inner Environment env;
  end Modified;
end InnerOuter;
