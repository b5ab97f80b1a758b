package RedeclaredSource "a redeclared component keeps the modifiers of the declaration it replaces (spec 7.3.2)"
  // The pattern of the library's Electrical.Analog.Interfaces.VoltageSource and its
  // TrapezoidVoltage: the original declaration passes startTime on, the redeclaration
  // gives only its own parameters.
  model Src
    parameter Real startTime = 0;
    Real y = if time < startTime then 0 else 1;
  end Src;
  model Trap
    extends Src;
    parameter Real width = 1;
  end Trap;
  model Source
    parameter Real startTime = 0;
    replaceable Src signalSource(final startTime = startTime);
  end Source;
  model TrapSource
    extends Source(redeclare Trap signalSource(final width = 2));
  end TrapSource;
  model Test
    TrapSource s(startTime = 0.5);
    annotation(experiment(StopTime = 1, Interval = 0.25));
  end Test;
end RedeclaredSource;
