within;
package InnerOuter "inner/outer (spec 5.4): default inners, inner enumerations and arrays"
  type Mode = enumeration(slow, fast);

  model Env "What the components share"
    parameter Real g = 9.81;
  end Env;

  model User "Reads the shared environment, mode and weights"
    outer Env env;
    outer parameter Mode mode;
    outer parameter Real w[2];
    Real y = env.g*(if mode == Mode.fast then 2 else 1) + w[2];
  end User;

  model Declared "Every inner declared: y = 10*2 + 2"
    inner Env env(g = 10);
    inner parameter Mode mode = Mode.fast;
    inner parameter Real w[2] = {1, 2};
    User u;
  end Declared;

  model DefaultEnv "No inner env: the outer's class is used with its defaults, y = 9.81*1 + 3"
    inner parameter Mode mode = Mode.slow;
    inner parameter Real w[2] = {1, 3};
    User u;
    User v;
  end DefaultEnv;
end InnerOuter;
