//! Catalogue entries of class extends (`redeclare model extends M ... end M;`, spec 7.3.1)
//! and of calls of the functions it completes, checked when the model is instantiated
//! (E0470-E0472), the warning of a default `inner` (spec 5.4, E0473) and that of an `inner
//! outer` at the top of the model (E0428, listed with the instantiation's inner/outer).

use super::Explanation;

pub static ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0470",
        title: "a class extends of a class that no base class holds",
        explanation: "`redeclare model extends M ... end M;` (also `function`, `package`, \
                      `record`, `block`, `connector`) in a class C extends the class `M` that C \
                      inherits from one of its base classes, adds its elements and replaces it \
                      for every component of type `M` (spec 7.3.1). It needs such a class: no \
                      base class of C holding `M` (a misspelt name, a missing `extends`) leaves \
                      nothing to extend.",
        example: "model A\n  replaceable model B\n    Real x = 1;\n  end B;\n  B b;\nend A;\nmodel \
                  C\n  extends A;\n  redeclare model extends D\n    Real y = 2;\n  end D;\nend C;\n",
        fix: "Name the replaceable class of the base (`redeclare model extends B`), or add the \
              `extends` of the class that holds it.",
    },
    Explanation {
        code: "E0471",
        title: "a class extends of a class that is not replaceable",
        explanation: "A class extends redeclares the class it extends (spec 7.3.1), and only a \
                      class declared `replaceable` may be redeclared (spec 7.3). A class extends \
                      written without `replaceable` (`redeclare model extends M`) is itself not \
                      replaceable: a class extending its class cannot extend `M` again.",
        example: "model A\n  model B\n    Real x = 1;\n  end B;\n  B b;\nend A;\nmodel C\n  \
                  extends A;\n  redeclare model extends B\n    Real y = 2;\n  end B;\nend C;\n",
        fix: "Declare the class `replaceable model B` in the base class (or `redeclare \
              replaceable model extends B` in a class extends that is extended again).",
    },
    Explanation {
        code: "E0472",
        title: "a call of a partial function",
        explanation: "A partial class cannot be instantiated, and a partial function cannot be \
                      called (spec 4.7, 12.1): it declares what a function must take and give, \
                      and a redeclaration (`redeclare function extends density ... end \
                      density;` in a medium package, the package then given with `redeclare \
                      package Medium = Oil`) completes it. A model that calls \
                      `Medium.density(p)` while its `Medium` is still the partial one has no \
                      function to call.",
        example: "package P\n  replaceable partial function f\n    input Real u;\n    output Real \
                  y;\n  end f;\nend P;\nmodel A\n  Real y = P.f(time);\nend A;\n",
        fix: "Call the function of a package that completes it (`redeclare function extends f \
              algorithm y := 2 * u; end f;`), or give the model's replaceable package one.",
    },
    Explanation {
        code: "E0473",
        title: "a warning: an `outer` without `inner`, given a default one",
        explanation: "An `outer` component refers to the `inner` component of the same name in an \
                      enclosing instance (spec 5.4). When no enclosing instance declares one and \
                      the outer's class can be instantiated (it is not partial), the outer's \
                      declaration is added as an `inner` at the top of the model, with the \
                      default values of its class, and this warning names it; the model is \
                      accepted. An `outer` of a partial class without `inner` stays an error \
                      (E0419).",
        example: "model Env\n  parameter Real g = 9.81;\nend Env;\nmodel User\n  outer Env env;\n  \
                  Real y = env.g;\nend User;\n",
        fix: "Declare the inner component in the model (`inner Env env(g = 9.81);`) to say which \
              values it has.",
    },
];

/// The warning of an `inner outer` component at the top of the model (spec 5.4).
pub static INNER_OUTER: &[Explanation] = &[Explanation {
    code: "E0428",
    title: "a warning: an `inner outer` component at the top of the model",
    explanation: "An element declared `inner outer` is two declarations of one name (spec \
                  5.4): an `inner` for the components below it, and an `outer` that the \
                  names written beside it reach, referring to the `inner` of an enclosing \
                  instance. In the model simulated itself there is no enclosing instance, \
                  so the element is an `inner` only: its own names reach it, with the \
                  modifiers written on it, and this warning says so; the model is accepted.",
    example: "model Stage\n  model Env\n    parameter Real g = 9.81;\n  end Env;\n  inner outer \
              Env env(g = 3);\n  Real y = env.g;\nend Stage;\n",
    fix: "Use the class as a component of a model that declares the `inner` one (`inner Env \
          env; Stage stage;`).",
}];
