//! hydrosim: an equation-based modelling language in Modelica syntax, with a compiler and
//! simulator made for fluid power.
//!
//! The stages, in the order data flows through them (docs/architecture.md has the page):
//! `syntax` (text -> AST; `SourceMap` keeps the texts) -> `library` (files and the library
//! path -> classes) -> `instantiate` (a class -> a `flat` model; `eval` runs functions and
//! constant expressions for it) -> `structure` (-> the sorted system, over `symbolic`
//! expression graphs) -> `runtime` (-> tapes run for the integrator) -> `solve` (the
//! integrator) -> `output` (CSV). `pipeline` runs them in that order as plain functions;
//! each stage has its own error type, plain data. `diagnostics` is the one place that
//! words them for people, and the binary's command line lives in `src/cli/`. No module
//! imports from a later stage (tests/architecture.rs checks it).

pub mod diagnostics;
pub mod eval;
pub mod flat;
pub mod instantiate;
pub mod library;
pub mod output;
pub mod pipeline;
pub mod runtime;
pub mod solve;
pub mod structure;
pub mod symbolic;
pub mod syntax;

/// The earlier name of [`pipeline`] (and of [`diagnostics::Report`]'s home), kept so that
/// code written against it still builds; new code uses those paths.
#[doc(hidden)]
pub mod driver {
    pub use crate::diagnostics::Report;
    pub use crate::pipeline::*;
}
