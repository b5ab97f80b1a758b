//! Catalogue entries of functions' `derivative` annotations (spec 12.7.1), checked when the
//! model is instantiated (E0456-E0459).

use super::Explanation;

pub static ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0456",
        title: "a derivative annotation that names no function",
        explanation: "`annotation(derivative = f_der)` on a function names the function that \
                      computes its derivative (spec 12.7.1); index reduction calls it when it \
                      differentiates a call that it cannot differentiate itself. The name is \
                      looked up from the function that writes the annotation, and must be a \
                      function.",
        example: "model A\n  function f\n    input Real x;\n    output Real y;\n  algorithm\n    \
                  y := x ^ 3;\n    annotation(derivative = f_derr);\n  end f;\n  function f_der\n    \
                  input Real x;\n    input Real dx;\n    output Real dy;\n  algorithm\n    dy := 3 * \
                  x ^ 2 * dx;\n  end f_der;\n  Real y = f(time);\nend A;\n",
        fix: "Correct the name, or declare the derivative function next to the function.",
    },
    Explanation {
        code: "E0457",
        title: "a derivative function with the wrong inputs or outputs",
        explanation: "The function a `derivative` annotation names takes first the inputs of \
                      the function it differentiates (the same names, in the same order), then \
                      one derivative for each Real input that `noDerivative` and \
                      `zeroDerivative` do not exclude, in order; its outputs are the \
                      derivatives of the outputs (spec 12.7.1). A derivative of order n + 1 \
                      (`derivative(order = n + 1)` on the nth derivative) takes the inputs of \
                      the nth derivative followed by their next derivatives.",
        example: "model A\n  function f\n    input Real x;\n    output Real y;\n  algorithm\n    \
                  y := x ^ 3;\n    annotation(derivative = f_der);\n  end f;\n  function f_der\n    \
                  input Real x;\n    output Real dy;\n  algorithm\n    dy := 3 * x ^ 2;\n  end \
                  f_der;\n  Real y = f(time);\nend A;\n",
        fix: "Give the derivative function the inputs `x, dx` (the function's inputs, then \
              their derivatives): `dy := 3 * x ^ 2 * dx`.",
    },
    Explanation {
        code: "E0458",
        title: "`noDerivative` or `zeroDerivative` of something that is not an input",
        explanation: "`derivative(noDerivative = u) = f_der` excludes the input `u` from the \
                      derivatives the derivative function takes; `zeroDerivative = k` does so \
                      for an input whose derivative must be zero where the annotation is used \
                      (spec 12.7.1). Each names an input of the function that writes the \
                      annotation.",
        example: "model A\n  function f\n    input Real x;\n    input Real k;\n    output Real \
                  y;\n  algorithm\n    y := k * x;\n    annotation(derivative(zeroDerivative = \
                  kk) = f_der);\n  end f;\n  function f_der\n    input Real x;\n    input Real \
                  k;\n    input Real dx;\n    output Real dy;\n  algorithm\n    dy := k * dx;\n  \
                  end f_der;\n  Real y = f(time, 2);\nend A;\n",
        fix: "Name an input of the function.",
    },
    Explanation {
        code: "E0459",
        title: "a derivative annotation of the wrong form",
        explanation: "A `derivative` annotation is `derivative = name` or `derivative(order = \
                      n, noDerivative = x, zeroDerivative = y) = name` (spec 12.7.1): its value \
                      is the name of a function and its order a positive Integer literal.",
        example: "model A\n  function f\n    input Real x;\n    output Real y;\n  algorithm\n    \
                  y := x ^ 3;\n    annotation(derivative(order = 0) = f_der);\n  end f;\n  \
                  function f_der\n    input Real x;\n    input Real dx;\n    output Real dy;\n  \
                  algorithm\n    dy := 3 * x ^ 2 * dx;\n  end f_der;\n  Real y = f(time);\nend \
                  A;\n",
        fix: "Write `order = 1` (the default, which may be left out) or the derivative's \
              order, and name a function.",
    },
];
