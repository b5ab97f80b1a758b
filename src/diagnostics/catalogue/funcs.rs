//! Catalogue entries of functions (spec 12): the MSL's string and stream C functions run
//! natively (E0341), purity (E0492, E0493) and `inverse` annotations (E0494).

use super::Explanation;

/// The evaluator's entry (E0341), listed after the other E03xx.
pub static EVALUATION: &[Explanation] = &[Explanation {
    code: "E0341",
    title: "a C function of the MSL's string or stream library failed",
    explanation: "hydrosim runs the C functions of `ModelicaStrings` (length, substring, \
                      compare, the scanners, hashString) and the text-stream functions of \
                      `ModelicaInternal` (print, countLines, readLine, readFile) natively, with \
                      the behaviour the Modelica Standard Library documents. Such a call failed: \
                      a file that cannot be read or written, an argument of the wrong type, a \
                      start index below 1.",
    example: "model A\n  impure function countLines\n    input String fileName;\n    output \
                  Integer numberOfLines;\n  external \"C\" numberOfLines = \
                  ModelicaInternal_countLines(fileName);\n  end countLines;\n  Real \
                  x[countLines(\"no/such/dir/missing.txt\")];\nend A;\n",
    fix: "Name a file that exists (paths are relative to the directory hydrosim runs in), \
              or give the function the arguments its declaration asks for.",
}];

/// Instantiation's entries (E0492-E0494), listed after the tables' E048x.
pub static INSTANTIATION: &[Explanation] = &[
    Explanation {
        code: "E0492",
        title: "a pure function calls an impure function",
        explanation: "A function declared `pure` promises that its outputs depend only on its \
                      inputs, so it may be evaluated once, or as often as a solver wants (spec \
                      12.3). It may not call an `impure` function, except inside `pure(...)`, \
                      which states that the call may be treated as pure. (A function without a \
                      prefix that calls an impure one is not refused: the Modelica Standard \
                      Library writes such functions, and tools take them as impure.)",
        example: "model A\n  impure function next\n    input Real u;\n    output Real y;\n  \
                  algorithm\n    y := u + 1;\n  end next;\n  pure function twice\n    input Real u;\n    \
                  output Real y;\n  algorithm\n    y := 2 * next(u);\n  end twice;\n  Real x = \
                  twice(time);\nend A;\n",
        fix: "Declare the caller `impure function` too (then it may be called only where impure \
              functions may be), or write the call `pure(next(u))` if its side effects do not \
              matter.",
    },
    Explanation {
        code: "E0493",
        title: "an impure function called in an equation",
        explanation: "An impure function has side effects or depends on more than its inputs; \
                      equations are solved as often as the solver needs, so such a call has no \
                      definite meaning there (spec 12.3). Impure functions may be called from \
                      impure functions, in when-equations and when-statements, in initial \
                      equations and initial algorithms, in bindings of parameters and \
                      constants, and inside `pure(...)`.",
        example: "model A\n  impure function next\n    input Real u;\n    output Real y;\n  \
                  algorithm\n    y := u + 1;\n  end next;\n  Real x;\nequation\n  x = \
                  next(time);\nend A;\n",
        fix: "Call it in a when-equation (`when sample(0, 0.1) then d = next(time); end when;`) \
              or an initial equation, or write `pure(next(time))` if the side effects do not \
              matter.",
    },
    Explanation {
        code: "E0494",
        title: "a wrong inverse annotation",
        explanation: "`annotation(inverse(u = f_inv(y, p)))` on `function f(input u, input p, \
                      output y)` names a function that solves `y = f(u, p)` for the input `u` \
                      (spec 12.8); hydrosim uses it when an equation `y = f(u, p)` is solved \
                      for `u`. The name left of `=` must be an input, the arguments names of \
                      the function's inputs and output, and the name called a function, \
                      looked up from the function that writes the annotation.",
        example: "model A\n  function g\n    input Real x;\n    output Real y;\n  algorithm\n    \
                  y := 2 * x;\n    annotation(inverse(y = gInverse(x)));\n  end g;\n  function \
                  gInverse\n    input Real y;\n    output Real x;\n  algorithm\n    x := y / 2;\n  \
                  end gInverse;\n  Real x;\n  Real y = time;\nequation\n  y = g(x);\nend A;\n",
        fix: "Write the input on the left and the output among the arguments: \
              `inverse(x = gInverse(y))`.",
    },
];
