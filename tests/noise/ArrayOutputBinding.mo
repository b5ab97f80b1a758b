model ArrayOutputBinding
  "ActuatorWithNoise's ToSpacePhasor: array parameters bound to a call with an array output"
  function orientation "the form of Polyphase.Functions.symmetricOrientation"
    input Integer m;
    output Real phi[m];
  algorithm
    if mod(m, 2) == 0 then
      for k in 1:m loop
        phi[k] := (k - 1) / m;
      end for;
    else
      phi := {(k - 1) * 2 / m for k in 1:m};
    end if;
  end orientation;
  parameter Integer m = 3;
  parameter Real phi[m] = orientation(m);
  parameter Real psi[4] = orientation(4);
  Real a[m] = phi;
  Real b[4] = psi;
  Real x(start = 0, fixed = true);
equation
  der(x) = phi[3] + psi[4];
end ArrayOutputBinding;
