within;
package Buses "Expandable connectors (spec 9.1.3): declared elements, and a flow refused"
  expandable connector Bus
    Real speed;
    Real torque;
  end Bus;

  connector Pin
    Real v;
    flow Real i;
  end Pin;

  expandable connector PowerBus "A bus holding a connector with a flow: allowed"
    Pin pin;
  end PowerBus;

  expandable connector BadBus "Declares a flow itself: refused"
    Real v;
    flow Real i;
  end BadBus;

  block Sensor
    output Real y = 2*time;
  end Sensor;

  block Gain
    input Real u;
    output Real y = 3*u;
  end Gain;

  model Declared "Signals through the declared elements of a bus"
    Sensor sensor;
    Gain gain;
    Bus bus;
  equation
    connect(sensor.y, bus.speed);
    connect(bus.speed, gain.u);
    bus.torque = gain.y;
  end Declared;

  model Load "A resistance R to a fixed voltage v0"
    Pin p;
    parameter Real R = 2;
    parameter Real v0 = 0;
  equation
    p.v - v0 = R*p.i;
  end Load;

  model Powered "A pin carried in a bus: its flow sums as any pin's"
    Load r1(v0 = 10), r2(v0 = 0);
    PowerBus bus;
  equation
    connect(r1.p, bus.pin);
    connect(r2.p, bus.pin);
  end Powered;

  model Unused "bus.torque is declared but never connected nor used: not present"
    Sensor sensor;
    Gain gain;
    Bus bus;
  equation
    connect(sensor.y, bus.speed);
    connect(bus.speed, gain.u);
  end Unused;

  model WithFlow
    BadBus bus;
  equation
    bus.v = 1;
  end WithFlow;

  model Augmented "connect adds `extra` to the bus: not supported"
    Sensor sensor;
    Bus bus;
  equation
    connect(sensor.y, bus.extra);
    bus.speed = 1;
    bus.torque = 2;
  end Augmented;
end Buses;
