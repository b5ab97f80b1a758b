//! Words for a run that stopped early. Reads a [`RunFailure`] (plain data from the driver);
//! produces a diagnostic with the time in the message, a label at the equation at fault when
//! there is one, the failure's notes and a last note that the results so far are kept.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use crate::pipeline::RunFailure;
use crate::syntax::ast::FileId;

pub fn run_failure_diagnostic(f: &RunFailure, kept_until: f64) -> Diagnostic<FileId> {
    let message = if f.t.is_nan() {
        format!("the simulation failed: {}", f.message)
    } else {
        format!("the simulation failed at t = {}: {}", f.t, f.message)
    };
    let labels =
        f.at.iter()
            .map(|(span, text)| Label::primary(span.file, span.range()).with_message(text.clone()))
            .collect();
    let mut notes = f.notes.clone();
    notes.push(format!("the results up to t = {kept_until} are kept"));
    Diagnostic::error()
        .with_code(f.code)
        .with_message(message)
        .with_labels(labels)
        .with_notes(notes)
}
