package EnumArrays "Boolean and enumeration dimensions and subscripts; subscripted package constants"
  type Level = enumeration(Low, Mid, High);
  package Tables
    constant Real c[3] = {1, 2, 3};
    constant Real m[2, 2] = [1, 2; 3, 4];
    constant Level worse[Level, Level] = [Level.Low, Level.Mid, Level.High;
                                          Level.Mid, Level.Mid, Level.High;
                                          Level.High, Level.High, Level.High]
      "The worse of two levels";
  end Tables;

  model TypeDimensions "An array per enumeration literal and per Boolean value"
    Real x[Level] = {1, 2, 3};
    Real b[Boolean] = {5, 6};
    Real y = x[Level.Mid] + b[true];
    Integer n = size(x, 1) + size(b, 1);
  end TypeDimensions;

  model ConstantSubscripts "Elements and slices of package constants, known when compiling"
    Real a = EnumArrays.Tables.c[2];
    Real b = Tables.m[2, 1];
    Real e[2] = Tables.m[1, :];
    Real f[2] = Tables.c[{1, 3}];
  end ConstantSubscripts;

  model VariableSubscripts "Package constants and arrays read with subscripts of the run"
    discrete Integer i(start = 0, fixed = true);
    Real d "c[i]";
    Real r "m[i, 2] of a component matrix";
    Real mm[2, 2] = [10, 20; 30, 40];
  equation
    d = Tables.c[i];
    r = mm[min(i, 2), 2];
    when sample(0, 0.5) then
      i = pre(i) + 1;
    end when;
  end VariableSubscripts;

  model EnumerationTable "A table indexed by two enumeration variables"
    discrete Level u(start = Level.Low, fixed = true);
    parameter Level v = Level.Mid;
    Level w;
    Integer k "The ordinal of the table's element";
  equation
    w = Tables.worse[u, v];
    k = Integer(Tables.worse[u, v]);
    when sample(0, 0.5) then
      u = if pre(u) == Level.Low then Level.Mid else Level.High;
    end when;
  end EnumerationTable;

  model EnumerationRange "A range of enumeration literals, read with a variable subscript"
    constant Level all[:] = Level.Low:Level.High;
    discrete Integer i(start = 0, fixed = true);
    Level z;
  equation
    z = all[i];
    when sample(0, 0.5) then
      i = pre(i) + 1;
    end when;
  end EnumerationRange;

  model BooleanSubscript "A Boolean variable as a subscript"
    Real w[Boolean] = {10, 20};
    Boolean on = time > 0.5;
    Real q = w[on];
  end BooleanSubscript;

  model OutsideTheTable "A constant subscript beyond the package constant's size"
    Real a = Tables.c[4];
  end OutsideTheTable;
  model ForOverAType "A for-equation over an enumeration type: not supported yet"
    Real x[Level];
  equation
    for e in Level loop
      x[e] = 1;
    end for;
  end ForOverAType;
end EnumArrays;
