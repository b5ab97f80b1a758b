within;
package Tables "External table objects (spec 12.9.7) built the way the Modelica Standard Library builds them"
  type Smoothness = enumeration(
      LinearSegments,
      ContinuousDerivative,
      ConstantSegments);
  type Extrapolation = enumeration(
      HoldLastPoint,
      LastTwoPoints,
      Periodic,
      NoExtrapolation);

  class Table1D "A 1-D table object, its data given in the model"
    extends ExternalObject;
    function constructor
      input String tableName;
      input String fileName;
      input Real table[:, :];
      input Integer columns[:];
      input Smoothness smoothness;
      input Extrapolation extrapolation = Extrapolation.LastTwoPoints;
      input Boolean verboseRead = true;
      output Table1D tableID;
    external "C" tableID = ModelicaStandardTables_CombiTable1D_init2(fileName, tableName,
      table, size(table, 1), size(table, 2), columns, size(columns, 1), smoothness,
      extrapolation, verboseRead);
    end constructor;

    function destructor
      input Table1D tableID;
    external "C" ModelicaStandardTables_CombiTable1D_close(tableID);
    end destructor;
  end Table1D;

  function value "The interpolated value of column icol at u"
    input Table1D tableID;
    input Integer icol;
    input Real u;
    output Real y;
  external "C" y = ModelicaStandardTables_CombiTable1D_getValue(tableID, icol, u);
  end value;

  function uMax
    input Table1D tableID;
    output Real u;
  external "C" u = ModelicaStandardTables_CombiTable1D_maximumAbscissa(tableID);
  end uMax;

  function close "An external function of tables that hydrosim does not lower"
    input Table1D tableID;
    output Real r;
  external "C" r = ModelicaStandardTables_CombiTable1D_read(tableID);
  end close;

  model Linear "Two columns, linear segments, extrapolated through the last two points"
    parameter Real data[:, :] = [0, 1, 10; 1, 3, 20; 3, 4, 0];
    final parameter Table1D tab = Table1D("NoName", "NoName", data, {2, 3},
      Smoothness.LinearSegments, Extrapolation.LastTwoPoints, false);
    Real u = 6 * time - 1;
    Real y1 = value(tab, 1, u);
    Real y2;
    Real top = uMax(tab);
  equation
    for i in 2:2 loop
      y2 = value(tab, i, u);
    end for;
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end Linear;

  model Constant "Constant segments, the first and last points held outside"
    parameter Real data[:, :] = [0, 1; 1, 3; 3, 4];
    final parameter Table1D tab = Table1D(tableName = "NoName", fileName = "NoName",
      table = data, columns = {2}, smoothness = Smoothness.ConstantSegments,
      extrapolation = Extrapolation.HoldLastPoint);
    Real u = 6 * time - 1;
    Real y = value(tab, 1, u);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end Constant;

  model OneRow "A table of one row is a constant"
    final parameter Table1D tab = Table1D("NoName", "NoName", [0, 7], {2},
      Smoothness.LinearSegments);
    Real y = value(tab, 1, time);
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end OneRow;

  model Friction "A mass sliding against a Coulomb friction force read from a table"
    parameter Real m = 2;
    parameter Real v0 = 3;
    final parameter Table1D tab = Table1D("NoName", "NoName", [0, 4; 1, 4], {2},
      Smoothness.LinearSegments, Extrapolation.HoldLastPoint);
    Real v(start = v0, fixed = true);
  equation
    m * der(v) = -value(tab, 1, v);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end Friction;

  model FromFile "Invalid here: hydrosim reads no table files"
    final parameter Table1D tab = Table1D("tab1", "data.txt", [0, 1; 1, 2], {2},
      Smoothness.LinearSegments);
    Real y = value(tab, 1, time);
  end FromFile;

  model BadColumn "Invalid: column 3 of a table of two columns"
    final parameter Table1D tab = Table1D("NoName", "NoName", [0, 1; 1, 2], {3},
      Smoothness.LinearSegments);
    Real y = value(tab, 1, time);
  end BadColumn;

  model NotIncreasing "Invalid: the abscissa values must increase strictly"
    final parameter Table1D tab = Table1D("NoName", "NoName", [0, 1; 0, 2], {2},
      Smoothness.LinearSegments);
    Real y = value(tab, 1, time);
  end NotIncreasing;

  model Spline "An Akima spline (ContinuousDerivative) through three points"
    final parameter Table1D tab = Table1D("NoName", "NoName", [0, 1; 1, 2; 2, 0], {2},
      Smoothness.ContinuousDerivative);
    Real y = value(tab, 1, time);
  end Spline;

  model OtherFunction "Valid, but calls an external table function hydrosim does not implement"
    final parameter Table1D tab = Table1D("NoName", "NoName", [0, 1; 1, 2], {2},
      Smoothness.LinearSegments);
    Real y = close(tab);
  end OtherFunction;
end Tables;
