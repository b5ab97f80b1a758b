// A redeclared component of an extends clause modified by a parameter the extending class
// declares after the extends (spec 4.4.1, 7.3): the condition of a conditional component
// inside it reads that parameter (the pattern of SM_PermanentMagnet's thermalPort).
package RedeclaredModifier
  model PortBase
    parameter Integer m = 1;
  end PortBase;

  model PortWithCage
    extends PortBase;
    parameter Boolean useCage = true;
    Real cage = 2 if useCage;
    Real magnet = 3;
  end PortWithCage;

  model PartialMachine
    replaceable PortBase port;
  end PartialMachine;

  model Machine
    extends PartialMachine(redeclare PortWithCage port(final useCage = useCage));
    parameter Boolean useCage = false;
  end Machine;

  model WithCage
    Machine machine(useCage = true);
  end WithCage;
end RedeclaredModifier;
