//! Catalogue entries of instantiation: names, types, modifiers, shapes and balance
//! (E0401-E0414).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0401",
        title: "no such class",
        explanation: "The class given to `hydrosim flatten` or `simulate` (or with `--model`) is neither in the file nor on the library path (`--lib`, `MODELICAPATH`, the built-in library). The same code is reported when a file defines several classes and none is chosen with `--model`.",
        example: "",
        fix: "Check the spelling and the full name (`Package.Model`); add the library's directory with `--lib`.",
    },
    Explanation {
        code: "E0402",
        title: "unknown name",
        explanation: "A name in an equation, binding, type or extends clause is not a component of the class, a constant of an enclosing package, `time`, or a class on the library path. Close names are suggested.",
        example: "model A\n  Real pressure;\nequation\n  der(presure) = 1;\nend A;\n",
        fix: "Correct the name as suggested, or declare the component.",
    },
    Explanation {
        code: "E0403",
        title: "modifier of an element that does not exist",
        explanation: "A modification `(k = 2)` names an element the class does not have (or an attribute the type does not have).",
        example: "model A\n  model Part\n    parameter Real k = 1;\n    Real y;\n  equation\n    y = k;\n  end Part;\n  Part part(kk = 2);\nend A;\n",
        fix: "Use the element's name as declared in the class, as suggested.",
    },
    Explanation {
        code: "E0404",
        title: "not a type",
        explanation: "A component is declared with a name that denotes a function or something else that is not a type.",
        example: "model A\n  function orificeFlow\n    input Real dp;\n    output Real q;\n  algorithm\n    q := 1e-7 * dp;\n  end orificeFlow;\n  orificeFlow q;\nend A;\n",
        fix: "Declare the component with a model, block, connector, record or type.",
    },
    Explanation {
        code: "E0405",
        title: "not supported yet",
        explanation: "The construct is valid Modelica that hydrosim does not handle yet (the message names it). hydrosim reports it rather than misreading the model.",
        example: "model A\n  Real x;\nalgorithm\n  x := 0;\n  while x < 1 loop\n    x := x + 0.5;\n  end while;\nend A;\n",
        fix: "Rewrite the model without the construct for now.",
    },
    Explanation {
        code: "E0406",
        title: "value must be known when compiling",
        explanation: "Array sizes, for-ranges, conditions of conditional components and subscripts fix the structure of the model and must be computable from literals, parameters and constants.",
        example: "model A\n  parameter Real n = 2.5;\n  Real x[n];\nequation\n  x = {1, 2};\nend A;\n",
        fix: "Make the value an Integer parameter or constant.",
    },
    Explanation {
        code: "E0407",
        title: "shapes do not fit",
        explanation: "The two sides of an equation, the operands of an operator, or two connectors have different array sizes or structures; the message gives both.",
        example: "model A\n  Real a[3];\n  Real b[2];\nequation\n  a = b;\n  der(b) = {1, 2};\nend A;\n",
        fix: "Make the sizes agree, or equate element by element.",
    },
    Explanation {
        code: "E0408",
        title: "not a connector",
        explanation: "`connect` joins connectors (instances of `connector` classes).",
        example: "model A\n  connector Port\n    Real p;\n    flow Real q;\n  end Port;\n  model Orifice\n    Port a;\n    Port b;\n  equation\n    a.q + b.q = 0;\n    a.q = 1e-9 * (a.p - b.p);\n  end Orifice;\n  Orifice o1;\n  Orifice o2;\nequation\n  connect(o1, o2.a);\nend A;\n",
        fix: "Connect the component's ports, not the component.",
    },
    Explanation {
        code: "E0409",
        title: "class extends itself",
        explanation: "A class inherits from itself, directly or through other classes.",
        example: r#"model Orifice
  extends Restriction;
end Orifice;

model Restriction
  extends Orifice;
  Real dp;
end Restriction;
"#,
        fix: "Break the cycle of `extends` clauses.",
    },
    Explanation {
        code: "E0410",
        title: "components nest too deeply",
        explanation: "Components nest more than 64 levels deep, usually because a class contains a component of its own class.",
        example: "model A\n  A a;\nend A;\n",
        fix: "Remove the component that repeats its enclosing class.",
    },
    Explanation {
        code: "E0411",
        title: "the model is not balanced",
        explanation: "A model needs as many equations as unknowns (continuous and discrete variables without a binding). The message gives both counts, the variables that appear in no equation and, by Modelica's locally balanced rule (spec 4.7), the deepest components whose own equations do not match their own unknowns (counting one equation per flow variable of their connectors and per input, which come from outside).",
        example: "model A\n  Real x;\n  Real y;\nequation\n  der(x) = -x;\nend A;\n",
        fix: "Add the missing equations, or bind the variables that should be parameters.",
    },
    Explanation {
        code: "E0412",
        title: "evaluation failed (reported with the evaluator's code)",
        explanation: "A value needed when compiling could not be computed. Such failures are reported with the evaluator's own code, E0301-E0340, which says why (a division by zero, a wrong type, an assertion in a function...); E0412 itself is no longer shown.",
        example: "",
        fix: "See the E03xx code in the message: `hydrosim explain E0312`.",
    },
    Explanation {
        code: "E0413",
        title: "parameter bindings depend on each other",
        explanation: "Parameters whose values need each other can never be evaluated: `n = m + 1; m = n`.",
        example: "model A\n  parameter Integer n = m + 1;\n  parameter Integer m = n;\n  Real x[n];\nequation\n  der(x) = {1};\nend A;\n",
        fix: "Give one of them a value that does not depend on the others.",
    },
    Explanation {
        code: "E0414",
        title: "final element modified",
        explanation: "An element declared `final`, or given a value with `final` in a modification or a type definition, keeps that value; a modifier further out may not change it.",
        example: "model A\n  type Pressure = Real(final unit = \"Pa\");\n  Pressure p(unit = \"bar\");\nequation\n  p = 1e5;\nend A;\n",
        fix: "Remove the modification, or drop `final` where the element is defined.",
    },
];
