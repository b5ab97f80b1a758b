//! The one place that turns errors into words for people.
//!
//! Every stage reports plain data (`syntax::SyntaxError`, ...). This module owns the source
//! texts ([`SourceMap`]), converts each stage's errors into codespan diagnostics (one
//! submodule per stage) and renders them as `file:line:col`, the source line, a caret and a
//! message.

pub mod catalogue;
mod eval;
mod instantiate;
mod library;
mod render;
mod run;
mod structure;
mod syntax;

pub use crate::syntax::SourceMap;
pub use eval::{call_failure_text, eval_diagnostic};
pub use instantiate::instantiate_diagnostic;
pub use library::library_diagnostic;
pub use render::render;
pub use run::run_failure_diagnostic;
pub use structure::structure_diagnostic;
pub use syntax::syntax_diagnostic;

/// A diagnostic ready to render; labels point into files of a [`SourceMap`].
pub type Diagnostic = codespan_reporting::diagnostic::Diagnostic<crate::syntax::ast::FileId>;
