//! Diagnostics -> text, through codespan-reporting.

use codespan_reporting::term::{self, Chars, Config};

use super::{Diagnostic, SourceMap};

/// Renders diagnostics, each with `file:line:col`, the source line and a caret, in plain
/// ASCII (stable in files, pipes and snapshots alike).
pub fn render(files: &SourceMap, diagnostics: &[Diagnostic]) -> String {
    let config = Config {
        chars: Chars::ascii(),
        ..Config::default()
    };
    let mut out = String::new();
    for d in diagnostics {
        match term::emit_into_string(&config, files, d) {
            Ok(text) => out.push_str(&text),
            // A label outside its file is a bug upstream; the message still shows.
            Err(_) => out.push_str(&format!("error: {}\n", d.message)),
        }
    }
    out
}
