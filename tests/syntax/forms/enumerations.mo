// Covers: enumeration types with descriptions and annotations on literals, a description and
// an annotation on the type, the open `enumeration(:)` on replaceable types, its
// redeclaration by a modification, enumeration literals in expressions and `when`.
package Enumerations "Enumeration types of the converter"
  type SwitchingMode = enumeration(
      Signed "kappa in [-1, 1], rests at zero",
      Complementary "V_P and V_T alternate every period",
      Off) "Actuation of the converter valves" annotation(Evaluate = true);

  type ValveState = enumeration(closed "Spool in the overlap", opening, open annotation(__hydrosim_color = "green"), closing);

  model Converter
    replaceable type Fluid = enumeration(:) "Given by the user of the model";
    parameter SwitchingMode mode = SwitchingMode.Signed;
    discrete ValveState state(start = ValveState.closed, fixed = true);
    Boolean complementary = mode == SwitchingMode.Complementary;
  equation
    when sample(0, 0.01) then
      state = if pre(state) == ValveState.closed then ValveState.opening else ValveState.closed;
    end when;
  end Converter;

  model Rig
    Converter hbc(redeclare type Fluid = enumeration(mineralOil, water "HFA fluid"), mode = SwitchingMode.Complementary);
  end Rig;
end Enumerations;
