// Records passed by value to functions kept as run-time calls (their bodies loop, so the
// operator-record inliner refuses them): each model's values are computed by hand in
// tests/record_functions.rs.
package Args
  record Orient "like MultiBody's Orientation: a matrix and a vector field"
    Real T[2, 2];
    Real w[2];
  end Orient;

  connector Frame "a connector with a record member, as MultiBody's frames"
    Real r[2];
    Orient R;
    flow Real f[2];
  end Frame;

  record Card "a nested record and an Integer field, as Spice3's model cards"
    Integer n;
    Real k;
    Orient o;
  end Card;

  function resolve "v rotated by R.T: a loop over the rows"
    input Orient R;
    input Real v[2];
    output Real y[2];
  algorithm
    for i in 1:2 loop
      y[i] := R.T[i, 1]*v[1] + R.T[i, 2]*v[2];
    end for;
  end resolve;

  function weighted "the sum of n terms k*w[j]*x, over a nested record's array field"
    input Real x;
    input Card c;
    output Real y;
  algorithm
    y := 0;
    for i in 1:c.n loop
      y := y + c.k*c.o.w[mod(i - 1, 2) + 1]*x;
    end for;
  end weighted;

  function scaled "a record result from a record input"
    input Orient R;
    input Real s;
    output Orient Q;
  protected
    Real m[2, 2];
  algorithm
    for i in 1:2 loop
      for j in 1:2 loop
        m[i, j] := s*R.T[i, j];
      end for;
    end for;
    Q := Orient(T = m, w = {R.w[1] + s, R.w[2] - s});
  end scaled;

  function trace2 "a scalar result, its record given by name"
    input Real g = 1;
    input Orient R;
    output Real y;
  algorithm
    y := 0;
    for i in 1:2 loop
      y := y + g*R.T[i, i];
    end for;
  end trace2;

  model ComponentArgument "a record component as the argument"
    Orient R(T = [1, 2; 3, 4], w = {5, 6});
    Real y[2];
  equation
    y = resolve(R, {time, 1});
  end ComponentArgument;

  model ConnectorArgument "a connector member as the argument"
    Frame frame(R(T = [0, -1; 1, 0], w = {0, 0}));
    Real y[2];
  equation
    frame.r = {time, 2*time};
    y = resolve(frame.R, frame.r);
  end ConnectorArgument;

  model NestedArgument "a nested record and an Integer field"
    Card c(n = 3, k = 2, o(T = [1, 0; 0, 1], w = {1, 10}));
    Real y;
  equation
    y = weighted(time, c);
  end NestedArgument;

  model ConstructorArgument "a constructor call as the argument, given by name"
    Real y;
  equation
    y = trace2(R = Orient(T = [time, 0; 0, 2], w = {0, 0}), g = 3);
  end ConstructorArgument;

  model RecordResult "a record result of a function with a record input"
    Orient R(T = [1, 2; 3, 4], w = {5, 6});
    Orient Q;
  equation
    Q = scaled(R, time);
  end RecordResult;

  model StateThroughCall "der(x) = -T*x through a call taking a record"
    parameter Orient R(T = [0.5, 0; 0, 1], w = {0, 0});
    Real x[2](each fixed = true, start = {1, 1});
  equation
    der(x) = resolve(R, -x);
  end StateThroughCall;

  model WrongRecord "an argument of another record for an Orient input"
    Card c(n = 1, k = 1, o(T = [1, 0; 0, 1], w = {1, 1}));
    Real y[2];
  equation
    y = resolve(c, {1, 1});
  end WrongRecord;
end Args;
