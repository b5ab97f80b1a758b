//! Catalogue entries of the tools around a simulation: `hydrosim sweep` and `hydrosim plot`
//! (E06xx). Their inputs are command-line arguments and files, not models, so the entries
//! have no example file; tests/sweep.rs and tests/plot.rs produce and snapshot each one.

use super::Explanation;

pub static ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0601",
        title: "a --param of `sweep` cannot be read",
        explanation: "`hydrosim sweep` takes each swept parameter as `--param NAME=START:STOP:N` (N values from START to STOP, both included, evenly spaced) or `--param NAME=V1,V2,...` (the values listed); fixed values are `--set NAME=VALUE`, as for `simulate`. The text given is not of that form: a missing `=`, a part that is not a finite number, N that is not a whole number >= 1, or a grid of more than a million points.",
        example: "",
        fix: "Write e.g. `--param dp=1e5:2e6:20` or `--param Cd=0.6,0.7`.",
    },
    Explanation {
        code: "E0602",
        title: "a swept name is not a parameter the equations read",
        explanation: "Each point of a sweep gives the swept parameters their values, as `--set` does, and simulates the model (compiled once with those parameters tunable where the structure allows, else once per point). The name must be a parameter of the model, and some equation, binding or attribute must read it. A parameter that fixes the structure of the model (an array size, the condition of a conditional component or of an if-equation) was decided when the model was instantiated and is no longer read by any equation: sweeping it would run the same model at every point, so it is refused.",
        example: "",
        fix: "Use a name from `hydrosim flatten` (the message suggests close ones); for a structural parameter, write one model per value, each extending the model with that value as a modifier.",
    },
    Explanation {
        code: "E0603",
        title: "a --measure cannot be read",
        explanation: "A measure is `NAME=EXPR`, where EXPR combines `mean(v)`, `integral(v)`, `min(v)`, `max(v)` and `final(v)` of result variables with numbers, `+ - * /` and parentheses, e.g. `--measure 'swing=max(x) - min(x)'`. The expression given does not parse, uses another function, or takes nothing of the results.",
        example: "",
        fix: "Check the spelling and the parentheses; the variable is written by its flat name, `mean(vol.p)`.",
    },
    Explanation {
        code: "E0604",
        title: "a measure names no result variable",
        explanation: "The variable inside a measure (`mean(v)`) must be a result column of the model: a continuous or discrete variable by its flat name. Parameters and constants are not results.",
        example: "",
        fix: "Use a name from `hydrosim flatten` (the message suggests close ones).",
    },
    Explanation {
        code: "E0605",
        title: "the measure window or the time limit is impossible",
        explanation: "`--periodic T --periods K` takes the measures over the last K periods of length T seconds of each run: T must be positive, K at least 1, and K*T no longer than the run (start to stop time). `--timeout` must be a duration in seconds.",
        example: "",
        fix: "Give a longer `--stop`, fewer periods, or a positive period.",
    },
    Explanation {
        code: "E0610",
        title: "the results file cannot be read",
        explanation: "`hydrosim plot` reads a CSV as `hydrosim simulate --out` or `hydrosim sweep --out` writes it: a header of column names, then rows with one cell per column. The file is missing, unreadable, empty, has no rows, or a row whose number of cells differs from the header's.",
        example: "",
        fix: "Check the path; write the file again with `hydrosim simulate ... --out FILE.csv`.",
    },
    Explanation {
        code: "E0611",
        title: "a plotted column is not in the table",
        explanation: "A name given to `--vars`, `--x` or `--by` of `hydrosim plot` (or `--plot-vars` of `simulate`) is not a column of the results table, or the column has no numbers to draw. The message lists the table's columns.",
        example: "",
        fix: "Use a name from the table's header; `simulate --vars` chooses which columns a run writes.",
    },
    Explanation {
        code: "E0612",
        title: "the figure cannot be written",
        explanation: "A figure is written as PNG or SVG, chosen by the file's extension (`.png`, `.svg`). The extension is another, or the file could not be created or written.",
        example: "",
        fix: "Name the file `FIG.png` or `FIG.svg`, in a directory that exists and can be written.",
    },
];
