//! Words for the pipeline's own errors (a file that is not UTF-8, a file of several classes,
//! compiling, the output grid, `--vars`, `--set`, writing results) and the way to each
//! stage's wording for the others. Reads a [`pipeline::Error`]; produces a diagnostic.

use codespan_reporting::diagnostic::Label;

use super::{
    Diagnostic, instantiate_diagnostic, library_diagnostic, structure_diagnostic, syntax_diagnostic,
};
use crate::pipeline::Error;

pub fn pipeline_diagnostic(e: &Error) -> Diagnostic {
    match e {
        Error::Syntax(e) => syntax_diagnostic(e),
        Error::NotUtf8 { file, at } => not_utf8(*file, *at),
        Error::Library(e) => library_diagnostic(e),
        Error::Instantiate(e) => instantiate_diagnostic(e),
        Error::SeveralClasses { target, classes } => plain(
            "E0401",
            format!(
                "`{target}` defines {} classes: {}; choose one with --model",
                classes.len(),
                classes.join(", ")
            ),
        ),
        Error::Structure(e) => structure_diagnostic(e),
        Error::Compile(e) => plain("E0520", format!("the model could not be compiled: {e}")),
        Error::TooManyRows {
            interval,
            start,
            stop,
            rows,
            limit,
        } => plain(
            "E0524",
            format!(
                "the output interval {interval:e} s over {start} .. {stop} s gives {rows:.3e} result rows; the limit is {limit:e}"
            ),
        ),
        Error::UnmatchedVars { patterns } => plain(
            "E0521",
            format!("--vars: no variable matches {}", patterns.join(", ")),
        ),
        Error::CannotWrite { error } => plain("E0522", format!("cannot write results: {error}")),
        Error::UnknownParameter { name, suggestions } => {
            let hint = if suggestions.is_empty() {
                String::new()
            } else {
                format!(" (did you mean {}?)", suggestions.join(", "))
            };
            plain(
                "E0523",
                format!("--set: the model has no parameter `{name}`{hint}"),
            )
        }
        Error::StructuralParameter { name, fixed } => plain(
            "E0523",
            format!(
                "--set: `{name}` is a structural parameter: its value fixed {fixed} when the model was instantiated, so a new value cannot take effect in a run; change its value in the model (a binding or a modifier) instead"
            ),
        ),
        Error::NotParameter { name } => {
            plain("E0523", format!("--set: `{name}` is not a parameter"))
        }
    }
}

fn plain(code: &str, message: String) -> Diagnostic {
    Diagnostic::error().with_code(code).with_message(message)
}

fn not_utf8(id: crate::syntax::ast::FileId, at: usize) -> Diagnostic {
    Diagnostic::error()
        .with_code("E0001")
        .with_message("the file is not UTF-8 text")
        .with_labels(vec![
            Label::primary(id, at..at).with_message("first byte that is not UTF-8"),
        ])
        .with_notes(vec![
            "Modelica files are stored as UTF-8; convert the file, e.g. `iconv -f latin1 -t utf-8`"
                .into(),
        ])
}
