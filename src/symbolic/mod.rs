//! Symbolic expressions: a hash-consed expression graph built from the flat model's
//! expressions, with simplification that never changes meaning, differentiation (`diff`),
//! solving for an unknown that appears linearly (`solve`), printing in Modelica syntax
//! (`print`), and compilation to a flat evaluation tape with forward-mode tangents (`tape`,
//! `tape_eval`) for the numeric engine; user functions whose body it can express are
//! inlined into it (`inline`). Read by the structural analysis and the simulator.

mod call_derivative;
mod call_reads;
mod diff;
#[cfg(test)]
mod diff_tests;
mod expr_graph;
mod inline;
mod inline_expr;
mod inverse;
mod isolate;
mod node;
mod print;
mod rebuild;
mod smooth_derivatives;
mod smooth_order;
mod smooth_order_calls;
mod smooth_order_expr;
mod tape;
mod tape_eval;
#[cfg(test)]
mod tape_tests;
#[cfg(test)]
pub(crate) mod testgen;
mod walk;

pub use call_derivative::CallRules;
pub use diff::{DiffError, diff, diff_leaf, diff_time, diff_time_with};
pub use expr_graph::{ExprGraph, apply_fn1, apply_fn2, relation_holds};
pub use inline::{MAX_NODES as MAX_INLINED_NODES, inline_call};
pub use isolate::{Solvability, solve_for, solve_for_node};
pub use node::{Const, Crossing, ExprId, Fn1, Fn2, Node, Relation};
pub use print::{to_text, to_text_with};
pub use smooth_derivatives::add_smooth_derivatives;
pub use tape::{DelayInfo, Instr, Op, Program, RelationInfo, SampleInfo, Step, Tape, TapeError};
pub use tape_eval::{
    Ctx, EvalError, Mode, NativeSlot, NativeTape, Scratch, WeakSlot, crossing, fn1_tangent,
    fn2_tangent, pow_tangent,
};
pub use walk::{contains, eval_reference, reachable, reachable_read, substitute};
