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
    // What the builder's trimming of trailing comments can trip over.
    "'a//b'",
    "'q\\'r'",
    "\"/* s */\"",
    "/* \" */",
    "/* // */",
    "\"x\\\"y\"",
    "\"u\n// v\"",
    "\r\n",
    "/**/",
    "//\n",
    "a /* */ . b",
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

/// Trivia put into valid files: comments holding quotes, slashes and stars, line breaks.
const TRIVIA: &[&str] = &[
    "// c \"q\n",
    "/* \" */",
    "/* // */",
    "/**/",
    "\n",
    "\r\n",
    "\t",
    "// 'x' /*\n",
    "/* a\n b */",
];

fn form_texts() -> Vec<String> {
    let mut files = Vec::new();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    mo_files(&root.join("tests/syntax/forms"), &mut files);
    mo_files(&root.join("tests/syntax/packages"), &mut files);
    files
        .iter()
        .filter_map(|f| std::fs::read_to_string(f).ok())
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Valid files with trivia inserted at random blanks (inside strings and comments too):
    /// mostly still valid, so the fast path's spans meet the builder's trimming.
    #[test]
    fn valid_files_with_random_trivia_answer_as_pest_does(
        file in any::<prop::sample::Index>(),
        inserts in prop::collection::vec(
            (any::<prop::sample::Index>(), prop::sample::select(TRIVIA)),
            1..12,
        ),
    ) {
        let texts = form_texts();
        let mut text = texts[file.index(texts.len())].clone();
        for (at, trivia) in inserts {
            let blanks: Vec<usize> = text
                .bytes()
                .enumerate()
                .filter(|(_, b)| *b == b' ' || *b == b'\n')
                .map(|(i, _)| i)
                .collect();
            if blanks.is_empty() {
                break;
            }
            text.insert_str(blanks[at.index(blanks.len())], trivia);
        }
        same_answer(&text)?;
    }
}

/// Every trivia item at every fifth blank of every form file: the random test's cases made
/// systematic, and a check that such texts do reach the fast path (the test is not vacuous).
#[test]
fn valid_files_with_trivia_at_every_fifth_blank_parse_as_pest_does() {
    let mut through_fast_path = 0;
    for text in form_texts() {
        for trivia in TRIVIA {
            let mut out = String::new();
            for (k, piece) in text.split(' ').enumerate() {
                if k > 0 {
                    out.push(' ');
                    if k % 5 == 0 {
                        out.push_str(trivia);
                    }
                }
                out.push_str(piece);
            }
            if let Some(fast) = parse_fast_only(&out, 0) {
                through_fast_path += 1;
                let reference =
                    parse_with_pest(&out, 0).expect("pest accepts what the fast path does");
                assert_eq!(format!("{fast:?}"), format!("{reference:?}"), "{out}");
            }
            assert_eq!(
                format!("{:?}", parse(&out, 0)),
                format!("{:?}", parse_with_pest(&out, 0))
            );
        }
    }
    assert!(
        through_fast_path > 50,
        "only {through_fast_path} texts took the fast path"
    );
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

/// Spans that end after a division, after a `//` inside a string, or before a comment on the
/// same line: the fast path skips the builder's trimming only where the line holds no `//`,
/// and must build the same spans as pest wherever it does.
#[test]
fn spans_after_divisions_and_comments_on_one_line_are_as_pest_builds_them() {
    let text = "model M \"a/b\"\n  Real a = 1 / 2 \"d/e\" /* / */;\n  Real b = 3 / 4 // c / d\n  ;\n  \
                Real c = 'q/r' / 2 \"x//y\";\n  parameter String s = \"a // b\n c\" / 1 \
                annotation(x = 1/2);\nequation\n  a = b / c / (a - b) /* x */;\n  b = a ./ c // t\n  \
                ;\n  c = a / b; // e\n  a = b/c;\n  b = 'p//q' + a / 2;\nend M;\n";
    let fast = parse_fast_only(text, 0).expect("the fast path reads it");
    let reference = parse_with_pest(text, 0).expect("pest reads it");
    assert_eq!(format!("{fast:?}"), format!("{reference:?}"));
}

/// The tree's sizes the parser's speed depends on (docs/performance.md section 7): an
/// `Expr` within 64 bytes (it was 128 with the call arguments unboxed; every operand of
/// an operator is one boxed `Expr`), an identifier no larger than a `String` and its span.
#[test]
fn expression_and_identifier_sizes_stay_small() {
    use hydrosim::syntax::ast::{Expr, Ident};
    assert!(
        std::mem::size_of::<Expr>() <= 64,
        "{}",
        std::mem::size_of::<Expr>()
    );
    assert!(
        std::mem::size_of::<Ident>() <= 40,
        "{}",
        std::mem::size_of::<Ident>()
    );
}
