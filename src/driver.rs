//! The pipeline as the command line and the tests run it: read files, parse (and, as later
//! stages land, instantiate and check), and collect diagnostics.
//!
//! Reads files or texts; changes nothing on disk. Errors come back as diagnostics in a
//! [`SourceMap`], ready for `diagnostics::render`.

use codespan_reporting::diagnostic::{Diagnostic, Label};
use std::path::Path;

use crate::diagnostics::{self, SourceMap};
use crate::syntax::{self, ast::StoredDefinition};

/// A file could not be read at all: a usage error, not a model error.
#[derive(Debug)]
pub struct ReadError {
    pub path: String,
    pub reason: String,
}

/// Diagnostics of one run, and the sources they point into.
#[derive(Default)]
pub struct Report {
    pub sources: SourceMap,
    pub diagnostics: Vec<diagnostics::Diagnostic>,
}

impl Report {
    pub fn new() -> Report {
        Report::default()
    }

    pub fn has_errors(&self) -> bool {
        !self.diagnostics.is_empty()
    }

    /// All diagnostics as text.
    pub fn render(&self) -> String {
        diagnostics::render(&self.sources, &self.diagnostics)
    }

    /// Parses one text; its errors join the report. Returns the AST when it parsed.
    pub fn parse_source(&mut self, name: &str, text: &str) -> Option<StoredDefinition> {
        let id = self.sources.add(name, text);
        match syntax::parse(self.sources.text(id), id) {
            Ok(def) => Some(def),
            Err(errors) => {
                self.diagnostics
                    .extend(errors.iter().map(diagnostics::syntax_diagnostic));
                None
            }
        }
    }

    /// Reads and parses one file. Text that is not UTF-8 is a model error located at the
    /// first bad byte; a file that cannot be read is a [`ReadError`].
    pub fn parse_file(&mut self, path: &Path) -> Result<Option<StoredDefinition>, ReadError> {
        let bytes = std::fs::read(path).map_err(|e| ReadError {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        let name = path.display().to_string();
        match String::from_utf8(bytes) {
            Ok(text) => Ok(self.parse_source(&name, &text)),
            Err(e) => {
                let bad = e.utf8_error().valid_up_to();
                let text = String::from_utf8_lossy(e.as_bytes()).into_owned();
                let shown = text[..bad].len();
                let id = self.sources.add(name, text);
                self.diagnostics.push(not_utf8(id, shown));
                Ok(None)
            }
        }
    }
}

fn not_utf8(id: syntax::ast::FileId, at: usize) -> diagnostics::Diagnostic {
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
