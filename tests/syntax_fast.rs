//! The fast parser (`syntax::parse`'s hand-written path) against the reference, pest and the
//! AST builder (`syntax::parse_with_pest`): on every `.mo` file of the repository (stdlib/,
//! models/, tests/) and of the Modelica Standard Library when `MODELICAPATH` has it, and on
//! random token soups. Wherever the fast path returns a tree, pest must accept the text and
//! build the same tree, spans included (compared through `Debug`, which prints spans); and
//! `parse` as a whole must answer exactly as pest does, errors included.

use std::path::{Path, PathBuf};

use hydrosim::syntax::{
    parse, parse_expression, parse_expression_with_pest, parse_fast_only, parse_with_pest,
};
use proptest::prelude::*;

fn mo_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            mo_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "mo") {
            out.push(path);
        }
    }
}

/// What one file says about the two parsers.
#[derive(Default)]
struct Tally {
    files: usize,
    fast: usize,
    /// Valid for pest (no error at all) but left to pest by the fast path.
    valid_left_to_pest: Vec<PathBuf>,
}

/// Compares the two parsers on one file; panics with the file's name on a difference.
fn compare(path: &Path, tally: &mut Tally) {
    let Ok(text) = std::fs::read_to_string(path) else {
        return;
    };
    tally.files += 1;
    let reference = parse_with_pest(&text, 0);
    match parse_fast_only(&text, 0) {
        Some(fast) => {
            tally.fast += 1;
            let reference = reference
                .as_ref()
                .unwrap_or_else(|e| panic!("{}: fast path accepts, pest: {e:?}", path.display()));
            assert_eq!(
                format!("{fast:?}"),
                format!("{reference:?}"),
                "{}: the trees differ",
                path.display()
            );
        }
        None if reference.is_ok() => tally.valid_left_to_pest.push(path.to_path_buf()),
        None => {}
    }
    assert_eq!(
        format!("{:?}", parse(&text, 0)),
        format!("{reference:?}"),
        "{}: parse differs from pest",
        path.display()
    );
}

#[test]
fn repository_files_parse_to_the_same_tree_as_pest() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["stdlib", "models", "tests", "examples", "benches"] {
        mo_files(&root.join(dir), &mut files);
    }
    let mut tally = Tally::default();
    for path in &files {
        compare(path, &mut tally);
    }
    eprintln!(
        "{} files, {} through the fast path, valid but left to pest: {:?}",
        tally.files, tally.fast, tally.valid_left_to_pest
    );
    assert!(tally.files > 100, "the corpus was found");
    assert!(
        tally.valid_left_to_pest.is_empty(),
        "valid files the fast path leaves to pest: {:?}",
        tally.valid_left_to_pest
    );
}

/// The `MODELICAPATH` root that holds `Modelica/package.mo`, if any.
fn msl_root() -> Option<PathBuf> {
    let path = std::env::var_os("MODELICAPATH")?;
    let root = std::env::split_paths(&path).find(|p| p.join("Modelica/package.mo").is_file());
    if root.is_none() {
        eprintln!("skipped: no Modelica/package.mo on MODELICAPATH");
    }
    root
}

#[test]
fn standard_library_files_parse_to_the_same_tree_as_pest() {
    let Some(root) = msl_root() else {
        eprintln!("skipped: the Modelica Standard Library is not on MODELICAPATH");
        return;
    };
    let mut files = Vec::new();
    mo_files(&root, &mut files);
    let mut tally = Tally::default();
    for path in &files {
        compare(path, &mut tally);
    }
    eprintln!(
        "{} files, {} through the fast path, valid but left to pest: {:?}",
        tally.files, tally.fast, tally.valid_left_to_pest
    );
    assert!(
        tally.valid_left_to_pest.is_empty(),
        "valid files the fast path leaves to pest: {:?}",
        tally.valid_left_to_pest
    );
}

/// Pieces of Modelica text, joined at random into files and expressions.
const VOCABULARY: &[&str] = &[
    "model",
    "end",
    "M",
    "x",
    "y",
    "'q x'",
    "Real",
    "parameter",
    "equation",
    "algorithm",
    "initial",
    "der",
    "if",
    "then",
    "elseif",
    "else",
    "for",
    "in",
    "loop",
    "while",
    "when",
    "elsewhen",
    "connect",
    "extends",
    "import",
    "redeclare",
    "replaceable",
    "constrainedby",
    "each",
    "final",
    "break",
    "annotation",
    "function",
    "record",
    "package",
    "type",
    "enumeration",
    "input",
    "output",
    "flow",
    "not",
    "and",
    "or",
    "true",
    "false",
    "1",
    "2.5",
    "1e3",
    ".5",
    "\"s\"",
    "\"a\nb // c\"",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ";",
    ",",
    ".",
    ":",
    "=",
    ":=",
    "==",
    "<",
    "<=",
    "<>",
    "+",
    "-",
    "*",
    "/",
    "^",
    ".*",
    ".^",
    ".+",
    " ",
    "\n",
    "// c\n",
    "/* c */",
    "end M",
    "x = 1",
    "(start = 1)",
    "f(x)",
    "x[1]",
    "a.b",
    "*/",
    "'",
];

fn soup() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(VOCABULARY), 0..30).prop_map(|words| {
        let mut text = String::new();
        for w in words {
            text.push_str(w);
            text.push(' ');
        }
        text
    })
}

fn same_answer(text: &str) -> Result<(), TestCaseError> {
    let reference = parse_with_pest(text, 0);
    if let Some(fast) = parse_fast_only(text, 0) {
        prop_assert!(reference.is_ok(), "fast accepts, pest: {reference:?}");
        prop_assert_eq!(
            format!("{fast:?}"),
            format!("{:?}", reference.as_ref().unwrap())
        );
    }
    prop_assert_eq!(format!("{:?}", parse(text, 0)), format!("{reference:?}"));
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn token_soups_in_a_class_answer_as_pest_does(body in soup(), eqs in soup()) {
        same_answer(&format!("model M\n  {body}\nequation\n  {eqs}\nend M;\n"))?;
    }

    #[test]
    fn bare_token_soups_answer_as_pest_does(text in soup()) {
        same_answer(&text)?;
    }

    #[test]
    fn expression_soups_answer_as_pest_does(text in soup()) {
        prop_assert_eq!(
            format!("{:?}", parse_expression(&text, 0)),
            format!("{:?}", parse_expression_with_pest(&text, 0))
        );
    }
}

/// Nesting far beyond the fast path's depth limit: the answer is pest's (its error or its
/// tree), and nothing overflows.
#[test]
fn deep_nesting_is_left_to_pest() {
    for depth in [100, 200, 1000, 5000] {
        let text = format!(
            "model M Real x = {}1{}; end M;",
            "(".repeat(depth),
            ")".repeat(depth)
        );
        assert_eq!(
            format!("{:?}", parse(&text, 0)),
            format!("{:?}", parse_with_pest(&text, 0)),
            "depth {depth}"
        );
    }
}
