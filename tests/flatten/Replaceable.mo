// Replaceable classes and their redeclarations, as the hydraulic library uses them.
package Replaceable
  partial model Base "What every volume model offers"
    parameter Real V = 1;
    Real p;
  end Base;
  model Vol
    extends Base;
  equation
    der(p) = 1 / V;
  end Vol;
  model Stiff
    extends Base;
    parameter Real k = 10;
  equation
    der(p) = k / V;
  end Stiff;
  model Bare "Lacks `p` of Base"
    parameter Real V = 1;
    Real q;
  equation
    der(q) = 1;
  end Bare;
  record Props
    parameter Real rho = 850;
  end Props;
  record Water
    extends Props(rho = 998);
    parameter Real nu = 1e-6;
  end Water;
  function lin
    input Real x;
    output Real y;
  algorithm
    y := x;
  end lin;
  function sq
    input Real x;
    output Real y;
  algorithm
    y := x * x;
  end sq;
  model Tank
    replaceable model M = Vol constrainedby Base;
    replaceable record P = Props;
    replaceable function f = lin;
    M vol(V = 2);
    P props;
    Real y;
  equation
    y = f(vol.p) * props.rho;
  end Tank;
  model InModifier
    Tank tank(redeclare model M = Stiff(k = 5), redeclare record P = Water,
      redeclare function f = sq);
  end InModifier;
  model InExtends
    extends Tank(redeclare model M = Stiff);
  end InExtends;
  model AsElement
    extends Tank;
    redeclare model M = Stiff(k = 3);
  end AsElement;
  model Replaceable2
    Tank tank(redeclare replaceable model M = Stiff);
  end Replaceable2;
  model FinalInner
    Tank tank(redeclare final model M = Stiff);
  end FinalInner;
  model FinalAgain
    extends FinalInner(tank(redeclare model M = Vol));
  end FinalAgain;
  model Incompatible
    Tank tank(redeclare model M = Bare);
  end Incompatible;
  model Fixed
    model M = Vol;
    M vol;
  end Fixed;
  model NotReplaceable
    Fixed fixed(redeclare model M = Stiff);
  end NotReplaceable;
  model Holder
    replaceable Vol vol constrainedby Base;
  end Holder;
  model ComponentElement "A component redeclared as an element of a derived class"
    extends Holder;
    redeclare Stiff vol(k = 7);
  end ComponentElement;
  model ComponentIncompatible
    Holder h(redeclare Bare vol);
  end ComponentIncompatible;
  model NoSuchComponent
    Holder h(redeclare Stiff tank);
  end NoSuchComponent;
  model RedeclaredOnce "`redeclare` without `replaceable` ends the chain"
    Tank tank(redeclare model M = Stiff);
  end RedeclaredOnce;
  model RedeclaredTwice
    extends RedeclaredOnce(tank(redeclare model M = Vol));
  end RedeclaredTwice;
  model ReplaceableTwice
    extends Replaceable2(tank(redeclare model M = Vol));
  end ReplaceableTwice;
end Replaceable;
