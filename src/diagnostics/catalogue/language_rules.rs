//! Catalogue entries of the language rules on imports, protected elements, names and
//! connections checked after instantiation (E0482-E0490, src/instantiate/rules/).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0482",
        title: "a name found through two unqualified imports",
        explanation: "A simple name is looked up among the class's elements, then its \
                      qualified imports, then the public elements of the packages it imports \
                      with `import P.*;`. It is an error if that last step finds the name in \
                      more than one package (spec 5.3.1): which one is meant is not written \
                      anywhere. Two unqualified imports are fine as long as the names used \
                      are in only one of them.",
        example: "package P\n  constant Real x = 1;\nend P;\npackage Q\n  constant Real x = 2;\n\
                  end Q;\nmodel A\n  import P.*;\n  import Q.*;\n  Real y = x;\nend A;\n",
        fix: "Import the name itself (`import P.x;`, a qualified import comes before the \
              unqualified ones) or write it in full (`P.x`).",
    },
    Explanation {
        code: "E0483",
        title: "an import name given twice or taken by an element",
        explanation: "A qualified import `import A.B.C;` gives the name `C`, a renaming import \
                      `import D = A.B.C;` the name `D`. Two qualified imports of one class \
                      shall not give the same name (spec 13.2.2), and an element the class \
                      declares with that name would be found first (spec 5.3.1), so the \
                      import could never be used.",
        example: "package P\n  constant Real x = 1;\nend P;\npackage Q\n  constant Real x = 2;\n\
                  end Q;\nmodel A\n  import P;\n  import P = Q;\n  Real y = P.x;\nend A;\n",
        fix: "Give one of the imports another name (`import Q2 = Q;`), or remove the import \
              that the element hides.",
    },
    Explanation {
        code: "E0484",
        title: "an import from a class that is not a package",
        explanation: "One can import only from packages (spec 13.2.1, 13.2.2): in \
                      `import A.B.C;`, `import D = A.B.C;` and `import A.B.*;`, `A.B` must be \
                      a package. A model, block, record, connector or function is not one, \
                      even when the class imported is declared inside it. (`import A;` \
                      imports a top-level class of any kind.)",
        example: "model Outer\n  model B\n    Real x = 1;\n  end B;\nend Outer;\nmodel A\n  \
                  import Outer.B;\n  B b;\nend A;\n",
        fix: "Move the class into a package, or refer to it by its full name without an \
              import.",
    },
    Explanation {
        code: "E0485",
        title: "an import of a protected element",
        explanation: "The protected elements of a package are not reachable from outside it \
                      (spec 4.1), and imports are no way around that: an import names a \
                      public element of a package (spec 5.3.1).",
        example: "package P\n  constant Real x = 2;\nprotected\n  constant Real y = 3;\nend P;\n\
                  model A\n  import P.y;\n  Real z = y;\nend A;\n",
        fix: "Make the element public, or use a public one.",
    },
    Explanation {
        code: "E0486",
        title: "a causal connector variable connected to a non-causal one",
        explanation: "`connect` matches the variables of two connectors by name; an `input` \
                      or `output` variable may only be matched with another `input` or \
                      `output` variable (spec 9.3). A causal signal joined to a physical \
                      potential has no defined meaning.",
        example: "connector C1\n  input Real x;\nend C1;\nconnector C2\n  Real x;\nend C2;\n\
                  model A\n  C1 a;\n  C2 b;\nequation\n  connect(a, b);\n  a.x = time;\n\
                  end A;\n",
        fix: "Declare the two variables with a causality both (an input fed by an output), \
              or neither.",
    },
    Explanation {
        code: "E0487",
        title: "a parameter or constant connected to a variable of another variability",
        explanation: "In a `connect` the matched variables may be parameters only if both are \
                      parameters, and constants only if both are constants (spec 9.3); for \
                      those no connection equation is made (their values are meant to \
                      agree). A parameter matched with a time-varying variable would leave \
                      the variable without its equation.",
        example: "connector C1\n  parameter Real k = 1;\n  Real e;\n  flow Real f;\nend C1;\n\
                  connector C2\n  Real k;\n  Real e;\n  flow Real f;\nend C2;\nmodel A\n  \
                  C1 a;\n  C2 b;\nequation\n  connect(a, b);\n  a.e = 1;\nend A;\n",
        fix: "Give the two connectors the same variability for the variable: both \
              `parameter`, both `constant` or neither.",
    },
    Explanation {
        code: "E0488",
        title: "an input of the class connected to another signal source",
        explanation: "A connection set of `input`/`output` variables holds at most one source \
                      of the signal: one output of a component inside, or one public input \
                      connector of the class itself, whose value comes from outside (spec \
                      9.3). An input connector of the class connected to an output of one \
                      of its parts (or to another input of the class) gets two values. Two \
                      outputs of parts are E0454.",
        example: "connector RealInput = input Real;\nconnector RealOutput = output Real;\n\
                  block Source\n  RealOutput y = time;\nend Source;\nmodel A\n  RealInput u;\n  \
                  Source s;\nequation\n  connect(u, s.y);\nend A;\n",
        fix: "Remove one of the sources: feed the input from outside, or use the part's \
              output, not both.",
    },
    Explanation {
        code: "E0489",
        title: "a protected element modified or redeclared from outside",
        explanation: "A protected element of a class is not part of its interface: it may \
                      be modified only on its own declaration and in an `extends` clause of a \
                      class extending it, not inside a component (spec 4.1); it may not be \
                      redeclared from outside; and a redeclaration in a class extending it \
                      keeps it protected, as one of a public element keeps it public (spec \
                      7.3.3). `B b(x = 2)` with `x` protected in `B` is an error; \
                      `extends B(x = 2)` is not.",
        example: "model B\n  Real y = x;\nprotected\n  parameter Real x = 1;\nend B;\nmodel A\n  \
                  B b(x = 2);\nend A;\n",
        fix: "Make the element public if it is meant to be set from outside, or modify it in \
              a class that extends its class.",
    },
    Explanation {
        code: "E0490",
        title: "a component named like the first part of its type",
        explanation: "Components and classes share one namespace (spec 5.3.2): in `P.Q P;` \
                      the lookup of the type name `P.Q` in the class finds the component `P` \
                      itself, not the package `P`. The same holds for any component declared \
                      or inherited in the class whose name is the first part of a type name \
                      used there.",
        example: "package P\n  model Q\n    Real v = 1;\n  end Q;\nend P;\nmodel A\n  P.Q P;\n\
                  end A;\n",
        fix: "Rename the component, or write the type name from the top level: `.P.Q P;` \
              (spec 5.3.3).",
    },
];
