//! hydrosim: an equation-based modelling language in Modelica syntax, with a compiler and
//! simulator made for fluid power.
//!
//! The pipeline, one folder a stage: `syntax` (text -> AST) -> instantiate -> flatten ->
//! structure -> eval -> solve -> output. Each stage has its own error type, plain data;
//! `diagnostics` is the one place that renders them for people, and `driver` runs the
//! stages for the command line and the tests.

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
