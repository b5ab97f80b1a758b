//! pest pairs -> typed AST.
//!
//! Reads the pair tree of one successful parse of `grammar/modelica.pest`; produces the AST
//! of `syntax::ast` and the errors that the grammar leaves to it (end names that do not match,
//! argument order). The shape of the pairs is fixed by the grammar, so a pair that is not
//! where the grammar puts it is a bug here, reported by `expect`.

mod class;
mod equation;
mod expr;
mod modification;
pub(crate) mod operators;

use pest::iterators::{Pair, Pairs};
use std::iter::Peekable;

use super::ast::{FileId, Ident, Name, SmolStr, Span, StringLit};
use super::error::{SyntaxError, SyntaxErrorKind};
use super::grammar::Rule;

pub(crate) type P<'i> = Pair<'i, Rule>;

/// Stack kept free before recursing into a nested construct, and the size of each extra
/// segment: deep but legal nesting grows the stack on the heap instead of overflowing it.
const RED_ZONE: usize = 128 * 1024;
const STACK_SEGMENT: usize = 4 * 1024 * 1024;

pub(crate) fn with_stack<T>(f: impl FnOnce() -> T) -> T {
    stacker::maybe_grow(RED_ZONE, STACK_SEGMENT, f)
}

pub(crate) struct Builder {
    file: FileId,
    pub(crate) errors: Vec<SyntaxError>,
}

impl Builder {
    pub(crate) fn new(file: FileId) -> Builder {
        Builder {
            file,
            errors: Vec::new(),
        }
    }

    /// The pair's span without the whitespace and comments that pest's implicit skipping
    /// leaves at its end when the rule ends with an optional part that matched nothing.
    fn span(&self, p: &P) -> Span {
        let s = p.as_span();
        Span::new(
            self.file,
            s.start(),
            s.start() + without_trailing_trivia(p.as_str()),
        )
    }

    fn error(&mut self, kind: SyntaxErrorKind, span: Span) {
        self.errors.push(SyntaxError::new(kind, span));
    }

    fn ident(&self, p: P) -> Ident {
        Ident {
            name: SmolStr::new(p.as_str()),
            span: self.span(&p),
        }
    }

    /// `name`: `A.B.C`.
    fn name(&self, p: P) -> Name {
        let span = self.span(&p);
        Name {
            global: false,
            parts: p.into_inner().map(|i| self.ident(i)).collect(),
            span,
        }
    }

    /// `type_specifier`: `[.] name`.
    fn type_specifier(&self, p: P) -> Name {
        let span = self.span(&p);
        let mut c = Cursor::new(p);
        let global = c.flag(Rule::root_dot);
        let mut name = self.name(c.next());
        name.global = global;
        name.span = span;
        name
    }

    fn string(&self, p: P) -> StringLit {
        let text = p.as_str();
        StringLit {
            raw: text[1..text.len() - 1].to_string(),
            span: self.span(&p),
        }
    }

    fn description_string(&self, p: P) -> Vec<StringLit> {
        p.into_inner().map(|s| self.string(s)).collect()
    }
}

/// Length of `text` without trailing whitespace and comments.
pub(crate) fn without_trailing_trivia(text: &str) -> usize {
    let mut end = text.len();
    loop {
        let trimmed = text[..end].trim_end().len();
        if text[..trimmed].ends_with("*/")
            && let Some(open) = text[..trimmed - 2].rfind("/*")
        {
            end = open;
            continue;
        }
        let line_start = text[..trimmed].rfind('\n').map_or(0, |i| i + 1);
        match line_comment_start(&text[line_start..trimmed]) {
            Some(at) => end = line_start + at,
            None => return trimmed,
        }
    }
}

/// Where a `//` comment begins on one line, outside string literals.
fn line_comment_start(line: &str) -> Option<usize> {
    let bytes = line.as_bytes();
    let (mut in_string, mut escaped) = (false, false);
    for (i, &b) in bytes.iter().enumerate() {
        match b {
            _ if escaped => escaped = false,
            b'\\' if in_string => escaped = true,
            b'"' => in_string = !in_string,
            b'/' if !in_string && bytes.get(i + 1) == Some(&b'/') => return Some(i),
            _ => {}
        }
    }
    None
}

/// Walks the children of one pair in order, taking optional ones by rule.
pub(crate) struct Cursor<'i> {
    pairs: Peekable<Pairs<'i, Rule>>,
}

impl<'i> Cursor<'i> {
    pub(crate) fn new(p: P<'i>) -> Cursor<'i> {
        Cursor {
            pairs: p.into_inner().peekable(),
        }
    }

    /// The next child if it is a `rule`.
    pub(crate) fn take(&mut self, rule: Rule) -> Option<P<'i>> {
        match self.pairs.peek() {
            Some(p) if p.as_rule() == rule => self.pairs.next(),
            _ => None,
        }
    }

    /// Whether the next child is a `rule` (a keyword flag such as `partial`), consuming it.
    pub(crate) fn flag(&mut self, rule: Rule) -> bool {
        self.take(rule).is_some()
    }

    /// The next child, which the grammar guarantees.
    pub(crate) fn next(&mut self) -> P<'i> {
        self.pairs
            .next()
            .expect("grammar guarantees another child here")
    }

    /// The remaining children.
    pub(crate) fn rest(self) -> impl Iterator<Item = P<'i>> {
        self.pairs
    }
}
