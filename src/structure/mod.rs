//! Structural analysis: reads the flat model, writes a sorted, solvable system (states,
//! blocks in evaluation order, torn loops, the initialization system).
pub mod graph;
