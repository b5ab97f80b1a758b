//! Catalogue entries of the language rules checked after instantiation (E0431, E0440-E0455): values
//! and their types, restricted classes, names and connections.

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0431",
        title: "an array dimension `:` with no binding",
        explanation: "A `:` in the dimensions of a component says that its size comes from its \
                      binding (spec 10.1): `parameter Real table[:, 2] = [0, 1; 1, 2]` has 2 \
                      rows. A component of a model, block, record or connector with a `:` and \
                      no binding, neither in its declaration nor in a modifier, has no size. \
                      Only the inputs and outputs of functions may leave a `:` open, to take \
                      the size of their argument.",
        example: "model A\n  parameter Real table[:, 2];\nend A;\n",
        fix: "Give the component a binding (`parameter Real table[:, 2] = [0, 0; 1, 1]`), or a \
              modifier where it is used (`A a(table = [0, 0; 1, 1])`), or a fixed size.",
    },
    Explanation {
        code: "E0440",
        title: "an Integer bound to a Real value",
        explanation: "Division `/` and exponentiation `^` give a Real, even of two Integers \
                      (spec 3.4, 10.6): `3 / 2` is 1.5. An Integer variable cannot be bound to \
                      a Real value, so `Integer k = 3 / 2` is an error, not a rounding.",
        example: "model A\n  Integer k = 3 / 2;\nend A;\n",
        fix: "Use `div(3, 2)` for the Integer quotient, `integer(x)` to round down, or declare \
              the variable Real.",
    },
    Explanation {
        code: "E0441",
        title: "a constant argument outside a function's domain",
        explanation: "A built-in function is given an argument made of literals and constants \
                      that lies outside its domain: `sqrt` of a negative number, `log` or \
                      `log10` of a number not above zero, `asin` or `acos` of a number beyond \
                      [-1, 1] (spec 3.7.3). The value is known when compiling, so the model \
                      is refused instead of computing NaN. An argument computed from \
                      parameters is checked with their declared values (`sqrt(p)` with \
                      `parameter Real p = -1`) where the call is always evaluated: not inside \
                      an if-expression or an if- or when-clause, whose condition may guard \
                      it. The declared value counts even when `--set` would change it.",
        example: "model A\n  parameter Real p = sqrt(-1);\nend A;\n",
        fix: "Correct the argument; a value that may legitimately be negative needs a guard \
              (`sqrt(max(x, 0))`).",
    },
    Explanation {
        code: "E0442",
        title: "`sign` or `abs` of a Boolean",
        explanation: "`sign` and `abs` take a Real or an Integer (spec 3.7.1); a Boolean is not \
                      a number in Modelica.",
        example: "model A\n  Real x = sign(true);\nend A;\n",
        fix: "Use an if-expression: `if b then 1 else 0`.",
    },
    Explanation {
        code: "E0443",
        title: "`assert` with a condition that is not a Boolean",
        explanation: "The first argument of `assert(condition, message)` is a Boolean expression \
                      (spec 8.3.7); a number is not true or false.",
        example: "model A\n  Real x = time;\nequation\n  assert(x, \"x is zero\");\nend A;\n",
        fix: "Write the condition as a relation: `assert(x <> 0, ...)` or `assert(x > 0, ...)`.",
    },
    Explanation {
        code: "E0444",
        title: "a constant bound to a parameter or a variable",
        explanation: "A constant's value is known when the model is written (spec 3.8, 4.5): it \
                      may be bound to literals and other constants only, not to a parameter, \
                      a variable or `time`. (A parameter bound to a variable is E0503.)",
        example: "model A\n  parameter Real p = 2;\n  constant Real c = p;\nend A;\n",
        fix: "Declare it a parameter (`parameter Real c = p`), or bind it to constants.",
    },
    Explanation {
        code: "E0445",
        title: "`flow` or `stream` on a variable that is not a Real",
        explanation: "Flow and stream variables are summed and mixed in connection sets; the \
                      prefixes apply to Real variables and their subtypes only (spec 4.5, 9.3).",
        example: "model A\n  connector Port\n    Real p;\n    flow Integer n;\n  end Port;\n  \
                  Port port;\nend A;\n",
        fix: "Declare the flow variable Real.",
    },
    Explanation {
        code: "E0446",
        title: "a record or connector with equations",
        explanation: "Records and connectors hold data only: no equation or algorithm sections, \
                      in their own definition or in their base classes (spec 4.7).",
        example: "model A\n  record R\n    Real a;\n  equation\n    a = 1;\n  end R;\n  R r;\nend A;\n",
        fix: "Bind the field in its declaration (`Real a = 1;`), or make the class a model.",
    },
    Explanation {
        code: "E0447",
        title: "a record or connector with protected elements",
        explanation: "Only public sections are allowed in a record or a connector (spec 4.7): \
                      all of its data is part of its interface.",
        example: "model A\n  record R\n    Real a = 1;\n  protected\n    Real b = 2;\n  end R;\n  \
                  R r;\nend A;\n",
        fix: "Make the elements public, or move them to the model that uses the record.",
    },
    Explanation {
        code: "E0448",
        title: "extends a class of a kind it may not",
        explanation: "Each specialized class may extend only some kinds (spec 7.1.3): a package \
                      extends packages, a function functions, a record records; a model, \
                      block, record or connector extends no package or function. A `class` \
                      goes with any kind.",
        example: "model A\n  package P\n    constant Real k = 2;\n  end P;\n  extends P;\n  \
                  Real x = k;\nend A;\n",
        fix: "Import the package's classes (`import P.*;`) or name them (`P.k`) instead of \
              extending it.",
    },
    Explanation {
        code: "E0449",
        title: "a partial class instantiated",
        explanation: "A class declared `partial` is incomplete by design: it is a base to extend \
                      or the constraint of a replaceable element, and cannot be a component's \
                      class or the model simulated (spec 4.7).",
        example: "model A\n  partial model Base\n    Real x;\n  end Base;\n  Base b;\nend A;\n",
        fix: "Use a class that extends the partial one, or redeclare the component with one.",
    },
    Explanation {
        code: "E0450",
        title: "an element named like a predefined type",
        explanation: "The names of the predefined types `Real`, `Integer`, `Boolean` and \
                      `String` are reserved: no component or class may be declared with one \
                      of them (spec 4.9).",
        example: "model A\n  Real Integer = 1;\nend A;\n",
        fix: "Rename the element.",
    },
    Explanation {
        code: "E0451",
        title: "two elements with the same name",
        explanation: "The components and classes a class declares have distinct names (spec \
                      4.4, 5.6): a name denotes one element. (An element inherited twice \
                      through `extends`, identically, is one element.)",
        example: "model A\n  Real x = 1;\n  Real x = 2;\nend A;\n",
        fix: "Rename one of them.",
    },
    Explanation {
        code: "E0452",
        title: "an enumeration literal written twice",
        explanation: "The literals of an enumeration type are distinct names (spec 4.9.5).",
        example: "model A\n  type Mode = enumeration(off, on, off);\n  Mode m = Mode.on;\nend A;\n",
        fix: "Remove or rename the repeated literal.",
    },
    Explanation {
        code: "E0453",
        title: "`connect` inside a when-equation",
        explanation: "Connections are structure: they hold for the whole simulation and cannot \
                      be switched by an event, so `connect` may not be written inside a \
                      when-equation (spec 8.3.5, 9.1).",
        example: "model A\n  connector Pin\n    Real v;\n    flow Real i;\n  end Pin;\n  model \
                  Ground\n    Pin p;\n  equation\n    p.v = 0;\n  end Ground;\n  Ground g1;\n  \
                  Ground g2;\nequation\n  when time > 1 then\n    connect(g1.p, g2.p);\n  end \
                  when;\nend A;\n",
        fix: "Write the `connect` outside the when-equation; switch the physics with a \
              component (an ideal switch) instead.",
    },
    Explanation {
        code: "E0454",
        title: "two outputs connected together",
        explanation: "A signal has one source: a connection set may hold at most one output of \
                      a component (spec 9.3). Two outputs connected together would each set \
                      the same value. An output connector of a model, fed by one of its \
                      parts, only passes the value on and is not a second source.",
        example: "model A\n  connector RealOutput = output Real;\n  block Constant\n    \
                  parameter Real k = 1;\n    RealOutput y;\n  equation\n    y = k;\n  end \
                  Constant;\n  Constant c1;\n  Constant c2(k = 2);\nequation\n  connect(c1.y, \
                  c2.y);\nend A;\n",
        fix: "Connect each output to inputs only; add the signals with a block (`Add`) if both \
              are meant.",
    },
    Explanation {
        code: "E0455",
        title: "a for-loop over a scalar",
        explanation: "The range of a for-equation, a for-statement or an iterator is a vector \
                      (spec 8.3.2.1, 10.4.2): `1:n`, `{1, 3, 5}`. A scalar such as `n` is not \
                      a range of one element; `1:n` was probably meant.",
        example: "model A\n  parameter Integer n = 3;\n  Real x[n];\nequation\n  for i in n loop\n    \
                  x[i] = i;\n  end for;\nend A;\n",
        fix: "Write the range as a vector: `for i in 1:n loop`.",
    },
];
