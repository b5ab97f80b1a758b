//! Catalogue entries of `break` outside a loop (E0468, src/instantiate/rules/break_statements.rs),
//! the restrictions on blocks' connectors and on enumeration literals (E0498-E0499,
//! src/instantiate/rules/block_connectors.rs and rules/classes.rs), and of the
//! variability and state-selection rules the structural analysis checks (E0511-E0512,
//! src/structure/lower.rs and analyse.rs).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0468",
        title: "break outside a loop",
        explanation: "`break` leaves the innermost `for` or `while` loop that encloses it \
                      (spec 11.2.7); outside a loop it has no meaning. In a function it is \
                      not a `return`: a function ends early with `return`. Checked in the \
                      algorithms of the model's classes and of the functions its equations \
                      call.",
        example: "model A\n  Real x;\nalgorithm\n  x := 1;\n  if time > 0.5 then\n    \
                  break;\n  end if;\nend A;\n",
        fix: "Put the `break` inside the loop it should leave, or use `return` to end a \
              function.",
    },
    Explanation {
        code: "E0498",
        title: "a variable of a block's connector with neither input nor output",
        explanation: "A block is a model restricted to block-diagram semantics (spec 4.7): \
                      every variable of each of its public connectors is an `input` or an \
                      `output`, given on the variable, on the connector component, or by \
                      the connector's class (`connector RealInput = input Real`). A \
                      physical connector (a potential and a flow, such as a pin) belongs \
                      in a model. Parameters and constants of a connector, expandable \
                      connectors (whose elements take the causality of what they connect \
                      to) and protected connectors are not restricted.",
        example: "block B\n  connector C\n    Real x;\n  end C;\n  C c;\nequation\n  c.x = \
                  1;\nend B;\n",
        fix: "Give the connector's variables a direction (`output Real x;`, or declare the \
              component `output C c;`), or make the class a `model`.",
    },
    Explanation {
        code: "E0499",
        title: "an enumeration literal named like an attribute",
        explanation: "An enumeration type has the attributes `quantity`, `min`, `max`, \
                      `start` and `fixed` (spec 4.9.5); a literal of the same name would \
                      make `E.start` and a modifier `start = ...` ambiguous, so the \
                      literals may not take these names.",
        example: "model A\n  type Phase = enumeration(start, run, stop);\n  Phase p = \
                  Phase.run;\nend A;\n",
        fix: "Rename the literal (`starting`, `maximum`, ...).",
    },
];

pub const STRUCTURE: &[Explanation] = &[
    Explanation {
        code: "E0511",
        title: "a discrete Real that no when-clause assigns",
        explanation: "The prefix `discrete` makes a Real a discrete-time variable: it keeps \
                      its value between events (spec 4.5), so it is assigned in a \
                      when-clause, by an equation or a statement of an algorithm. An \
                      equation outside when-clauses holds at all times and would make it \
                      change continuously.",
        example: "model A\n  discrete Real d;\nequation\n  d = time;\nend A;\n",
        fix: "Assign it in a when-clause (`when sample(0, 0.1) then d = time; end when;`), \
              or drop `discrete` for a variable that follows an equation at all times.",
    },
    Explanation {
        code: "E0512",
        title: "stateSelect = always on a variable that cannot be a state",
        explanation: "`stateSelect = StateSelect.always` asks that the variable be a state \
                      (spec 4.9.7.1). A variable assigned in a when-clause, or one whose \
                      value the equations compute from no state at all (`x = time`), cannot \
                      be one whichever states are chosen: the request contradicts the model. \
                      (A variable computed from states, such as `y = 2 * x` with `der(x)` in \
                      the model, is accepted.)",
        example: "model A\n  Real x(stateSelect = StateSelect.always);\nequation\n  x = \
                  time;\nend A;\n",
        fix: "Remove the attribute, or put it on the variable whose derivative the model \
              uses.",
    },
];
