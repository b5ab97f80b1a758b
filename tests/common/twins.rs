//! Valid and invalid twins for the language rules: `hydrosim check` on a model written in
//! the test, and the assertion that the invalid twin is refused with its code first while
//! the valid one is accepted. Shared by tests/rules.rs, rules_names.rs and rules_connections.rs.

#![allow(dead_code)]

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::LibraryOptions;

/// A scratch directory of its own for each call: tests run in parallel, several per code.
pub fn scratch(name: &str) -> std::path::PathBuf {
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    std::env::temp_dir().join(format!("hydrosim-twins-{name}-{}-{n}", std::process::id()))
}

/// The output of `hydrosim check` on `text` (empty when every model is accepted).
pub fn check(name: &str, text: &str) -> String {
    let dir = scratch(name);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("model.mo");
    std::fs::write(&path, text).unwrap();
    let mut report = Report::new();
    report
        .check_file(&path, &LibraryOptions::default())
        .unwrap();
    let rendered = if report.has_errors() {
        report.render()
    } else {
        String::new()
    };
    let _ = std::fs::remove_dir_all(&dir);
    rendered
}

/// `invalid` is refused with `code` first, and `valid` is accepted.
pub fn twins(code: &str, invalid: &str, valid: &str) {
    let refused = check(&format!("{code}-invalid"), invalid);
    assert!(
        refused.starts_with(&format!("error[{code}]")),
        "{code}: the invalid model is not refused with {code}:\n{refused}"
    );
    let accepted = check(&format!("{code}-valid"), valid);
    assert!(
        accepted.is_empty(),
        "{code}: the valid twin is refused:\n{accepted}"
    );
}
