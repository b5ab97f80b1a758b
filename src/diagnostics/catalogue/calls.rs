//! Catalogue entries of the arguments of calls in equations and bindings (E0460-E0463,
//! spec 12.4.1): named arguments, arguments given twice, missing and surplus arguments.

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0460",
        title: "a named argument that names no input",
        explanation: "A call `f(name = value)` in an equation or a binding names an input the \
                      function does not have (spec 12.4.1). Built-in functions have the \
                      parameter names of the specification (`delay(expr, delayTime, \
                      delayMax)`, `smooth(p, expr)`, `sample(start, interval)`).",
        example: "function area\n  input Real d;\n  output Real a;\nalgorithm\n  \
                  a := 3.14159 * d ^ 2 / 4;\nend area;\n\nmodel A\n  Real x = area(D = 0.01);\n\
                  end A;\n",
        fix: "Use the input's name as the function declares it (names are case-sensitive), \
              or pass the argument by position.",
    },
    Explanation {
        code: "E0461",
        title: "an input given two arguments",
        explanation: "Each input of a function takes one argument (spec 12.4.1): the positional \
                      arguments fill the inputs in declaration order, and a named argument may \
                      not name an input already filled, by position or by an earlier named \
                      argument.",
        example: "function area\n  input Real d;\n  output Real a;\nalgorithm\n  \
                  a := 3.14159 * d ^ 2 / 4;\nend area;\n\nmodel A\n  \
                  Real x = area(0.01, d = 0.02);\nend A;\n",
        fix: "Give the input once: drop the positional argument or the named one.",
    },
    Explanation {
        code: "E0462",
        title: "an input without an argument or a default",
        explanation: "A call gives no argument, positional or named, for an input that has no \
                      default value in the function's declaration (spec 12.4.1). Only inputs \
                      declared with a binding (`input Real dx = 0.1`) may be left out.",
        example: "function cells\n  input Real L;\n  input Real dx = 0.1;\n  output Real n;\n\
                  algorithm\n  n := L / dx;\nend cells;\n\nmodel A\n  \
                  Real x = cells(dx = 0.25);\nend A;\n",
        fix: "Pass the missing input, or give it a default in the function.",
    },
    Explanation {
        code: "E0463",
        title: "more arguments than the function has inputs",
        explanation: "A call in an equation or a binding passes more positional arguments than \
                      the function declares inputs (spec 12.4.1).",
        example: "function twice\n  input Real u;\n  output Real y;\nalgorithm\n  \
                  y := 2 * u;\nend twice;\n\nmodel A\n  Real x = twice(1, 2);\nend A;\n",
        fix: "Remove the extra arguments, or call the function meant.",
    },
];
