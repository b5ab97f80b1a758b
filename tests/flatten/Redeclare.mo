// A replaceable valve characteristic redeclared from outside: the redeclared type is used,
// the original declaration's modifiers are dropped, the outer ones still apply.
package Redeclare
  partial model Characteristic
    Real a "Relative opening";
    Real k "Flow coefficient";
  end Characteristic;
  model Linear
    extends Characteristic;
  equation
    k = a;
  end Linear;
  model Quadratic
    extends Characteristic;
    parameter Real gain = 1;
  equation
    k = gain * a ^ 2;
  end Quadratic;
  model Valve
    replaceable Linear characteristic constrainedby Characteristic;
    Real y;
  equation
    characteristic.a = time;
    y = characteristic.k;
  end Valve;
  model System
    Valve valve(redeclare Quadratic characteristic(gain = 2));
  end System;
end Redeclare;
