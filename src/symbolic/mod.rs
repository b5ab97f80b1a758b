//! Symbolic expressions: a hash-consed expression graph built from the flat model's
//! expressions, with simplification that never changes meaning, differentiation and solving
//! for a variable that appears linearly. Read by the structural analysis; compiled to a tape
//! for the numeric engine.

mod graph;
mod node;

pub use graph::{ExprGraph, apply_fn1, apply_fn2, relation_holds};
pub use node::{Const, Crossing, ExprId, Fn1, Fn2, Node, Relation};
