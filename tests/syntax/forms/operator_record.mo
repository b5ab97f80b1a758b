// Covers: `operator record`; `operator` classes holding functions; `operator function`;
// `encapsulated` on operators; Q-identifier operator names ('constructor', '+', '-', '0');
// an algorithm section that holds only the class annotation; operator overloading used in
// a model.
operator record FlowState "Pressure and flow as one value, with arithmetic"
  Real p "Pressure in Pa";
  Real q "Volume flow rate in m3/s";

  encapsulated operator 'constructor' "Constructors"
    function fromValues "From pressure and flow"
      import FlowState;
      input Real p;
      input Real q = 0 "No flow by default";
      output FlowState result(p = p, q = q);
    algorithm
      annotation(Inline = true);
    end fromValues;
  end 'constructor';

  encapsulated operator function '+' "Parallel branches: same pressure, added flows"
    import FlowState;
    input FlowState a;
    input FlowState b;
    output FlowState result;
  algorithm
    result := FlowState(a.p, a.q + b.q);
    annotation(Inline = true);
  end '+';

  encapsulated operator '-'
    function negate "Unary minus"
      import FlowState;
      input FlowState a;
      output FlowState result;
    algorithm
      result := FlowState(-a.p, -a.q);
    end negate;

    function subtract "Binary minus"
      import FlowState;
      input FlowState a;
      input FlowState b;
      output FlowState result;
    algorithm
      result := FlowState(a.p - b.p, a.q - b.q);
    end subtract;
  end '-';

  encapsulated operator function '0' "Zero element"
    import FlowState;
    output FlowState result;
  algorithm
    result := FlowState(0, 0);
  end '0';
end FlowState;

model Branches "Uses the overloaded operators"
  FlowState a = FlowState(1e5, 1e-4);
  FlowState b = FlowState(1e5, 2e-4);
  FlowState total = a + b;
  FlowState back = -total;
end Branches;
