//! Errors of the tools around a simulation, `hydrosim sweep` and `hydrosim plot` (E06xx):
//! a code, a message and notes, turned into a diagnostic here like every other stage's.
//! Reads nothing; changes nothing.

use codespan_reporting::diagnostic::Diagnostic;

/// An error of `sweep` or `plot`: bad arguments, a file that cannot be read or written, a
/// name the model or the table does not have.
#[derive(Clone, Debug, PartialEq)]
pub struct ToolError {
    pub code: &'static str,
    pub message: String,
    pub notes: Vec<String>,
}

impl ToolError {
    pub fn new(code: &'static str, message: impl Into<String>) -> ToolError {
        ToolError {
            code,
            message: message.into(),
            notes: Vec::new(),
        }
    }

    pub fn with_note(mut self, note: impl Into<String>) -> ToolError {
        self.notes.push(note.into());
        self
    }

    /// With "did you mean ...?" for the close names, if any.
    pub fn with_suggestions(self, suggestions: &[String]) -> ToolError {
        if suggestions.is_empty() {
            return self;
        }
        let list: Vec<String> = suggestions.iter().map(|s| format!("`{s}`")).collect();
        self.with_note(format!("did you mean {}?", list.join(", ")))
    }
}

/// The error as a diagnostic (no source labels: tool errors are about arguments and files).
pub fn tool_diagnostic(e: &ToolError) -> super::Diagnostic {
    Diagnostic::error()
        .with_code(e.code)
        .with_message(e.message.clone())
        .with_notes(e.notes.clone())
}

/// The error as text, as the command line prints it.
pub fn render_tool_error(e: &ToolError) -> String {
    super::render(&super::SourceMap::default(), &[tool_diagnostic(e)])
}
