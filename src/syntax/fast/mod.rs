//! The fast path of the syntax stage: a hand-written lexer and recursive-descent parser for
//! valid Modelica text.
//!
//! Reads one file's text; produces the same AST (spans included) as pest's parse followed by
//! `build`, or `None` whenever it meets anything it does not read exactly as the grammar does:
//! a syntax error, an error the builder would report (end names, argument order, operator
//! chains), nesting deeper than [`MAX_DEPTH`], or a form it leaves to pest. On `None` the
//! caller parses with pest, which stays the reference and produces every diagnostic. So the
//! fast path only ever decides what a valid file means, never what an error says.
//!
//! Spans are computed as the builder computes them: from where pest's rule began to where
//! pest's rule ended, without trailing trivia. pest skips trivia before every element of a
//! sequence after the first, and keeps that skip when the element then matches nothing (an
//! optional part); `pos` follows those rules (`sk` is one such skip).

mod class;
mod composition;
mod equation;
mod expr;
mod lexer;
mod modification;

use super::ast::{Expr, FileId, Ident, Name, SmolStr, Span, StoredDefinition, StringLit};
use super::build::without_trailing_trivia;
use lexer::{K, Kw, Tok};

/// Deepest nesting of expressions, classes, modifications and equations read here; deeper
/// text goes to pest, whose own limit then decides.
const MAX_DEPTH: u32 = 120;

/// The AST of a whole file, or `None`: see the module comment.
pub(crate) fn parse(src: &str, file: FileId) -> Option<StoredDefinition> {
    let mut p = Fast::new(src, file)?;
    let def = p.stored_definition()?;
    Some(def)
}

/// The AST of one expression (the whole text), or `None`.
pub(crate) fn parse_expression(src: &str, file: FileId) -> Option<Expr> {
    let mut p = Fast::new(src, file)?;
    if src.starts_with('\u{FEFF}') {
        return None;
    }
    let e = p.expression()?;
    p.sk();
    p.at(K::Eof).then_some(e)
}

/// Parser state: the tokens, the next one, and pest's position (see the module comment).
pub(crate) struct Fast<'s> {
    src: &'s str,
    toks: Vec<Tok>,
    i: usize,
    pos: usize,
    file: FileId,
    depth: u32,
}

impl<'s> Fast<'s> {
    fn new(src: &'s str, file: FileId) -> Option<Fast<'s>> {
        Some(Fast {
            src,
            toks: lexer::lex(src)?,
            i: 0,
            pos: 0,
            file,
            depth: 0,
        })
    }

    fn peek(&self) -> K {
        self.toks[self.i].kind
    }

    /// The kind of the token after the next one.
    fn peek2(&self) -> K {
        self.toks.get(self.i + 1).map_or(K::Eof, |t| t.kind)
    }

    fn at(&self, k: K) -> bool {
        self.peek() == k
    }

    fn at_kw(&self, kw: Kw) -> bool {
        self.peek() == K::Kw(kw)
    }

    /// Where the next token begins: where a rule invoked now begins.
    fn here(&self) -> usize {
        self.toks[self.i].start as usize
    }

    /// pest's implicit skip of trivia between two elements of a sequence.
    fn sk(&mut self) {
        self.pos = self.here();
    }

    fn bump(&mut self) -> Tok {
        let t = self.toks[self.i];
        self.pos = t.end as usize;
        if t.kind != K::Eof {
            self.i += 1;
        }
        t
    }

    /// Skips, then consumes a token of kind `k` if it is next.
    fn eat(&mut self, k: K) -> bool {
        if self.at(k) {
            self.sk();
            self.bump();
            true
        } else {
            false
        }
    }

    fn eat_kw(&mut self, kw: Kw) -> bool {
        self.eat(K::Kw(kw))
    }

    /// Skips, then consumes a token of kind `k`, or gives up.
    fn expect(&mut self, k: K) -> Option<Tok> {
        if self.at(k) {
            self.sk();
            Some(self.bump())
        } else {
            None
        }
    }

    fn expect_kw(&mut self, kw: Kw) -> Option<Tok> {
        self.expect(K::Kw(kw))
    }

    /// The text of the next token, if it is an operator.
    fn op_text(&self) -> Option<&'s str> {
        let t = self.toks[self.i];
        (t.kind == K::Op).then(|| &self.src[t.start as usize..t.end as usize])
    }

    /// A rule's span as the builder computes it: from `start` to pest's position now.
    /// When the rule ended at a token (or after whitespace without comments) whose line
    /// holds no `/` up to it, the builder's trimming ends the span at that token: no scan.
    fn span(&self, start: usize) -> Span {
        let last = self.i.checked_sub(1).map(|j| self.toks[j]);
        let end = match last {
            Some(t)
                if t.clean
                    && t.end as usize > start
                    && !self.src.as_bytes()[t.end as usize..self.pos].contains(&b'/') =>
            {
                t.end as usize
            }
            _ => start + without_trailing_trivia(&self.src[start..self.pos.max(start)]),
        };
        Span::new(self.file, start, end)
    }

    /// A token's span as the builder computes it: it trims every pair's text as if it could
    /// end in a comment, which cuts a string or quoted name short where its last line holds
    /// `//` (`"a` newline `b // c"` spans `"a`); the same cut is made here.
    fn tok_span(&self, t: Tok) -> Span {
        let (start, end) = (t.start as usize, t.end as usize);
        let quoted = matches!(self.src.as_bytes().get(start), Some(b'"' | b'\''));
        let end = if quoted && !t.clean {
            start + without_trailing_trivia(&self.src[start..end])
        } else {
            end
        };
        Span::new(self.file, start, end)
    }

    fn text(&self, t: Tok) -> &'s str {
        &self.src[t.start as usize..t.end as usize]
    }

    /// Runs `f` one nesting level deeper, giving up past [`MAX_DEPTH`].
    fn nested<T>(&mut self, f: impl FnOnce(&mut Self) -> Option<T>) -> Option<T> {
        if self.depth >= MAX_DEPTH {
            return None;
        }
        self.depth += 1;
        let out = super::build::with_stack(|| f(self));
        self.depth -= 1;
        out
    }

    fn ident(&mut self) -> Option<Ident> {
        let t = self.expect(K::Ident)?;
        Some(Ident {
            name: SmolStr::new(self.text(t)),
            span: self.tok_span(t),
        })
    }

    fn string(&mut self) -> Option<StringLit> {
        let t = self.expect(K::Str)?;
        Some(StringLit {
            raw: self.src[t.start as usize + 1..t.end as usize - 1].to_string(),
            span: self.tok_span(t),
        })
    }

    /// `name = IDENT ("." IDENT)*`.
    fn name(&mut self) -> Option<Name> {
        let start = self.here();
        let mut parts = vec![self.ident()?];
        self.sk();
        while self.at(K::Dot) && self.peek2() == K::Ident {
            self.bump_dot_ident(&mut parts);
        }
        Some(Name {
            global: false,
            parts,
            span: self.span(start),
        })
    }

    fn bump_dot_ident(&mut self, parts: &mut Vec<Ident>) {
        self.eat(K::Dot);
        if let Some(i) = self.ident() {
            parts.push(i);
        }
    }

    /// `type_specifier = "."? name`.
    fn type_specifier(&mut self) -> Option<Name> {
        let start = self.here();
        let global = self.eat(K::Dot);
        let mut name = self.name()?;
        name.global = global;
        name.span = self.span(start);
        Some(name)
    }

    /// `description_string = (STRING ("+" STRING)*)?`, which begins after a skip.
    fn description_string(&mut self) -> Option<Vec<StringLit>> {
        self.sk();
        let mut strings = Vec::new();
        if self.at(K::Str) {
            strings.push(self.string()?);
            while self.op_text() == Some("+") && self.peek2() == K::Str {
                self.sk();
                self.bump();
                strings.push(self.string()?);
            }
        }
        Some(strings)
    }
}
