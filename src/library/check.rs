//! The rules a file of a package tree follows (Modelica 3.6, section 13.4).
//!
//! Reads one parsed file (and its text, to locate `within`) with what its place in the tree
//! says it must be: the enclosing package and the class name. Produces the index of the class
//! to use, and [`LibraryError`]s for a wrong `within`, a wrong class count or name, and a
//! `package.mo` whose class is not a package.

use super::error::{LibraryError, Within};
use crate::syntax::ast::{ClassDef, ClassKind, FileId, Span, StoredDefinition};

/// What a file's place in the tree says it defines.
pub(crate) struct Expect<'a> {
    pub path: &'a str,
    /// The enclosing package's full name; `None` at the top level.
    pub within: Option<&'a str>,
    /// The class name (the file or directory name).
    pub name: &'a str,
    /// The file is a `package.mo`.
    pub package: bool,
}

/// What the within clause says.
pub(crate) fn within_of(def: &StoredDefinition) -> Within {
    match &def.within {
        None => Within::Absent,
        Some(None) => Within::TopLevel,
        Some(Some(name)) => Within::Package(joined(name)),
    }
}

fn joined(name: &crate::syntax::ast::Name) -> String {
    let parts: Vec<&str> = name.parts.iter().map(|p| p.name.as_str()).collect();
    parts.join(".")
}

/// An error when the within clause does not name the enclosing package.
pub(crate) fn check_within(
    def: &StoredDefinition,
    text: &str,
    file: FileId,
    expect: &Expect,
) -> Option<LibraryError> {
    let found = within_of(def);
    let fits = match (&found, expect.within) {
        (Within::Absent | Within::TopLevel, None) => true,
        (Within::Package(p), Some(q)) => p == q,
        _ => false,
    };
    if fits {
        return None;
    }
    Some(LibraryError::WithinMismatch {
        path: expect.path.to_string(),
        expected: expect.within.map(str::to_string),
        span: within_span(def, text, file),
        found,
    })
}

/// The within clause, from `within` to the name or the `;`; without one, the header of the
/// first class (`model C`), or the start of the file.
fn within_span(def: &StoredDefinition, text: &str, file: FileId) -> Span {
    let keyword = skip_trivia(text, 0);
    match &def.within {
        Some(Some(name)) => Span::new(file, keyword, name.span.end as usize),
        Some(None) => {
            let after = skip_trivia(text, keyword + "within".len());
            let end = if text[after..].starts_with(';') {
                after + 1
            } else {
                after
            };
            Span::new(file, keyword, end)
        }
        None => match def.classes.first() {
            Some(c) => header(&c.class),
            None => Span::new(file, 0, 0),
        },
    }
}

/// A class's prefixes, keyword and name: `partial model C`.
fn header(class: &ClassDef) -> Span {
    Span {
        end: class.name.span.end,
        ..class.span
    }
}

/// The offset of the first byte from `at` that is not white space, a comment or a BOM.
fn skip_trivia(text: &str, mut at: usize) -> usize {
    loop {
        let rest = &text[at..];
        let trimmed = rest.trim_start_matches(|c: char| c.is_whitespace() || c == '\u{FEFF}');
        at += rest.len() - trimmed.len();
        if trimmed.starts_with("//") {
            at += trimmed.find('\n').unwrap_or(trimmed.len());
        } else if let Some(comment) = trimmed.strip_prefix("/*") {
            at += comment.find("*/").map_or(trimmed.len(), |end| end + 4);
        } else {
            return at;
        }
    }
}

/// The class a file of the tree stands for: its one class when that is named as expected.
/// Errors join `errors`; a `package.mo` class that is not a package is reported but used.
pub(crate) fn pick_class(
    def: &StoredDefinition,
    file: FileId,
    expect: &Expect,
    errors: &mut Vec<LibraryError>,
) -> Option<usize> {
    let index = named_class(def, file, expect, errors)?;
    let class = &def.classes[index].class;
    if expect.package && class.kind != ClassKind::Package {
        errors.push(LibraryError::NotAPackage {
            path: expect.path.to_string(),
            name: expect.name.to_string(),
            kind: class.kind,
            span: header(class),
        });
    }
    Some(index)
}

/// The index of the file's one class, when it has the expected name; with several classes,
/// the one with that name (reported all the same).
fn named_class(
    def: &StoredDefinition,
    file: FileId,
    expect: &Expect,
    errors: &mut Vec<LibraryError>,
) -> Option<usize> {
    let names: Vec<&str> = def
        .classes
        .iter()
        .map(|c| c.class.name.name.as_str())
        .collect();
    match names.as_slice() {
        [only] if *only == expect.name => Some(0),
        [only] => {
            errors.push(LibraryError::ClassNameMismatch {
                path: expect.path.to_string(),
                expected: expect.name.to_string(),
                found: only.to_string(),
                span: def.classes[0].class.name.span,
            });
            None
        }
        _ => {
            let second = def.classes.get(1).map(|c| c.class.name.span);
            errors.push(LibraryError::ClassCount {
                path: expect.path.to_string(),
                expected: expect.name.to_string(),
                found: names.iter().map(|n| n.to_string()).collect(),
                span: second.unwrap_or(Span::new(file, 0, 0)),
            });
            names.iter().position(|n| *n == expect.name)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::parse;

    fn expect<'a>(within: Option<&'a str>, name: &'a str, package: bool) -> Expect<'a> {
        Expect {
            path: "P/C.mo",
            within,
            name,
            package,
        }
    }

    fn within_error(text: &str, within: Option<&str>) -> Option<(Within, String)> {
        let def = parse(text, 0).unwrap();
        match check_within(&def, text, 0, &expect(within, "C", false))? {
            LibraryError::WithinMismatch { found, span, .. } => {
                Some((found, text[span.range()].to_string()))
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn within_must_name_the_enclosing_package() {
        assert_eq!(
            within_error("within P.Sub; model C end C;", Some("P.Sub")),
            None
        );
        assert_eq!(within_error("within; package C end C;", None), None);
        assert_eq!(within_error("package C end C;", None), None);
        let (found, shown) = within_error("within Q.R; model C end C;", Some("P")).unwrap();
        assert_eq!(
            (found, shown.as_str()),
            (Within::Package("Q.R".into()), "within Q.R")
        );
    }

    #[test]
    fn within_errors_point_at_the_clause_or_the_class_header() {
        let text = "// comment\n/* block */ within ; model C end C;";
        let (found, shown) = within_error(text, Some("P")).unwrap();
        assert_eq!((found, shown.as_str()), (Within::TopLevel, "within ;"));
        let (found, shown) = within_error("partial model C end C;", Some("P")).unwrap();
        assert_eq!((found, shown.as_str()), (Within::Absent, "partial model C"));
        let (_, shown) = within_error("within P; package C end C;", None).unwrap();
        assert_eq!(shown, "within P");
    }

    fn pick(text: &str, name: &str, package: bool) -> (Option<usize>, Vec<&'static str>) {
        let def = parse(text, 0).unwrap();
        let mut errors = Vec::new();
        let index = pick_class(&def, 0, &expect(Some("P"), name, package), &mut errors);
        (index, errors.iter().map(LibraryError::code).collect())
    }

    #[test]
    fn a_file_defines_exactly_one_class_with_its_name() {
        assert_eq!(pick("model C end C;", "C", false), (Some(0), vec![]));
        assert_eq!(pick("model D end D;", "C", false), (None, vec!["E0208"]));
        assert_eq!(pick("", "C", false), (None, vec!["E0207"]));
        assert_eq!(
            pick("model D end D; model C end C;", "C", false),
            (Some(1), vec!["E0207"])
        );
        assert_eq!(pick("model C end C;", "C", true), (Some(0), vec!["E0209"]));
        assert_eq!(pick("package C end C;", "C", true), (Some(0), vec![]));
    }

    #[test]
    fn trivia_is_skipped() {
        assert_eq!(skip_trivia("  // x\n /* y */ within", 0), 16);
        assert_eq!(skip_trivia("/* open", 0), 7);
    }
}
