//! Catalogue entries of instantiation: conditional components, redeclarations, inner/outer
//! (E0415-E0426), an element of an expandable connector that nothing adds (E0427) and
//! the size limits (E0430).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0415",
        title: "disabled conditional component used",
        explanation: "A component declared with a condition (`Resistor r if use_r;`) does not exist \
                  when its condition is false. `connect` equations that reach it are removed with \
                  it (spec 4.4.5); any other use of it, in an equation or a binding, has nothing \
                  to refer to.",
        example: "model A\n  model R\n    Real y;\n  equation\n    y = 1;\n  end R;\n  parameter Boolean \
              b = false;\n  R r if b;\n  Real x;\nequation\n  x = r.y;\nend A;\n",
        fix: "Put the equation under the same condition (`if b then x = r.y; else x = 0; end if;`), \
          or connect to the component instead.",
    },
    Explanation {
        code: "E0416",
        title: "redeclared class lacks an element of the constraint",
        explanation: "A redeclaration replaces a replaceable class or component by another class, \
                      which must offer every public element of the constraining class: the class \
                      after `constrainedby`, or else the originally declared one (spec 7.3.2). The \
                      message names the first element missing.",
        example: "model A\n  model Base\n    Real p;\n  end Base;\n  model Bare\n    Real q = 1;\n  \
                  end Bare;\n  model Holder\n    replaceable Base b constrainedby Base;\n  end Holder;\n  \
                  Holder h(redeclare Bare b);\nend A;\n",
        fix: "Redeclare with a class that extends the constraining class, or add the missing element.",
    },
    Explanation {
        code: "E0417",
        title: "final redeclaration redeclared again",
        explanation: "`redeclare final` fixes the choice of class: no modifier further out may \
                      redeclare the element again.",
        example: "model A\n  model V\n    Real p = 1;\n  end V;\n  model W\n    Real p = 2;\n  end W;\n  \
                  model Holder\n    replaceable model M = V;\n    M m;\n  end Holder;\n  model Fixed\n    \
                  Holder h(redeclare final model M = W);\n  end Fixed;\n  Fixed f(h(redeclare model M = \
                  V));\nend A;\n",
        fix: "Remove the outer redeclaration, or drop `final` where the element is redeclared first.",
    },
    Explanation {
        code: "E0418",
        title: "element is not replaceable",
        explanation: "Only a class or component declared `replaceable` (or redeclared `replaceable`) \
                      may be redeclared.",
        example: "model A\n  model V\n    Real p = 1;\n  end V;\n  model W\n    Real p = 2;\n  end W;\n  \
                  model Holder\n    model M = V;\n    M m;\n  end Holder;\n  Holder h(redeclare model M = \
                  W);\nend A;\n",
        fix: "Declare the element `replaceable` in its class.",
    },
    Explanation {
        code: "E0419",
        title: "`outer` component without `inner`",
        explanation: "An `outer` component creates no instance of its own: it refers to the \
                      component of the same name declared `inner` in the nearest enclosing model \
                      (spec 5.4). None of the enclosing models declares one, and the outer's \
                      class is partial, so none can be added in its place (an outer of a class \
                      that can be instantiated gets a default one, with the warning E0473).",
        example: "model A\n  partial model Env\n    parameter Real T = 293;\n  end Env;\n  model \
                  Part\n    \
                  outer Env env;\n    Real x = env.T;\n  end Part;\n  Part part;\nend A;\n",
        fix: "Declare `inner Env env;` in the model that holds the components sharing it.",
    },
    Explanation {
        code: "E0420",
        title: "`inner` component does not fit its `outer`",
        explanation: "The class of the `inner` component must have every public element of the \
                      class the `outer` component is declared with; the message names the first \
                      one missing.",
        example: "model A\n  model Env\n    parameter Real T = 293;\n  end Env;\n  model Small\n    \
                  parameter Real p = 1;\n  end Small;\n  model Part\n    outer Env env;\n  end Part;\n  \
                  inner Small env;\n  Part part;\nend A;\n",
        fix: "Declare the `inner` component with the `outer`'s class or one that extends it.",
    },
    Explanation {
        code: "E0421",
        title: "`outer` component modified",
        explanation: "An `outer` component takes everything from its `inner` component, so it may \
                      not have modifiers of its own.",
        example: "model A\n  model Env\n    parameter Real T = 293;\n  end Env;\n  model Part\n    \
                  outer Env env(T = 300);\n  end Part;\n  inner Env env;\n  Part part;\nend A;\n",
        fix: "Modify the `inner` component instead.",
    },
    Explanation {
        code: "E0422",
        title: "protected element used from outside",
        explanation: "An element declared in a `protected` section is visible inside its class and \
                      in the classes that extend it, but cannot be reached by dot notation from \
                      anywhere else (spec 4.1): `A.B` where `B` is a protected class of `A`.",
        example: "model A\n  package Lib\n  protected\n    model Helper\n      Real y = 1;\n    \
                  end Helper;\n  end Lib;\n  Lib.Helper h;\nend A;\n",
        fix: "Declare the element public, or use it from a class that extends its class.",
    },
    Explanation {
        code: "E0423",
        title: "wrong argument of a conversion or a `Connections` operator",
        explanation: "`Integer(e)` gives the ordinal of an enumeration value (spec 4.9.5.2); \
                      `String(x)` the text of a Real, Integer, Boolean or enumeration value \
                      (spec 3.7.1). `Integer` of a Real is `integer(x)` (or `floor`), not a \
                      conversion. The `Connections` operators take components: \
                      `Connections.branch(a.R, b.R)`, `Connections.root(a.R)` (spec 9.4).",
        example: "model A\n  Real x = 2.5;\n  Integer k;\nequation\n  k = Integer(x);\nend A;\n",
        fix: "Pass an enumeration value to `Integer`, or use `integer(x)` for a Real.",
    },
    Explanation {
        code: "E0424",
        title: "class extending a predefined type declares components",
        explanation: "A class that extends `Real`, `Integer`, `Boolean` or `String` (`type Angle \
                      extends Real(unit = \"rad\"); end Angle;`) is a value of that type: it may \
                      hold functions such as `equalityConstraint` and constants, but no \
                      components (spec 4.9).",
        example: "model A\n  type Bad\n    extends Real;\n    Real extra;\n  end Bad;\n  Bad b = 1;\nend A;\n",
        fix: "Make it a record or model with a `Real` component instead.",
    },
    Explanation {
        code: "E0425",
        title: "not a function",
        explanation: "A call `a.f(x)` looks `f` up in the class of component `a` (spec 5.3.2); the \
                      name found there is a component, not a function.",
        example: "model A\n  model Part\n    parameter Real k = 2;\n  end Part;\n  Part p;\n  Real y = p.k(1);\nend A;\n",
        fix: "Call a function of the class, or use the component without parentheses.",
    },
    Explanation {
        code: "E0426",
        title: "wrong graph of overdetermined connectors",
        explanation: "Connectors holding an overdetermined type or record (one that declares \
                      `equalityConstraint`, such as a reference angle or an orientation) form a \
                      graph: `connect` is an optional edge, `Connections.branch` a required one. \
                      Each connected part needs a root: its `Connections.root`s, else the \
                      `Connections.potentialRoot` of lowest priority (spec 9.4); a part that \
                      reaches a connector of the model itself may get its root from outside. \
                      From the roots a spanning tree is grown; a `connect` left out of it gives \
                      `equalityConstraint` in place of equal records. There is no such tree when \
                      two definite roots are joined by branches alone or branches close a loop. \
                      `Connections.rooted(a)` needs `a` in a `Connections.branch`.",
        example: "model A\n  type Angle\n    extends Real;\n    function equalityConstraint\n      \
                  input Angle a;\n      input Angle b;\n      output Real residue[0];\n    \
                  algorithm\n    end equalityConstraint;\n  end Angle;\n  connector Plug\n    \
                  Real v;\n    flow Real i;\n    Angle theta;\n  end Plug;\n  model Line\n    \
                  Plug a;\n    Plug b;\n  equation\n    Connections.branch(a.theta, b.theta);\n    \
                  a.theta = b.theta;\n    a.v = b.v;\n    a.i + b.i = 0;\n  end Line;\n  \
                  Line line;\nend A;\n",
        fix: "Give each connected set a root: `Connections.root` where the record is set (a \
              source), `Connections.potentialRoot` where it may be (a ground).",
    },
    Explanation {
        code: "E0427",
        title: "an element of an expandable connector that nothing adds",
        explanation: "An expandable connector (a bus) has the elements it declares and those that \
                      a `connect` adds: `connect(sensor.y, bus.speed)` gives `bus.speed`, and every \
                      bus joined to that one by `connect` has it too (spec 9.1.3). An equation \
                      that reads an element no declaration and no `connect` of its connection set \
                      gives has nothing to read.",
        example: "model A\n  expandable connector Bus\n  end Bus;\n  Bus bus;\n  Real z;\nequation\n  \
                  z = bus.speed;\nend A;\n",
        fix: "Connect a signal to the element (`connect(sensor.y, bus.speed)`), declare it in the \
              bus, or correct its name.",
    },
    Explanation {
        code: "E0430",
        title: "an array or a model too large",
        explanation: "hydrosim expands arrays into scalars and components into instances. One array declaration may have at most 1,000,000 elements and a model at most 5,000,000 instances; beyond that the memory would run out before the model is flattened.",
        example: "model A \"a pipe cut into a billion segments\"\n  parameter Integer n = 1000000000;\n  Real p[n](each start = 1e5, each fixed = true);\nequation\n  der(p) = -p;\nend A;\n",
        fix: "Use fewer elements (a wave line through `delay()` instead of a fine discretisation), or split the study into smaller models.",
    },
];
