// An external function is refused with its name: hydrosim never runs external code.
model ExternalFunction
  function valveCharacteristic
    input Real y;
    output Real a;
  external "C" a = valve_area(y);
  end valveCharacteristic;
  Real area = valveCharacteristic(time);
end ExternalFunction;
