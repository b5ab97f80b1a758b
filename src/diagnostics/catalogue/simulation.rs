//! Catalogue entries of the structural analysis and the simulator (E05xx).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0501",
        title: "not supported by the simulator yet",
        explanation: "The model is valid Modelica, but it uses a construct the structural analysis or the simulator does not handle yet (the message names it), for example a parameter without a value, a start value that depends on a variable, or an index above 2.",
        example: "model A\n  Real x(start = 1, fixed = true);\n  Real y(start = x);\nequation\n  der(x) = -x;\n  y = 2 * x;\nend A;\n",
        fix: "Rewrite the construct as the message suggests (a start value from parameters, a parameter with a binding), or tell us which model needs it.",
    },
    Explanation {
        code: "E0502",
        title: "a String in an equation",
        explanation: "Equations are solved numerically; a String variable or literal cannot take part (strings belong in descriptions, `assert` messages and annotations).",
        example: "model A\n  String s = \"a\";\n  Real x;\nequation\n  x = if s == \"a\" then 1 else 2;\nend A;\n",
        fix: "Use an Integer, Boolean or enumeration for the choice.",
    },
    Explanation {
        code: "E0503",
        title: "a parameter value cannot be computed",
        explanation: "A parameter's binding must be computable from constants and other parameters before the simulation starts; this one reads a time-varying variable, calls a function the simulator cannot evaluate at compile time, or has no binding and no start value.",
        example: "model A\n  Real x(start = 1, fixed = true);\n  parameter Real k = x;\nequation\n  der(x) = -k * x;\nend A;\n",
        fix: "Bind the parameter to constants and parameters only; a value that changes with time is a variable, not a parameter.",
    },
    Explanation {
        code: "E0504",
        title: "if-equation branches of different sizes",
        explanation: "An if-equation whose condition changes during the simulation must have the same number of equations in every branch, since the number of unknowns does not change (Modelica spec 8.3.4).",
        example: "model A\n  Real x(start = 0, fixed = true);\n  Real y;\nequation\n  der(x) = 1;\n  if x > 1 then\n    y = 1;\n  else\n  end if;\nend A;\n",
        fix: "Give every branch the same equations (e.g. `y = 0` in the else-branch).",
    },
    Explanation {
        code: "E0505",
        title: "reinit outside a when-clause",
        explanation: "`reinit(x, value)` changes a state at an event, so it is only allowed inside a when-clause.",
        example: r#"model Accumulator
  Real V(start = 1e-3, fixed = true);
equation
  der(V) = -1e-4;
  reinit(V, 1e-3);
end Accumulator;
"#,
        fix: "Put it in `when condition then reinit(x, value); end when;`.",
    },
    Explanation {
        code: "E0506",
        title: "equation form in a when-clause",
        explanation: "Inside a when-clause every equation must assign one variable: `v = expression` (or `reinit`, `assert`, `terminate`), because the equations are evaluated only at the event, in order.",
        example: r#"model Relief
  Real p(start = 1e5, fixed = true);
  discrete Real opened(start = 0, fixed = true);
equation
  der(p) = 1e6;
  when p > 2e7 then
    opened + 1 = 2;
  end when;
end Relief;
"#,
        fix: "Write the equation as `v = expression` with the variable on the left.",
    },
    Explanation {
        code: "E0507",
        title: "reinit of a variable that is not a state",
        explanation: "Only a state (a variable whose `der` appears in the equations and that the analysis keeps as a state) can be reinitialised; `reinit` of any other variable would have no effect.",
        example: r#"model Relief
  Real p(start = 1e5, fixed = true);
  Real q;
equation
  der(p) = 1e9 * (1e-3 - q);
  q = 1e-3;
  when p > 2e7 then
    reinit(q, 0);
  end when;
end Relief;
"#,
        fix: "Reinitialise the state the variable is computed from.",
    },
    Explanation {
        code: "E0508",
        title: "structurally singular",
        explanation: "The model has as many equations as unknowns, but they cannot be matched: some equations determine the same variables (over-determined), so others are determined by no equation (under-determined). The message lists both groups with their places.",
        example: "model A\n  Real x(start = 1, fixed = true);\n  Real y;\n  Real z;\nequation\n  der(x) = -x;\n  z = 2 * x;\n  z = x + 1;\nend A;\n",
        fix: "Find the equation that is one too many among the over-determined ones (often a connection that pins a pressure twice) and the variable nothing determines; a missing or doubled `connect` is the usual cause.",
    },
    Explanation {
        code: "E0509",
        title: "cannot differentiate",
        explanation: "hydrosim takes `der()` of variables only, so `der(p * V)` must be written out (`V * der(p)` for a constant `V`). Index reduction also needs time derivatives of equations (as often as the index requires), and reports here what it cannot differentiate, with how often it differentiates that equation (a call of a user function that is not inlined, a while loop or an array input, is differentiated through its `derivative` annotation, spec 12.7.1; without one that applies, it cannot be).",
        example: r#"model Volume
  parameter Real V = 1e-3;
  Real p(start = 1e5, fixed = true);
equation
  der(p * V) = 1e-4;
end Volume;
"#,
        fix: "Write `der()` of each variable: apply the product and chain rules by hand.",
    },
    Explanation {
        code: "E0510",
        title: "initialization unbalanced",
        explanation: "The initial equations and `fixed = true` start values do not determine the start state exactly: too many or too few conditions. An extra condition that reads only given values (a `fixed = true` start value, a parameter) is refused here; one that reads unknowns of the initialization, or the `fixed = true` start of a dummy state (a variable index reduction differentiated but did not keep as a state), may restate another and is checked when the run starts instead (E0552).",
        example: r#"model Volume
  Real p(start = 1e5, fixed = true);
initial equation
  p = 2e5;
equation
  der(p) = 1e6;
end Volume;
"#,
        fix: "Remove an initial equation or a `fixed = true`, or add one, as the message lists.",
    },
    Explanation {
        code: "E0520",
        title: "the model could not be compiled",
        explanation: "An internal step turning the sorted equations into evaluable code failed. This is a bug in hydrosim, not in the model.",
        example: "",
        fix: "Please report it with the model.",
    },
    Explanation {
        code: "E0521",
        title: "--vars matches nothing",
        explanation: "A `--vars` pattern selects no result column; patterns use `*` and `?` and match the flat names (`vol.port.p`, `p[3]`).",
        example: "",
        fix: "Check the names with `hydrosim flatten`.",
    },
    Explanation {
        code: "E0522",
        title: "results cannot be written",
        explanation: "The output file could not be written.",
        example: "",
        fix: "Check the path given to `--out` and the free space.",
    },
    Explanation {
        code: "E0523",
        title: "--set names no parameter",
        explanation: "`--set name=value` overrides a parameter of the simulated model; the name must be a parameter's flat name. A structural parameter, one whose value fixed an array size, the branch of an if-equation, a for-range or another part of the model's structure when it was instantiated, cannot be set this way: the model built from its old value would stay as it was.",
        example: "",
        fix: "Use a name from `hydrosim flatten` (the message suggests close ones); give a structural parameter its new value in the model (its binding, or a modifier in a model that extends it).",
    },
    Explanation {
        code: "E0524",
        title: "too many result rows",
        explanation: "The output interval (`Interval` of the `experiment` annotation, or `--interval`) divides the run into more than ten million rows. Results are written at every grid point, so such a run would fill the disk long before it ended.",
        example: "model A\n  Real x(start = 1, fixed = true);\nequation\n  der(x) = -x;\n  annotation(experiment(StopTime = 10, Interval = 1e-9));\nend A;\n",
        fix: "Choose a coarser interval (e.g. the run time / 500, the default); the integrator's steps do not depend on it, and events get their own rows anyway.",
    },
    Explanation {
        code: "E0530",
        title: "the integrator could not continue",
        explanation: "The step size fell below what the integrator can represent, or the run took the maximum number of steps. Usually the solution grows without bound (a finite-time blow-up such as `der(x) = x^2`), or a value jumps without an event so that no step size satisfies the tolerance.",
        example: "model A \"x grows without bound at t = 1\"\n  Real x(start = 1, fixed = true);\nequation\n  der(x) = x * x;\nend A;\n",
        fix: "Check the physics near the time given (a missing damping or leakage term, a sign); a switching expression that should generate an event must not be inside `noEvent`.",
    },
    Explanation {
        code: "E0531",
        title: "a value is not finite",
        explanation: "Evaluating the equations gave NaN or infinity (a division by zero, an overflow). The message names the equation that produced it first, the variable it computes and the values it read at that time.",
        example: "model A \"a valve that closes completely, modelled with a division by its opening\"\n  parameter Real k = 1e-6;\n  Real opening;\n  Real p(start = 1e5, fixed = true);\n  Real q;\nequation\n  opening = if time < 0.5 then 1 else 0;\n  q = k * p / opening;\n  der(p) = -q;\nend A;\n",
        fix: "Guard the expression the message names: keep a denominator away from zero (`max(opening, small)`), or stop the run before the singular point.",
    },
    Explanation {
        code: "E0532",
        title: "a function outside its domain",
        explanation: "`sqrt` or a non-integer power of a negative number, `log` of zero or less, `asin`/`acos` outside [-1, 1]. In hydraulics this is nearly always the orifice law `q = k*sqrt(p1 - p2)` when the pressure difference changes sign. The message names the call, its argument's value and the equation (with its component).",
        example: "model A \"a volume drained through an orifice into a tank at higher pressure\"\n  parameter Real V = 1e-3;\n  parameter Real beta = 1.5e9;\n  parameter Real k = 1e-7;\n  parameter Real pT = 2e5;\n  Real p(start = 3e5, fixed = true);\n  Real q;\nequation\n  q = k * sqrt(p - pT);\n  V / beta * der(p) = -q;\nend A;\n",
        fix: "Write the law for both signs: `q = k*sign(dp)*sqrt(abs(dp))`, better with a laminar region near `dp = 0` so that the Jacobian stays finite; or bound the argument with `max(x, 0)`.",
    },
    Explanation {
        code: "E0533",
        title: "Newton's method did not converge",
        explanation: "An algebraic loop (or a nonlinear equation solved for one unknown, or the initialization) has no solution near the current values, or Newton's method could not find it. The message lists the equations of the block.",
        example: "model A \"y*y = -x has no real solution\"\n  Real x(start = 1, fixed = true);\n  Real y(start = 1);\nequation\n  der(x) = -x;\n  y * y + x = 0;\nend A;\n",
        fix: "Check that the equations have a real solution at that time; give the loop's unknowns start values near the solution (`start = ...`), or remove the loop by adding a volume (a state) between the components.",
    },
    Explanation {
        code: "E0534",
        title: "chattering",
        explanation: "Events came faster than the model can move between them: a switch whose own effect switches it back at once (a relay on its own input, a check valve without a dead band). The run stops after 100 events within a millionth of the run.",
        example: "model A \"a relay that reverses its own input\"\n  parameter Real p_set = 1e5;\n  Real p(start = 0.5e5, fixed = true);\n  Real q;\nequation\n  q = if p < p_set then 1e5 else -1e5;\n  der(p) = q;\nend A;\n",
        fix: "Add hysteresis (a when-clause with two thresholds and `pre`), a dead band or the dynamics of the switching element (a valve spool mass, an opening time).",
    },
    Explanation {
        code: "E0535",
        title: "an assertion failed",
        explanation: "An `assert(condition, message)` of the model became false (or `terminate` was called with an error); the message is the model's. The run stops at the crossing.",
        example: "model A\n  parameter Real p_max = 2e5;\n  Real p(start = 1e5, fixed = true);\nequation\n  der(p) = 1e5;\n  assert(p < p_max, \"pressure above p_max\");\n  annotation(experiment(StopTime = 3));\nend A;\n",
        fix: "The model says what is wrong: usually an operating limit was crossed (a pressure above the relief setting); change the inputs or the limits.",
    },
    Explanation {
        code: "E0536",
        title: "the run was stopped",
        explanation: "The wall-clock limit of `--timeout` was reached, or the run was interrupted (Ctrl-C). The results up to that time are in the output, and the statistics say `partial`.",
        example: "",
        fix: "Raise `--timeout`, or look at `--stats` for what the time went into (many rejected steps, events, Newton failures).",
    },
    Explanation {
        code: "E0537",
        title: "a function call failed during the run",
        explanation: "A user function called from an equation failed at an accepted step: an error of the evaluator (its code is given, e.g. `log` of a negative number E0313, a failed `assert` in the function E0332), or a result that is not a number. Calls at the integrator's trial states may fail and be recovered from; a call that fails at an accepted state stops the run. Functions whose body is plain arithmetic (scalar inputs and output, assignments, `if`, `for` over a constant range, no `assert`) are inlined into the equations instead: a `sqrt` or `log` outside its domain there is E0532, as in an equation.",
        example: "model A\n  function logArea\n    input Real y;\n    output Real a;\n  algorithm\n    assert(y > 0, \"logArea needs a positive argument\");\n    a := log(y);\n  end logArea;\n  Real b;\nequation\n  b = logArea(1 - 2 * time);\nend A;\n",
        fix: "Keep the function's arguments in its domain (the message shows the failing operation), or guard inside the function.",
    },
    Explanation {
        code: "E0538",
        title: "an event did not settle",
        explanation: "At an event, the when-clauses and discrete equations are evaluated again and again until no discrete variable changes (event iteration, spec 8.6). Here they kept changing for 100 passes: a when-clause whose assignment makes its own condition true again, or two clauses that switch each other. The message names the variables that were still changing, with their last two values. hydrosim never stops such an event quietly with the values of the last pass.",
        example: "model A \"two branches that switch each other back: the event at t = 0.5 never settles\"\n  Boolean b(start = false, fixed = true);\nequation\n  when time > 0.5 and not pre(b) then\n    b = true;\n  elsewhen time > 0.5 and pre(b) then\n    b = false;\n  end when;\nend A;\n",
        fix: "Make the clause's condition independent of the value it assigns (compare with `pre()` values, or use a `sample` or a relation on a continuous variable), or add a condition that ends the chain.",
    },
    Explanation {
        code: "E0539",
        title: "the integrator failed internally",
        explanation: "The numerical library behind hydrosim's integrators (diffsol) panicked while stepping. This is a defect of hydrosim or of the library, not of the model; the run stops with the results computed so far and the method and time are named, so that the defect can be reported.",
        example: "",
        fix: "Try another method (`--method bdf`, `--method esdirk34`, `--method tr-bdf2`) or a tighter `--tolerance`, and report the model.",
    },
    Explanation {
        code: "E0540",
        title: "relations in an algebraic loop do not settle",
        explanation: "An algebraic loop (equations solved together, with no state between them) contains relations, e.g. a check valve `if dp > 0 then ... else 0` in series with an orifice. At an event the loop is solved with the relations fixed, the relations are evaluated at the solution, and this repeats until they no longer change (spec 8.6). Here the passes cycle: each set of relation values leads to a solution where the relations take another set.",
        example: "model A \"the loop has no solution: each branch's solution lies in the other branch\"\n  Real y;\nequation\n  y = if y > 0 then -1 - time else 1 + time;\nend A;\n",
        fix: "Check that the loop has a solution for every input (the law continuous at the switching point), or put a small volume (a state) between the switching elements, or give the switch hysteresis.",
    },
    Explanation {
        code: "E0541",
        title: "a variable left its `min`/`max` range",
        explanation: "Every result row is checked against the `min` and `max` attributes of its variables (spec 4.9: the value must stay within them), with a slack of 1e-3 of the bound's magnitude or the variable's nominal value, so that rounding and the solver's tolerance never trigger it. A value outside means the run diverged (an unstable integration, a wrong sign in the model) or the model left the domain its author declared (a negative absolute pressure, a volume below zero). The run stops there with the rows computed so far, including the row that left the range.",
        example: "model A \"an unstable growth that leaves the declared range just after t = log(2)\"\n  Real x(start = 1, fixed = true, max = 2);\nequation\n  der(x) = x;\nend A;\n",
        fix: "If the model should not reach such values, look for the instability (try a tighter `--tolerance`, another `--method`, check the parameters); if it may, widen or remove the bound.",
    },
    Explanation {
        code: "E0552",
        title: "redundant initial equations contradict the others",
        explanation: "The initialization has more equations than unknowns, and the extra ones read unknowns the others determine: they may restate the same condition (two connected line models each setting the current between them to zero; two rigidly coupled inertias each with a `fixed = true` start, one of them a dummy state after index reduction), which spec 8.6 lets a tool accept when it is consistent. hydrosim solves the others, checks that each extra equation holds there (within 1e-8 of the largest value's magnitude) and warns that it is redundant; one that does not hold makes the initialization inconsistent, and the run is refused before its first row.",
        example: "model Twice \"x is set to 1 and to 2 at the start\"\n  Real x;\ninitial equation\n  x = 1;\n  x = 2;\nequation\n  der(x) = -x;\nend Twice;\n",
        fix: "Remove the initial equation (or the `fixed = true`) that repeats another condition, or make the two agree.",
    },
];
