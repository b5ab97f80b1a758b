within;
package Decay "A class extends adding an equation and a modifier (spec 7.3.1)"
  model Base
    replaceable model Tank "First-order decay of x"
      parameter Real k = 1;
      Real x(start = 1, fixed = true);
    equation
      der(x) = -k*x;
    end Tank;
    Tank tank;
  end Base;

  model Extended "Faster decay (k = 2) and an added variable y = 3 x"
    extends Base;
    redeclare model extends Tank(k = 2)
      Real y;
    equation
      y = 3*x;
    end Tank;
    Tank second "A second component of the extended class";
  end Extended;

  model Again "A class extends of a class extends (replaceable again)"
    extends Base;
    redeclare replaceable model extends Tank(k = 2)
      Real y = 3*x;
    end Tank;
  end Again;

  model Twice "Extends Again and extends its Tank once more"
    extends Again;
    redeclare model extends Tank
      Real z = y + x;
    end Tank;
  end Twice;
end Decay;
