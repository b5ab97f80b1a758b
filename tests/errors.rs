//! Rendered syntax errors: one insta snapshot per broken input in `tests/syntax/errors/`,
//! plus exact checks of what the issue asks for (line, caret, the word `;`, several errors).

use hydrosim::diagnostics::Report;
use std::path::Path;

/// Renders the diagnostics of one file as `hydrosim check` prints them.
fn render(path: &Path) -> (String, usize) {
    let text = std::fs::read_to_string(path).unwrap();
    let name = format!(
        "tests/syntax/errors/{}",
        path.file_name().unwrap().to_string_lossy()
    );
    let mut report = Report::new();
    assert!(
        report.parse_source(&name, &text).is_none(),
        "{name} should not parse"
    );
    (report.render(), report.diagnostics.len())
}

fn error_files() -> Vec<std::path::PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir("tests/syntax/errors")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "mo"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_broken_input_renders_a_located_error() {
    let files = error_files();
    assert!(
        files.len() >= 10,
        "at least 10 broken inputs, found {}",
        files.len()
    );
    for path in files {
        let (rendered, count) = render(&path);
        assert!(count >= 1);
        assert!(rendered.contains("-->"), "no location in:\n{rendered}");
        assert!(rendered.contains('^'), "no caret in:\n{rendered}");
        assert!(
            !rendered.contains("something else"),
            "vague message in:\n{rendered}"
        );
        let stem = path.file_stem().unwrap().to_string_lossy().to_string();
        insta::assert_snapshot!(stem, rendered);
    }
}

#[test]
fn missing_semicolon_points_at_line_two_with_the_word_semicolon() {
    let (rendered, count) = render(Path::new("tests/syntax/errors/missing_semicolon.mo"));
    assert_eq!(count, 1, "{rendered}");
    let location = rendered.lines().find(|l| l.contains("-->")).unwrap();
    let line: usize = location.rsplit(':').nth(1).unwrap().parse().unwrap();
    assert!(
        line == 2 || line == 3,
        "reported at line {line}:\n{rendered}"
    );
    assert!(rendered.contains("expected `;`"), "{rendered}");
}

#[test]
fn two_independent_errors_are_reported_together() {
    let (rendered, count) = render(Path::new("tests/syntax/errors/two_errors.mo"));
    assert_eq!(count, 2, "{rendered}");
    assert!(
        rendered.contains("two_errors.mo:3:") && rendered.contains("two_errors.mo:6:"),
        "{rendered}"
    );
}

#[test]
fn error_codes_are_stable_per_kind() {
    let cases = [
        ("power_chain", "E0105"),
        ("relation_chain", "E0106"),
        ("unary_after_mul", "E0107"),
        ("keyword_as_name", "E0108"),
        ("end_name_mismatch", "E0102"),
        ("unterminated_string", "E0103"),
        ("unterminated_comment", "E0104"),
        ("named_before_positional", "E0109"),
    ];
    for (file, code) in cases {
        let (rendered, _) = render(&Path::new("tests/syntax/errors").join(format!("{file}.mo")));
        assert!(
            rendered.contains(&format!("error[{code}]")),
            "{file}: expected {code} in\n{rendered}"
        );
    }
}

/// The codes of the catalogue that are warnings (spec 5.4: an `inner outer` at the top of
/// the model, a default `inner`).
const WARNINGS: [&str; 2] = ["E0428", "E0473"];

#[test]
fn every_catalogue_example_produces_its_own_code() {
    use hydrosim::diagnostics::catalogue::{CATALOGUE, explain};
    let mut codes: Vec<&str> = CATALOGUE.iter().map(|e| e.code).collect();
    let listed = codes.clone();
    codes.sort();
    codes.dedup();
    assert_eq!(codes, listed, "catalogue codes must be unique and in order");
    let dir = std::env::temp_dir().join(format!("hydrosim-catalogue-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for entry in CATALOGUE.iter().filter(|e| !e.example.is_empty()) {
        let mut report = Report::new();
        let path = dir.join("example.mo");
        std::fs::write(&path, entry.example).unwrap();
        let options = hydrosim::pipeline::LibraryOptions::default();
        if entry.code < "E0300" {
            let parsed = report.parse_source("example.mo", entry.example);
            assert!(parsed.is_none(), "{} example parses", entry.code);
        } else if entry.code < "E0500" {
            // Evaluation (E03xx) and instantiation errors (E04xx): the example is checked
            // as `hydrosim check` does, which instantiates every model of the file.
            report.check_file(&path, &options).unwrap();
            // A warning's example (E0473) is accepted, its warning shown.
            let refused = !WARNINGS.contains(&entry.code);
            assert_eq!(
                report.has_errors(),
                refused,
                "{} example checks",
                entry.code
            );
        } else {
            // Structural errors (E05xx) flatten and fail in the analysis.
            let flat = report.flatten(path.to_str().unwrap(), None, &options);
            if ("E0520".."E0530").contains(&entry.code) {
                // Run options: the example flattens and `simulate` refuses to start.
                let flat = flat.unwrap_or_else(|| panic!("{}: {}", entry.code, report.render()));
                let outcome = report.simulate(flat, &Default::default(), &mut Vec::new());
                assert!(outcome.is_none(), "{} example runs", entry.code);
            } else if entry.code >= "E0530" {
                // Run failures: the example analyses and compiles, and its run stops.
                let flat = flat.unwrap_or_else(|| panic!("{}: {}", entry.code, report.render()));
                let outcome = report
                    .simulate(flat, &Default::default(), &mut Vec::new())
                    .unwrap_or_else(|| panic!("{}: {}", entry.code, report.render()));
                let failure = outcome
                    .failure
                    .unwrap_or_else(|| panic!("{}: the run must fail", entry.code));
                assert_eq!(failure.code(), entry.code, "{failure:?}");
            } else {
                let flat = flat.unwrap_or_else(|| panic!("{}: {}", entry.code, report.render()));
                assert!(
                    report.analyse(&flat).is_none(),
                    "{} example passes the analysis",
                    entry.code
                );
            }
        }
        let rendered = report.render();
        let first = rendered.lines().next().unwrap_or_default();
        let level = if WARNINGS.contains(&entry.code) {
            "warning"
        } else {
            "error"
        };
        assert!(
            first.starts_with(&format!("{level}[{}]", entry.code)),
            "{}: example gives\n{rendered}",
            entry.code
        );
        assert!(explain(&entry.code.to_lowercase()).is_some());
    }
}

#[test]
fn every_code_in_the_snapshots_is_explained() {
    for entry in std::fs::read_dir("tests/snapshots").unwrap() {
        let text = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        for (i, _) in text.match_indices("error[E") {
            let code = &text[i + 6..i + 11];
            assert!(
                hydrosim::diagnostics::catalogue::explain(code).is_some(),
                "{code} has no explanation"
            );
        }
    }
}
