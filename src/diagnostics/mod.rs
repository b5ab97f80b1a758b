//! The one place that turns errors into words for people.
//!
//! Every stage reports plain data (`syntax::SyntaxError`, ..., `pipeline::Error`,
//! `pipeline::RunFailure`). This module converts each stage's errors into codespan
//! diagnostics (one submodule per stage), renders them against the source texts
//! ([`SourceMap`], kept by `syntax`) as `file:line:col`, the source line, a caret and a
//! message, and collects them for a run in [`Report`]. It is the last stage before the
//! command line: nothing but `cli` imports it.

mod calls;
pub mod catalogue;
mod connectors;
mod eval;
mod instantiate;
mod library;
mod pipeline;
mod render;
mod report;
mod run;
mod structure;
mod syntax;
mod tools;
mod words;

pub use crate::syntax::SourceMap;
pub use eval::{call_failure_text, eval_diagnostic};
pub use instantiate::instantiate_diagnostic;
pub use library::library_diagnostic;
pub use pipeline::pipeline_diagnostic;
pub use render::render;
pub use report::{Checked, Report};
pub use run::{RunFailureText, run_failure_diagnostic, run_failure_text};
pub use structure::structure_diagnostic;
pub use syntax::syntax_diagnostic;
pub use tools::{ToolError, render_tool_error, tool_diagnostic};

/// A diagnostic ready to render; labels point into files of a [`SourceMap`].
pub type Diagnostic = codespan_reporting::diagnostic::Diagnostic<crate::syntax::ast::FileId>;
