//! Catalogue entries of the rules of the synchronous language elements (E0429-E0433,
//! spec 16, src/instantiate/clocks/).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0429",
        title: "two clocks on one clocked partition",
        explanation: "The equations connected by the variables they share (outside \
                      `sample`, `hold` and the sub-clock operators) form a partition, and \
                      a clocked partition has one clock (spec 16.7): every clock named by \
                      `sample(u, c)` or `when c then` in it, and every clock that \
                      `subSample`, `superSample`, `shiftSample` or `backSample` relates to \
                      it, must be the same. Clocks are compared by their base interval as \
                      written and their ticks.",
        example: "model A\n  Real y;\n  Real w;\nequation\n  y = sample(time, Clock(0.1));\n  \
                  w = y + sample(time, Clock(0.2));\nend A;\n",
        fix: "Sample each signal with the clock of the partition that reads it, or relate \
              the clocks with `subSample`/`superSample` (`subSample(y, 2)` ticks every \
              second tick of `y`).",
    },
    Explanation {
        code: "E0432",
        title: "a clocked variable read where time is continuous",
        explanation: "A clocked variable has a value only at the ticks of its clock; where \
                      time is continuous it is read through `hold(y)`, its value from the \
                      last tick (spec 16.5.1). An equation that reads it directly joins its \
                      clocked partition, so an equation with `der` there, or an if-, when- \
                      or connection equation reading it, would mix continuous time into \
                      the clocked equations (only a solver clock `Clock(c, solverMethod)` \
                      discretises `der`, spec 16.8).",
        example: "model A\n  Real y;\n  Real x(start = 0, fixed = true);\nequation\n  y = \
                  sample(time, Clock(0.1));\n  der(x) = y;\nend A;\n",
        fix: "Read the clocked variable through `hold`: `der(x) = hold(y);`.",
    },
    Explanation {
        code: "E0433",
        title: "a clock operator that no clock reaches",
        explanation: "`previous`, `hold`, `noClock`, `interval`, `firstTick`, `sample(u)` \
                      and the sub-clock operators apply to clocked expressions (spec 16.4, \
                      16.5): clock inference must give their partition a clock, named \
                      somewhere by `sample(u, c)` or `when c then` and carried along the \
                      sub-clock operators (spec 16.7). `previous(x)` where no clock reaches \
                      `x`, or `hold` of a continuous expression, has no meaning.",
        example: "model A\n  Real x(start = 0);\nequation\n  x = previous(x) + 1;\nend A;\n",
        fix: "Give the partition a clock: `when Clock(0.1) then x = previous(x) + 1; end \
              when;`, or use `pre` with a when-clause for an event-driven variable.",
    },
];
