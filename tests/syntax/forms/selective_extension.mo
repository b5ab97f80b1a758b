// Covers: selective model extension in an extends clause: `break name` and
// `break connect(a.p, b.p)` mixed with ordinary modifications, and `= break` removing an
// inherited binding. (The `break` deselections are MCP-0032: confirmed in the 3.7-dev
// specification text, possibly not in 3.6; the grammar of hydrosim accepts them.)
package SelectiveExtension "Removing inherited components and connections"
  connector Port
    Real p;
    flow Real q;
  end Port;

  model Resistor
    parameter Real R "Resistance in Pa.s/m3";
    Port p;
    Port n;
  equation
    p.p - n.p = R*p.q;
    p.q + n.q = 0;
  end Resistor;

  model Circuit "Two resistors in series"
    parameter Real R = 1e9;
    Port a;
    Port b;
    Resistor r1(R = R);
    Resistor r2(R = R);
  equation
    connect(a, r1.p);
    connect(r1.n, r2.p);
    connect(r2.n, b);
  end Circuit;

  model Bypassed "Circuit with the second resistor removed"
    extends Circuit(break r2, break connect(r1.n, r2.p), R = 5e8, break connect(r2.n, b));
  equation
    connect(r1.n, b);
  end Bypassed;

  model Unset "Circuit whose resistance must be given by the user"
    extends Circuit(R = break);
  end Unset;
end SelectiveExtension;
