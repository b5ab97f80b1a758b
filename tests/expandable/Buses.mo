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

  model Augmented "connect adds `extra` to the bus (spec 9.1.3), a gain reads it"
    Sensor sensor;
    Gain gain;
    Bus bus;
  equation
    connect(sensor.y, bus.extra);
    connect(bus.extra, gain.u);
  end Augmented;

  model Reader "Reads an element its bus does not declare: added by the connects outside"
    Bus bus;
    Real z;
  equation
    z = 5*bus.extra;
  end Reader;

  model ReadElsewhere "bus.extra added by connect, read in the equation of another component"
    Sensor sensor;
    Reader reader;
    Bus bus;
  equation
    connect(sensor.y, bus.extra);
    connect(bus, reader.bus);
  end ReadElsewhere;

  block Sensors
    output Real y[3] = {time, 2*time, 3*time};
  end Sensors;

  model ArrayReader
    Bus bus;
    Real z;
  equation
    z = bus.arr[2] + bus.arr[3];
  end ArrayReader;

  model AddedArray "connect adds the array `arr` with the sizes of what it is connected to"
    Sensors sensors;
    ArrayReader reader;
    Bus bus;
  equation
    connect(sensors.y, bus.arr);
    connect(bus, reader.bus);
  end AddedArray;

  model AddedIndexed "connect adds `v[2]`: `v` becomes an array of 2, `v[1]` not present"
    Sensor sensor;
    Gain gain;
    Bus bus;
  equation
    connect(sensor.y, bus.v[2]);
    connect(bus.v[2], gain.u);
  end AddedIndexed;

  model BusToBus "an element added to one bus is in the other too"
    Sensor sensor;
    Gain gain;
    Bus b1, b2;
  equation
    connect(sensor.y, b1.x);
    connect(b1, b2);
    connect(b2.x, gain.u);
  end BusToBus;

  expandable connector Outer
    Bus sub;
  end Outer;

  model Nested "connect adds `extra` to the sub-bus `bus.sub`"
    Sensor sensor;
    Gain gain;
    Outer bus;
  equation
    connect(sensor.y, bus.sub.extra);
    connect(bus.sub.extra, gain.u);
  end Nested;

  model ReadMissing "`bus.nothing` is read, but no connect adds it: refused"
    Sensor sensor;
    Bus bus;
    Real z;
  equation
    connect(sensor.y, bus.speed);
    z = bus.nothing;
  end ReadMissing;
  model Driver "bus.cmd is fed inside: an output of the driver (spec 9.1.3)"
    Bus bus;
    Sensor sensor;
  equation
    connect(sensor.y, bus.cmd);
  end Driver;

  model Consumer "bus.cmd feeds a gain inside: an input of the consumer"
    Bus bus;
    Gain gain;
  equation
    connect(bus.cmd, gain.u);
  end Consumer;

  model Deduced "the buses of two parts joined: cmd flows from the driver to the consumer"
    Driver driver;
    Consumer consumer;
  equation
    connect(driver.bus, consumer.bus);
  end Deduced;

  model TwoDrivers "two parts both drive bus.cmd: two sources in one set, refused"
    Driver d1, d2;
    Consumer consumer;
  equation
    connect(d1.bus, d2.bus);
    connect(d2.bus, consumer.bus);
  end TwoDrivers;
end Buses;
