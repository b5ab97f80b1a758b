// Whole records: values spread over the fields, record equations expanded fieldwise,
// record constructor calls, arrays of records.
package Records
  record State
    Real p;
    Real q;
  end State;
  record Props
    parameter Real rho = 850;
    parameter Real beta = 1.4e9;
  end Props;
  record Port
    State s;
    Real w[2];
  end Port;
  model System
    parameter Props oil = Props(beta = 1.6e9);
    parameter Props water = Props(998, 2.2e9);
    parameter Props copy = oil;
    parameter Props table[2] = {Props(800), Props(rho = 900)};
    parameter Integer n = integer(copy.rho / 425);
    Real x[n];
    State a;
    State b;
    State c = a;
    State pair[2];
    Port port;
    Port mirror = port;
  equation
    a = State(time, 2 * time);
    b = a;
    pair = {a, b};
    der(x) = fill(1, n);
    port = Port(State(1, time), {oil.rho, water.rho});
  end System;
  model Misfit
    State a;
    Props p;
  equation
    a = p;
  end Misfit;
  model NotARecordValue
    function make
      input Real x;
      output State s;
    algorithm
      s := State(x, x);
    end make;
    State a = make(1);
    State b;
  equation
    b = make(2);
  end NotARecordValue;
end Records;
