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
    // `check` instantiates every model of a file, so a nested model's error can be found
    // once alone and once inside its parent: the same text is shown once.
    let mut shown = std::collections::BTreeSet::new();
    for d in diagnostics {
        let text = match term::emit_into_string(&config, files, d) {
            Ok(text) => text,
            // A label outside its file is a bug upstream; the message still shows.
            Err(_) => format!("error: {}\n", d.message),
        };
        if shown.insert(text.clone()) {
            out.push_str(&text);
        }
    }
    out
}
