//! Words for library loading errors.
//!
//! Reads a [`LibraryError`] (plain data from `library`); produces a codespan diagnostic:
//! located at a span when the error has one, otherwise a message naming the paths.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use super::syntax_diagnostic;
use crate::library::{LibraryError, RootOrigin, Within};
use crate::syntax::ast::{ClassKind, FileId, Span};

pub fn library_diagnostic(e: &LibraryError) -> Diagnostic<FileId> {
    let d = Diagnostic::error().with_code(e.code());
    use LibraryError::*;
    match e {
        MissingRoot { .. }
        | Unreadable { .. }
        | RootIsPackage { .. }
        | SymlinkOutsideRoot { .. }
        | SymlinkCycle { .. } => tree_diagnostic(e, d),
        WithinMismatch { .. }
        | ClassCount { .. }
        | ClassNameMismatch { .. }
        | NotAPackage { .. } => file_diagnostic(e, d),
        DuplicateClass { .. } | OrderEntryMissing { .. } | OrderEntryTwice { .. } => {
            package_diagnostic(e, d)
        }
        NotUtf8 { file, at } => not_utf8(d, *file, *at),
        Syntax(e) => syntax_diagnostic(e),
    }
}

/// Roots, directories and links.
fn tree_diagnostic(e: &LibraryError, d: Diagnostic<FileId>) -> Diagnostic<FileId> {
    match e {
        LibraryError::MissingRoot { path, origin } => d
            .with_message(format!(
                "library directory `{path}` does not exist or is not a directory"
            ))
            .with_notes(vec![format!("it {}", origin_words(*origin))]),
        LibraryError::Unreadable { path, reason } => {
            d.with_message(format!("cannot read `{path}`: {reason}"))
        }
        LibraryError::RootIsPackage { path, origin } => root_is_package(d, path, *origin),
        LibraryError::SymlinkOutsideRoot { path, target, root } => d
            .with_message(format!(
                "skipped `{path}`: the link leads outside the library directory"
            ))
            .with_notes(vec![format!(
                "it leads to `{target}`, which is not inside `{root}`; links are followed \
                 only within a library directory"
            )]),
        LibraryError::SymlinkCycle { path, target } => d
            .with_message(format!(
                "skipped `{path}`: the link leads back into a directory being loaded"
            ))
            .with_notes(vec![format!("it leads to `{target}`")]),
        _ => unreachable!("library_diagnostic sends only tree errors here"),
    }
}

/// What one file of a package tree says.
fn file_diagnostic(e: &LibraryError, d: Diagnostic<FileId>) -> Diagnostic<FileId> {
    match e {
        LibraryError::WithinMismatch {
            path,
            expected,
            found,
            span,
        } => within_mismatch(d, path, expected.as_deref(), found, *span),
        LibraryError::ClassCount {
            path,
            expected,
            found,
            span,
        } => class_count(d, path, expected, found, *span),
        LibraryError::ClassNameMismatch {
            path,
            expected,
            found,
            span,
        } => class_name_mismatch(d, path, expected, found, *span),
        LibraryError::NotAPackage {
            path,
            name,
            kind,
            span,
        } => not_a_package(d, path, name, *kind, *span),
        _ => unreachable!("library_diagnostic sends only file errors here"),
    }
}

/// A package's members and `package.order`.
fn package_diagnostic(e: &LibraryError, d: Diagnostic<FileId>) -> Diagnostic<FileId> {
    match e {
        LibraryError::DuplicateClass {
            name,
            used,
            ignored,
        } => d
            .with_message(format!(
                "class `{name}` is defined twice: in `{used}` and in `{ignored}`"
            ))
            .with_notes(vec![format!(
                "`{used}` is used and `{ignored}` is ignored; remove or rename one of them"
            )]),
        LibraryError::OrderEntryMissing {
            package,
            name,
            span,
        } => order_entry_missing(d, package, name, *span),
        LibraryError::OrderEntryTwice {
            package,
            name,
            span,
            first,
        } => d
            .with_message(format!(
                "`package.order` of `{package}` lists `{name}` twice"
            ))
            .with_labels(vec![
                label(*span, "listed again here".into()),
                Label::secondary(first.file, first.range()).with_message("first listed here"),
            ])
            .with_notes(vec!["list each name once: remove the second line".into()]),
        _ => unreachable!("library_diagnostic sends only package errors here"),
    }
}

fn root_is_package(d: Diagnostic<FileId>, path: &str, origin: RootOrigin) -> Diagnostic<FileId> {
    d.with_message(format!(
        "library directory `{path}` is itself a package: it holds `package.mo`"
    ))
    .with_notes(vec![
        format!("it {}", origin_words(origin)),
        "a library directory holds packages (`Name/package.mo` or `Name.mo`): \
         give its parent directory instead"
            .into(),
    ])
}

fn class_name_mismatch(
    d: Diagnostic<FileId>,
    path: &str,
    expected: &str,
    found: &str,
    span: Span,
) -> Diagnostic<FileId> {
    d.with_message(format!(
        "`{path}` defines `{found}`, but its name says it defines `{expected}`"
    ))
    .with_labels(vec![label(span, format!("expected `{expected}`"))])
    .with_notes(vec![format!(
        "in a package directory the class of `{expected}.mo` (or of \
         `{expected}/package.mo`) is named `{expected}`: rename the class or the file"
    )])
}

fn not_a_package(
    d: Diagnostic<FileId>,
    path: &str,
    name: &str,
    kind: ClassKind,
    span: Span,
) -> Diagnostic<FileId> {
    d.with_message(format!(
        "`{path}` defines {} `{name}`, but a `package.mo` defines a package",
        kind_words(kind)
    ))
    .with_labels(vec![label(span, "not a package".into())])
    .with_notes(vec![format!(
        "write `package {name}`, or store the {} as `{name}.mo`",
        kind.keyword()
    )])
}

fn order_entry_missing(
    d: Diagnostic<FileId>,
    package: &str,
    name: &str,
    span: Span,
) -> Diagnostic<FileId> {
    d.with_message(format!(
        "`package.order` of `{package}` lists `{name}`, which `{package}` does not have"
    ))
    .with_labels(vec![label(span, format!("no class or constant `{name}`"))])
    .with_notes(vec![format!(
        "remove the line, or add `{name}.mo` to the directory of `{package}`"
    )])
}

/// The driver's wording for the same problem (code `E0001`).
fn not_utf8(d: Diagnostic<FileId>, file: FileId, at: usize) -> Diagnostic<FileId> {
    d.with_message("the file is not UTF-8 text")
        .with_labels(vec![
            Label::primary(file, at..at).with_message("first byte that is not UTF-8"),
        ])
        .with_notes(vec![
            "Modelica files are stored as UTF-8; convert the file, e.g. `iconv -f latin1 -t utf-8`"
                .into(),
        ])
}

fn within_mismatch(
    d: Diagnostic<FileId>,
    path: &str,
    expected: Option<&str>,
    found: &Within,
    span: Span,
) -> Diagnostic<FileId> {
    let (message, label_text) = match found {
        Within::Absent => (
            format!("`{path}` has no `within` clause"),
            "no `within` clause before this class".to_string(),
        ),
        Within::TopLevel => (
            format!("`{path}` says `within;`"),
            "says the top level".to_string(),
        ),
        Within::Package(p) => (
            format!("`{path}` says `within {p};`"),
            format!("says package `{p}`"),
        ),
    };
    let (message, note) = match expected {
        Some(q) => (
            format!("{message}, but the file is in package `{q}`"),
            format!("a file in the directory of package `{q}` begins with `within {q};`"),
        ),
        None => (
            format!("{message}, but the file is at the top level of its library"),
            "a top-level file begins with `within;` or has no within clause".to_string(),
        ),
    };
    d.with_message(message)
        .with_labels(vec![label(span, label_text)])
        .with_notes(vec![note])
}

fn class_count(
    d: Diagnostic<FileId>,
    path: &str,
    expected: &str,
    found: &[String],
    span: Span,
) -> Diagnostic<FileId> {
    let d = match found {
        [] => d
            .with_message(format!(
                "`{path}` defines no class; it should define `{expected}`"
            ))
            .with_labels(vec![label(span, "no class in this file".into())]),
        _ => d
            .with_message(format!(
                "`{path}` defines {} classes ({}); a file in a package directory defines one",
                found.len(),
                quoted_list(found)
            ))
            .with_labels(vec![label(span, "a second class".into())]),
    };
    d.with_notes(vec![format!(
        "the file should define only `{expected}`; give each other class its own file `Name.mo`"
    )])
}

fn label(span: Span, message: String) -> Label<FileId> {
    Label::primary(span.file, span.range()).with_message(message)
}

fn quoted_list(names: &[String]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    quoted.join(", ")
}

fn origin_words(origin: RootOrigin) -> &'static str {
    match origin {
        RootOrigin::Lib => "was given with `--lib`",
        RootOrigin::ModelicaPath => "is listed in the `MODELICAPATH` environment variable",
        RootOrigin::Embedded => "is built into hydrosim",
    }
}

/// `a model`, `an operator`, ...
fn kind_words(kind: ClassKind) -> String {
    let keyword = kind.keyword();
    let article = if keyword.starts_with(['a', 'e', 'o']) {
        "an"
    } else {
        "a"
    };
    format!("{article} {keyword}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn articles_follow_the_keyword() {
        assert_eq!(kind_words(ClassKind::Model), "a model");
        assert_eq!(
            kind_words(ClassKind::ExpandableConnector),
            "an expandable connector"
        );
        assert_eq!(kind_words(ClassKind::OperatorRecord), "an operator record");
    }

    #[test]
    fn every_error_has_its_code_and_a_message() {
        let errors = [
            LibraryError::MissingRoot {
                path: "x".into(),
                origin: RootOrigin::ModelicaPath,
            },
            LibraryError::DuplicateClass {
                name: "P.C".into(),
                used: "P/C/package.mo".into(),
                ignored: "P/C.mo".into(),
            },
        ];
        let d0 = library_diagnostic(&errors[0]);
        assert_eq!(d0.code.as_deref(), Some("E0201"));
        assert!(d0.notes[0].contains("MODELICAPATH"));
        let d1 = library_diagnostic(&errors[1]);
        assert_eq!(d1.code.as_deref(), Some("E0210"));
        assert!(d1.message.contains("`P/C/package.mo`") && d1.message.contains("`P/C.mo`"));
    }
}
