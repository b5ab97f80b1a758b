package Refused "derivative annotations that name no function, or one of the wrong signature"
  function cube
    input Real x;
    output Real y;
  algorithm
    y := x ^ 3;
  end cube;

  function wrongDer "takes no derivative input"
    input Real x;
    output Real dy;
  algorithm
    dy := 3 * x ^ 2;
  end wrongDer;

  function renamedDer "its first input is not named as the function's"
    input Real z;
    input Real dz;
    output Real dy;
  algorithm
    dy := 3 * z ^ 2 * dz;
  end renamedDer;

  function missing
    input Real x;
    output Real y;
  algorithm
    y := x ^ 3;
    annotation(derivative = cubeDerr);
  end missing;

  function wrong
    input Real x;
    output Real y;
  algorithm
    y := x ^ 3;
    annotation(derivative = wrongDer);
  end wrong;

  function renamed
    input Real x;
    output Real y;
  algorithm
    y := x ^ 3;
    annotation(derivative = renamedDer);
  end renamed;

  function notInput
    input Real x;
    output Real y;
  algorithm
    y := x ^ 3;
    annotation(derivative(noDerivative = w) = wrongDer);
  end notInput;

  function badOrder
    input Real x;
    output Real y;
  algorithm
    y := x ^ 3;
    annotation(derivative(order = 0) = wrongDer);
  end badOrder;

  model NoSuchFunction
    Real y = missing(time);
  end NoSuchFunction;

  model NotAFunction
    model M
      Real x;
    end M;
    function f
      input Real x;
      output Real y;
    algorithm
      y := x;
      annotation(derivative = M);
    end f;
    Real y = f(time);
  end NotAFunction;

  model WrongSignature
    Real y = wrong(time);
  end WrongSignature;

  model RenamedInput
    Real y = renamed(time);
  end RenamedInput;

  model NoDerivativeNotAnInput
    Real y = notInput(time);
  end NoDerivativeNotAnInput;

  model BadOrder
    Real y = badOrder(time);
  end BadOrder;
end Refused;
