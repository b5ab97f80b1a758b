package Derivatives "Functions with derivative annotations (spec 12.7.1) that index reduction differentiates"
  function cube "x^3 by a while loop: the inliner cannot lower it, so the call stays a call"
    input Real x;
    output Real y;
  protected
    Integer i;
  algorithm
    y := 1;
    i := 0;
    while i < 3 loop
      y := y * x;
      i := i + 1;
    end while;
    annotation(derivative = cubeDer);
  end cube;

  function cubeDer
    input Real x;
    input Real dx;
    output Real dy;
  algorithm
    dy := 3 * x ^ 2 * dx;
  end cubeDer;

  model Cube "y = x^3 with der(x) = 1 - z, der(y) = z: x + x^3 = t + 2"
    Real x(start = 1, fixed = true);
    Real y;
    Real z;
  equation
    der(x) = 1 - z;
    der(y) = z;
    y = cube(x);
    annotation(experiment(StopTime = 1));
  end Cube;

  function first "The first element of a vector; its derivative is the second (the adaptors' pattern)"
    input Real u[2];
    input Real dummy;
    output Real s;
  algorithm
    s := u[1];
    annotation(derivative(noDerivative = u) = firstDer);
  end first;

  function firstDer
    input Real u[2];
    input Real dummy;
    input Real dummy_der;
    output Real sd;
  algorithm
    sd := u[2];
  end firstDer;

  model Vector "s = first({sin(t), 3*cos(t)}): der(s) is the annotation's u[2] = 3*cos(t), deliberately not d/dt sin(t)"
    parameter Real m = 2;
    Real s;
    Real v;
    Real F;
  equation
    s = first({sin(time), 3 * cos(time)}, time);
    v = der(s);
    F = m * v;
    annotation(experiment(StopTime = 1));
  end Vector;

  function position "The position from {q, qd, qdd}, with derivatives of order 1 and 2"
    input Real q[3];
    input Real dummy;
    output Real p;
  algorithm
    p := q[1];
    annotation(derivative(noDerivative = q) = positionDer);
  end position;

  function positionDer
    input Real q[3];
    input Real dummy;
    input Real dummy_der;
    output Real pd;
  algorithm
    pd := q[2];
    annotation(derivative(noDerivative = q, order = 2) = positionDer2);
  end positionDer;

  function positionDer2
    input Real q[3];
    input Real dummy;
    input Real dummy_der;
    input Real dummy_der2;
    output Real pdd;
  algorithm
    pdd := q[3];
  end positionDer2;

  model SecondOrder "A mass moved along s = sin(2t): its force is m*a = -4*m*sin(2t), from positionDer2"
    parameter Real m = 3;
    Real s;
    Real v;
    Real F;
  equation
    s = position({sin(2 * time), 2 * cos(2 * time), -4 * sin(2 * time)}, time);
    v = der(s);
    F = m * der(v);
    annotation(experiment(StopTime = 1));
  end SecondOrder;

  function scaled "k*x^2 by a while loop; its derivative holds only while k is constant"
    input Real x;
    input Real k;
    output Real y;
  protected
    Integer i;
  algorithm
    y := k;
    i := 0;
    while i < 2 loop
      y := y * x;
      i := i + 1;
    end while;
    annotation(derivative(zeroDerivative = k) = scaledDer);
  end scaled;

  function scaledDer
    input Real x;
    input Real k;
    input Real dx;
    output Real dy;
  algorithm
    dy := 2 * k * x * dx;
  end scaledDer;

  model ZeroDerivative "y = k*x^2 with k a parameter: der(x) = 1 - z, der(y) = z"
    parameter Real k = 0.5;
    Real x(start = 1, fixed = true);
    Real y;
    Real z;
  equation
    der(x) = 1 - z;
    der(y) = z;
    y = scaled(x, k);
    annotation(experiment(StopTime = 1));
  end ZeroDerivative;

  model ZeroDerivativeVaries "k varies with time: the annotation does not apply, and nothing else differentiates the call"
    Real k = 1 + time;
    Real x(start = 1, fixed = true);
    Real y;
    Real z;
  equation
    der(x) = 1 - z;
    der(y) = z;
    y = scaled(x, k);
    annotation(experiment(StopTime = 1));
  end ZeroDerivativeVaries;

  model Capacitors "Two capacitors made one by the adaptors' pattern, the first with a fixed = true start: (C1 + C2) der(v) = sin(t)"
    parameter Real C1 = 1.1;
    parameter Real C2 = 2.2;
    Real v1(start = 0, fixed = true);
    Real v2(start = 0);
    Real i;
    Real dv;
  equation
    C1 * der(v1) = sin(time) - i;
    dv = der(v1);
    v2 = first({v1, dv}, time);
    i = C2 * der(v2);
    annotation(experiment(StopTime = 1));
  end Capacitors;
end Derivatives;
