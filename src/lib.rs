//! hydrosim: an equation-based modelling language in Modelica syntax, with a compiler and
//! simulator made for fluid power.
//!
//! The modules, in the order data flows through them; each imports only from those before
//! it (`tests/architecture.rs` checks it, docs/architecture.md is the one-page map):
//! `syntax` (text -> AST; `SourceMap` keeps the texts) -> `library` (files and the library
//! path -> classes) -> `eval` (the evaluator for constant expressions and functions) ->
//! `flat` (the flat model) -> `instantiate` (a class -> a flat model) -> `symbolic`
//! (expression graphs, derivatives, tapes) -> `structure` (flat model -> sorted system) ->
//! `solve` (the integrator, behind a model trait) -> `runtime` (the sorted system as tapes,
//! implementing that trait) -> `jit` (the tapes compiled to native code, `--backend jit`)
//! -> `output` (CSV) -> `pipeline` (the stages as plain functions:
//! parse -> load -> instantiate -> analyse -> compile -> solve -> write) -> `diagnostics`
//! (the one place that words errors; `Report`). Each stage has its own error type, plain
//! data. The binary's command line is `src/cli/`.

pub mod diagnostics;
pub mod docgen;
pub mod eval;
pub mod flat;
pub mod instantiate;
pub mod jit;
pub mod library;
pub mod output;
pub mod pipeline;
pub mod plot;
pub mod runtime;
pub mod solve;
pub mod structure;
pub mod sweep;
pub mod symbolic;
pub mod syntax;
