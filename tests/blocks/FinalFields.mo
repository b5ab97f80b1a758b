// A whole record value (`r = r0`) gives every field r0's value, the final ones too: it is
// no modification of a final field (the MSL's `frictionParameters =
// smpmData.frictionParameters`, whose record has `final parameter tauRef = ...`).
package FinalFields
  record R
    parameter Real a = 1;
    final parameter Real b = 2*a;
  end R;

  model WholeValue
    parameter R r0(a = 3);
    parameter R r = r0;
    Real y = r.b "6";
  end WholeValue;

  model FieldModified "a modifier of the final field itself is still refused"
    parameter R r(b = 1);
    Real y = r.b;
  end FieldModified;
end FinalFields;
