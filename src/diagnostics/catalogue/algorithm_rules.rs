//! Catalogue entries of the rules on when-clauses, records and the bounds of `delay` and
//! `sample` checked during instantiation (E0436-E0439, src/instantiate/when_equations.rs
//! and src/instantiate/rules/).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0436",
        title: "an if-equation in a when-clause whose branches assign different variables",
        explanation: "Inside a when-clause an if-equation is allowed when each of its branches \
                      has the form a when-clause allows: `v = expression` (spec 8.3.5). The \
                      when-clause then assigns each such `v` at its events, whichever branch \
                      is taken, so every branch (the `else` one too) must assign the same \
                      variables, each once (spec 8.3.4: the branches of an if-equation on a \
                      condition that is not a parameter have the same equations).",
        example: "model A\n  discrete Real y(start = 0, fixed = true);\n  discrete Real z(start \
                  = 0, fixed = true);\nequation\n  when sample(0, 0.1) then\n    if time > 0.5 \
                  then\n      y = 1;\n    else\n      z = 2;\n    end if;\n  end when;\nend A;\n",
        fix: "Assign the same variables in every branch: a variable that keeps its value in a \
              branch is written `y = pre(y)` there.",
    },
    Explanation {
        code: "E0437",
        title: "an element of a record declared inner or outer",
        explanation: "A record is a collection of values (spec 4.7): its elements may not have \
                      the prefixes `inner` or `outer`, which share a component among the \
                      components of a model. A record's value comes from its declaration or \
                      its binding, not from an enclosing `inner` declaration.",
        example: "record R\n  inner Real g = 1;\nend R;\nmodel A\n  R r;\nend A;\n",
        fix: "Remove the prefix and give the value through a modifier of the record \
              (`R r(g = 9.81)`), or declare the shared component in a model.",
    },
    Explanation {
        code: "E0438",
        title: "time read in a record or connector declaration",
        explanation: "`time` is the independent variable of models and blocks (spec 3.6.7). A \
                      record or connector class describes values that the model using it \
                      gives: its declarations do not read `time`. A model may still bind an \
                      element of its record or connector to an expression of `time`.",
        example: "record R\n  Real t = time;\nend R;\nmodel A\n  R r;\nend A;\n",
        fix: "Give the value where the record is used: `R r(t = time);` in the model.",
    },
    Explanation {
        code: "E0439",
        title: "a bound of delay or sample that is not a parameter expression",
        explanation: "The simulator fixes some arguments of the event and delay operators when \
                      it compiles: the delay time of `delay(e, delayTime)` and the maximum of \
                      `delay(e, delayTime, delayMax)` (the length of the history kept, spec \
                      3.7.4), and both the start and the interval of `sample(start, \
                      interval)` (the time events planned, spec 3.7.5). These are parameter \
                      expressions: literals, parameters and constants, no variable and no \
                      `time`.",
        example: "model A\n  Real x = sin(time);\n  Real d = 0.1 + 0.05 * x;\n  Real y = \
                  delay(x, d);\nend A;\n",
        fix: "Give a varying delay a maximum that is a parameter, `delay(x, d, 0.2)`, and the \
              sample a parameter interval.",
    },
];

/// The purity entry of attribute modifiers (E0495), listed after funcs' E0492-E0494.
pub const PURITY: &[Explanation] = &[Explanation {
    code: "E0495",
    title: "an impure function called in an attribute modifier",
    explanation: "An impure function may be called in the binding of a parameter or a constant, \
                  which is computed once like an initial equation (spec 12.3), but an \
                  attribute such as `start`, `nominal`, `min` or `max` is no binding: it is a \
                  property of the variable that a tool may read at any time, so an impure \
                  call there has no definite value.",
    example: "model A\n  impure function guess\n    output Real y;\n  algorithm\n    y := 1;\n  \
              end guess;\n  Real x(start = guess(), fixed = true);\nequation\n  der(x) = \
              -x;\nend A;\n",
    fix: "Compute the value in a parameter binding, `parameter Real x0 = guess();`, and use \
          it: `Real x(start = x0, fixed = true);`.",
}];
