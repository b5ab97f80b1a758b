//! [`Words`]: a diagnostic's message, its labels and notes, gathered in a few short calls
//! before the diagnostic is made, so each error of a stage is worded in a few lines.
//! Reads nothing; changes nothing.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use crate::syntax::ast::{FileId, Span};

/// What a diagnostic says: the message, the primary label's text (at the error's span),
/// secondary labels and notes, in the order they are shown.
pub(super) struct Words {
    message: String,
    label: Option<String>,
    secondary: Vec<Label<FileId>>,
    notes: Vec<String>,
}

impl Words {
    pub(super) fn new(message: impl Into<String>) -> Words {
        Words {
            message: message.into(),
            label: None,
            secondary: Vec::new(),
            notes: Vec::new(),
        }
    }

    /// The text of the label at the error's own span.
    pub(super) fn label(mut self, text: impl Into<String>) -> Words {
        self.label = Some(text.into());
        self
    }

    /// A label at another span.
    pub(super) fn secondary(mut self, span: Span, text: impl Into<String>) -> Words {
        self.secondary
            .push(Label::secondary(span.file, span.range()).with_message(text.into()));
        self
    }

    pub(super) fn note(mut self, note: impl Into<String>) -> Words {
        self.notes.push(note.into());
        self
    }

    pub(super) fn notes(mut self, notes: impl IntoIterator<Item = String>) -> Words {
        self.notes.extend(notes);
        self
    }

    /// The error diagnostic with `code` whose primary label is at `span`.
    pub(super) fn at(self, code: &str, span: Span) -> Diagnostic<FileId> {
        let primary = self
            .label
            .map(|text| Label::primary(span.file, span.range()).with_message(text));
        Diagnostic::error()
            .with_code(code)
            .with_message(self.message)
            .with_labels(primary.into_iter().chain(self.secondary).collect())
            .with_notes(self.notes)
    }
}
