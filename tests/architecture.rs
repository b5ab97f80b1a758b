//! The pipeline only passes data forward: every module of `src/` imports only from the
//! modules before it in [`STAGES`], so no stage reaches back into a later one, and nothing
//! but the command line imports `diagnostics` (the words). Reads `src/**/*.rs`; test code
//! (`tests.rs`, `*_tests.rs`, `src/**/tests/`, and a `#[cfg(test)] mod` to the end of its
//! file) may import anything.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The top-level modules of `src/`, each after everything it may import from.
const STAGES: &[&str] = &[
    "syntax",
    "library",
    "eval",
    "flat",
    "instantiate",
    "symbolic",
    "structure",
    "solve",
    "runtime",
    "jit",
    "output",
    "pipeline",
    "diagnostics",
    "plot",
    "sweep",
    "docgen",
    "cli",
];

/// The top-level modules `text` imports through `crate::` (comments ignored).
fn imports_of(text: &str) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or_default();
        let mut rest = code;
        while let Some(at) = rest.find("crate::") {
            rest = &rest[at + "crate::".len()..];
            if let Some(group) = rest.strip_prefix('{') {
                found.extend(group_heads(group));
            } else {
                found.insert(ident(rest).to_string());
            }
        }
    }
    found.remove("");
    found
}

/// The first identifier of every path at the top level of a `{a::b, c, d::{e}}` group
/// (closed on the same line; a group over several lines is written one path a line).
fn group_heads(group: &str) -> Vec<String> {
    let (mut depth, mut heads, mut start) = (0, Vec::new(), true);
    for (i, ch) in group.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => start = true,
            c if start && depth == 0 && !c.is_whitespace() => {
                heads.push(ident(&group[i..]).to_string());
                start = false;
            }
            _ => {}
        }
    }
    heads
}

fn ident(text: &str) -> &str {
    let end = text
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(text.len());
    &text[..end]
}

/// The code of a file without its `#[cfg(test)] mod ...` (to the end of the file).
fn without_test_module(text: &str) -> &str {
    let mut offset = 0;
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    for (i, line) in lines.iter().enumerate() {
        let next = lines.get(i + 1).map_or("", |l| l.trim_start());
        if line.trim() == "#[cfg(test)]" && next.starts_with("mod ") {
            return &text[..offset];
        }
        offset += line.len();
    }
    text
}

fn is_test_file(path: &Path) -> bool {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or_default();
    name == "tests.rs"
        || name.ends_with("_tests.rs")
        || path.components().any(|c| c.as_os_str() == "tests")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level module a file of `src/` belongs to (`None` for `lib.rs`, the root).
fn module_of(src: &Path, path: &Path) -> Option<String> {
    let relative = path.strip_prefix(src).unwrap();
    let first = relative.components().next()?.as_os_str().to_str()?;
    let module = first.strip_suffix(".rs").unwrap_or(first);
    (module != "lib").then(|| module.to_string())
}

/// Every import of a later stage, as `file: module imports later`.
fn backward_imports(src: &Path) -> Vec<String> {
    let rank = |m: &str| STAGES.iter().position(|s| *s == m);
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut found = Vec::new();
    for path in files.iter().filter(|p| !is_test_file(p)) {
        let Some(module) = module_of(src, path) else {
            continue;
        };
        let Some(own) = rank(&module) else {
            found.push(format!(
                "src/{module} is not in STAGES: add it where it belongs"
            ));
            continue;
        };
        let text = std::fs::read_to_string(path).unwrap();
        for import in imports_of(without_test_module(&text)) {
            match rank(&import) {
                Some(r) if r > own => found.push(format!(
                    "{}: `{module}` imports `{import}`, a later stage",
                    path.display()
                )),
                _ => {}
            }
        }
    }
    found.dedup();
    found
}

#[test]
fn no_module_imports_from_a_later_stage() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let found = backward_imports(&src);
    assert!(found.is_empty(), "backward imports:\n{}", found.join("\n"));
}

#[test]
fn the_scanner_sees_plain_grouped_and_nested_imports_but_not_comments() {
    let text = "use crate::diagnostics::Report;\n\
                use crate::{flat::FlatModel, solve::{Method, Stats}};\n\
                // crate::cli in a comment\n\
                let x = crate::runtime::compile(a, b);\n";
    let found: Vec<String> = imports_of(text).into_iter().collect();
    assert_eq!(found, ["diagnostics", "flat", "runtime", "solve"]);
    let with_tests = "use crate::syntax::ast;\n#[cfg(test)]\nmod tests {\n    use crate::cli;\n}\n";
    let found: Vec<String> = imports_of(without_test_module(with_tests))
        .into_iter()
        .collect();
    assert_eq!(found, ["syntax"]);
}

#[test]
fn a_backward_import_in_a_stage_is_found() {
    // A scratch `src/` whose `structure` reads the words of `diagnostics`.
    let dir = std::env::temp_dir().join(format!("hydrosim-arch-{}", std::process::id()));
    let src = dir.join("src");
    std::fs::create_dir_all(src.join("structure")).unwrap();
    std::fs::write(src.join("lib.rs"), "pub mod structure;\n").unwrap();
    std::fs::write(
        src.join("structure/expr.rs"),
        "use crate::syntax::ast::Span;\nuse crate::diagnostics::call_failure_text;\n",
    )
    .unwrap();
    let found = backward_imports(&src);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].contains("`structure` imports `diagnostics`"),
        "{found:?}"
    );
}
