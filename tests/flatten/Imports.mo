// Constants brought in by qualified and unqualified imports.
package Imp
  package Constants
    constant Real pi = 3.141592653589793;
    constant Real g_n = 9.80665;
  end Constants;
  model M
    import Imp.Constants.pi;
    import Imp.Constants.*;
    parameter Real d = 0.032;
    parameter Real A = pi / 4 * d ^ 2;
    parameter Real w = g_n;
  end M;
end Imp;
