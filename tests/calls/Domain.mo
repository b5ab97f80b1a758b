package Domain "E0441 for arguments computed from parameters as declared"
  model FromParameter
    parameter Real q = -1;
    Real p = sqrt(q);
  end FromParameter;

  model ThroughParameters
    parameter Real area = -2;
    parameter Real d = sqrt(4 * area / 3.14159);
  end ThroughParameters;

  model Guarded "a branch guards the call: accepted"
    parameter Real q = -1;
    Real p = if q > 0 then sqrt(q) else 0;
    annotation(experiment(StopTime = 1, Interval = 0.5));
  end Guarded;

  model Valid
    parameter Real q = 4;
    Real p = sqrt(q) * time;
    annotation(experiment(StopTime = 1, Interval = 0.5));
  end Valid;
end Domain;
