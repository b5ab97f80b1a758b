within;
package Values "Record values (spec 12.6, 10.4): function calls, if-expressions, constructors"
  record R
    Real a;
    Real b;
  end R;

  record D "A record with a default"
    Real a;
    Real b = 2;
  end D;

  record Outer
    R r;
    Real c;
  end Outer;

  function make "A record made by a function"
    input Real x;
    output R y;
  algorithm
    y := R(a = x, b = 2 * x);
  end make;

  function nest "A nested record made by a function"
    input Real x;
    output Outer o;
  algorithm
    o.r := R(x, x + 1);
    o.c := 3 * x;
  end nest;

  function twice "A scalar function"
    input Real x;
    output Real y = 2 * x;
  end twice;

  model CallBinding "Bindings from calls of functions returning records"
    R r = make(time);
    Outer o = nest(time + 1);
    annotation(experiment(StopTime = 1, Interval = 0.25));
  end CallBinding;

  model CallEquation "Equations between a record and a call returning one"
    R r;
    Outer o;
  equation
    r = make(2 * time);
    o = nest(time);
    annotation(experiment(StopTime = 1, Interval = 0.25));
  end CallEquation;

  model IfRecords "If-expressions of records, in a binding and an equation"
    parameter Boolean high = false;
    R r1 = R(1, 10);
    R r2(a = 3, b = 30);
    R r = if high then r1 else r2;
    R s;
    R t = if time < 0.5 then R(5, 50) else make(time);
    D d = if time < 0.5 then D(1) else D(b = 4, a = 3);
  equation
    s = if time < 0.5 then r1 else r2;
    annotation(experiment(StopTime = 1, Interval = 0.25));
  end IfRecords;

  model ParameterRecord "A parameter record from a function fixes an array size"
    parameter R p = make(3);
    parameter Integer n = integer(p.b);
    Real x[n] = fill(p.a, n);
    annotation(experiment(StopTime = 1, Interval = 0.5));
  end ParameterRecord;

  model FieldsDiffer "Invalid: a record of type R equated with an Outer"
    R r;
  equation
    r = nest(time);
  end FieldsDiffer;

  model RecordAsScalar "Invalid: a function's record output used as a Real"
    Real y = make(time);
  end RecordAsScalar;
end Values;
