package TopLevelInputs "the balance check with the inputs of the class itself given (spec 4.7)"
  connector RealInput = input Real;
  block Gain "balanced: the input comes from whoever uses the block"
    input Real u;
    output Real y;
  equation
    y = 2*u;
  end Gain;
  block GainOnConnector "balanced: the input is inside one of its own connectors"
    RealInput u;
    output Real y;
  equation
    y = 2*u;
  end GainOnConnector;
  block MissingOutput "not balanced: the second output has no equation"
    input Real u;
    output Real y;
    output Real z;
  equation
    y = 2*u;
  end MissingOutput;
  model Used "the inputs of a component are not given: its user binds them"
    Gain g;
  equation
    g.u = time;
  end Used;
end TopLevelInputs;
