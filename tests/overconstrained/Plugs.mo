// Plugs of m phasor pins (Modelica.Electrical.QuasiStatic.Polyphase style): branches written
// in a for-equation, connects of component arrays in for-equations, and a star point where
// the three phases close three loops of the virtual connection graph.
package Plugs
  record Reference
    Real gamma;
    function equalityConstraint
      input Reference reference1;
      input Reference reference2;
      output Real residue[0];
    algorithm
    end equalityConstraint;
  end Reference;
  connector Pin
    Real vr;
    Real vi;
    flow Real ir;
    flow Real ii;
    Reference reference;
  end Pin;
  connector Plug
    parameter Integer m = 3;
    Pin pin[m];
    Reference reference;
  end Plug;
  model Resistor
    Pin p;
    Pin n;
    parameter Real R = 1;
  equation
    Connections.branch(p.reference, n.reference);
    p.reference.gamma = n.reference.gamma;
    p.vr - n.vr = R * p.ir;
    p.vi - n.vi = R * p.ii;
    p.ir + n.ir = 0;
    p.ii + n.ii = 0;
  end Resistor;
  model Source "Phase k at V (cos, sin)(-2 pi (k - 1) / m) against the star point"
    parameter Integer m = 3;
    parameter Real V = 1;
    parameter Real w = 1;
    Plug plug(m = m);
    Real omega;
  equation
    Connections.root(plug.reference);
    omega = der(plug.reference.gamma);
    omega = w;
    for k in 1:m loop
      Connections.branch(plug.reference, plug.pin[k].reference);
      plug.pin[k].reference.gamma = plug.reference.gamma;
      plug.pin[k].vr = V * cos(-2 * Modelica_pi * (k - 1) / m);
      plug.pin[k].vi = V * sin(-2 * Modelica_pi * (k - 1) / m);
    end for;
  end Source;
  constant Real Modelica_pi = 3.14159265358979;
  model PlugToPins
    parameter Integer m = 3;
    Plug plug(m = m);
    Pin pin[m];
  equation
    for j in 1:m loop
      Connections.branch(plug.reference, pin[j].reference);
      pin[j].reference.gamma = plug.reference.gamma;
      plug.pin[j].vr = pin[j].vr;
      plug.pin[j].vi = pin[j].vi;
      plug.pin[j].ir + pin[j].ir = 0;
      plug.pin[j].ii + pin[j].ii = 0;
    end for;
  end PlugToPins;
  model Ground
    Pin pin;
  equation
    Connections.potentialRoot(pin.reference, 256);
    if Connections.isRoot(pin.reference) then
      pin.reference.gamma = 0;
    end if;
    pin.vr = 0;
    pin.vi = 0;
  end Ground;
  model Star "Three resistors from the phases to a grounded star point"
    parameter Integer m = 3;
    Source source(m = m, V = 2, plug.reference.gamma(start = 0, fixed = true));
    PlugToPins toPins(m = m);
    Resistor r[m](R = {1, 2, 4});
    Ground ground;
  equation
    connect(source.plug, toPins.plug);
    for j in 1:m loop
      connect(toPins.pin[j], r[j].p);
      connect(r[j].n, ground.pin);
    end for;
  end Star;
end Plugs;
