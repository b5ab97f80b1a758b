//! Entry points of the syntax stage: text -> AST, with error recovery.
//!
//! Reads one file's text. The fast path (`fast`: a hand-written lexer and recursive-descent
//! parser) reads it first and, for valid text, returns the AST that pest and `build` would
//! make. Otherwise pest parses it; on success `build` makes the AST. On failure the
//! error is diagnosed (`recovery::diagnose`), the text is repaired in a copy of the same length (a
//! missing `;` inserted, or the broken statement blanked out) and parsed again, so several
//! independent errors are reported together. Offsets never move, so every span points into
//! the original text.

use pest::Parser;
use std::borrow::Cow;
use std::sync::Mutex;

use super::ast::{Expr, FileId, Span, StoredDefinition};
use super::build::Builder;
use super::error::{SyntaxError, SyntaxErrorKind};
use super::grammar::{ModelicaParser, Rule};
use super::recovery::{Repair, diagnose};

/// At most this many errors are reported for one file; after that recovery stops.
const MAX_ERRORS: usize = 20;
/// Deepest parse tree accepted. One level of parentheses is 13 grammar levels, so this
/// allows about 750 nested parentheses; it bounds the depth of every AST, so that dropping,
/// printing and later stages never recurse deeper than a thread's stack allows.
const MAX_PAIR_DEPTH: usize = 10_000;
/// Largest file accepted: spans are 32-bit offsets.
const MAX_FILE_BYTES: usize = u32::MAX as usize / 2;
/// pest recurses once per nesting level; parsing runs on a stack of this size (reserved, not
/// committed) and pest's own guard turns deeper nesting into an error.
const PARSER_STACK: usize = 256 * 1024 * 1024;

/// Parses a whole file (a Modelica `stored-definition`).
pub fn parse(source: &str, file: FileId) -> Result<StoredDefinition, Vec<SyntaxError>> {
    if source.len() <= MAX_FILE_BYTES
        && let Some(def) = super::fast::parse(source, file)
    {
        return Ok(def);
    }
    parse_with_pest(source, file)
}

/// The fast path alone: the AST when it reads the text, `None` when it leaves it to pest
/// (for tests and benchmarks that compare the two).
pub fn parse_fast_only(source: &str, file: FileId) -> Option<StoredDefinition> {
    (source.len() <= MAX_FILE_BYTES)
        .then(|| super::fast::parse(source, file))
        .flatten()
}

/// Parses a whole file with pest and the builder only: the reference the fast path is
/// tested against, and the parser of every text the fast path leaves alone.
pub fn parse_with_pest(source: &str, file: FileId) -> Result<StoredDefinition, Vec<SyntaxError>> {
    parse_rule(source, file, Rule::stored_definition, |b, p| {
        b.stored_definition(p)
    })
}

/// Parses one expression, for tests, `--set` values and tools.
pub fn parse_expression(source: &str, file: FileId) -> Result<Expr, Vec<SyntaxError>> {
    if source.len() <= MAX_FILE_BYTES
        && let Some(expr) = super::fast::parse_expression(source, file)
    {
        return Ok(expr);
    }
    parse_expression_with_pest(source, file)
}

/// [`parse_expression`] with pest and the builder only (the fast path's reference).
pub fn parse_expression_with_pest(source: &str, file: FileId) -> Result<Expr, Vec<SyntaxError>> {
    parse_rule(source, file, Rule::expression_only, |b, p| {
        let expr = p
            .into_inner()
            .next()
            .expect("expression_only has an expression");
        b.expression(expr)
    })
}

fn parse_rule<T>(
    source: &str,
    file: FileId,
    rule: Rule,
    build: impl Fn(&mut Builder, pest::iterators::Pair<Rule>) -> T,
) -> Result<T, Vec<SyntaxError>> {
    if source.len() > MAX_FILE_BYTES {
        let kind = SyntaxErrorKind::FileTooLarge {
            bytes: source.len(),
            limit: MAX_FILE_BYTES,
        };
        return Err(vec![SyntaxError::new(kind, Span::new(file, 0, 0))]);
    }
    let mut text = Cow::Borrowed(source);
    let mut errors: Vec<SyntaxError> = Vec::new();
    loop {
        let outcome = stacker::grow(PARSER_STACK, || match ModelicaParser::parse(rule, &text) {
            Ok(mut pairs) => {
                if let Some(at) = too_deep(&pairs) {
                    let error = SyntaxError::new(SyntaxErrorKind::TooDeep, Span::new(file, at, at));
                    return Err((error, Repair::Stop));
                }
                let mut builder = Builder::new(file);
                let value = build(&mut builder, pairs.next().expect("the start rule matched"));
                Ok((value, builder.errors))
            }
            Err(_) => Err(diagnose_in_detail(&text, file, rule)),
        });
        match outcome {
            Ok((value, found)) => {
                errors.extend(found);
                return finish(value, errors);
            }
            Err((error, repair)) => {
                let stuck = errors
                    .last()
                    .is_some_and(|last| last.span.start >= error.span.start);
                let repaired = if stuck { None } else { apply(&text, &repair) };
                errors.push(error);
                match repaired {
                    Some(t) if errors.len() < MAX_ERRORS => text = Cow::Owned(t),
                    _ => return finish_errors(errors),
                }
            }
        }
    }
}

/// The offset where the parse tree nests deeper than [`MAX_PAIR_DEPTH`], if it does. Walks
/// the pairs in order with a stack of open ends, so the check itself cannot overflow.
fn too_deep(pairs: &pest::iterators::Pairs<Rule>) -> Option<usize> {
    let mut open_ends: Vec<usize> = Vec::new();
    for pair in pairs.clone().flatten() {
        let span = pair.as_span();
        while open_ends
            .last()
            .is_some_and(|&end| end <= span.start() && end != span.end())
        {
            open_ends.pop();
        }
        open_ends.push(span.end());
        if open_ends.len() > MAX_PAIR_DEPTH {
            return Some(span.start());
        }
    }
    None
}

/// Parses `text` again with pest's error detail on, to learn what it expected where it
/// stopped. Detail slows every parse down, so it is on only for these second attempts; the
/// lock keeps another thread from switching it off in between.
fn diagnose_in_detail(text: &str, file: FileId, rule: Rule) -> (SyntaxError, Repair) {
    static DETAIL: Mutex<()> = Mutex::new(());
    let _guard = DETAIL
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    pest::set_error_detail(true);
    let result = ModelicaParser::parse(rule, text);
    pest::set_error_detail(false);
    match result {
        Err(e) => diagnose(text, file, &e),
        Ok(_) => unreachable!("the same text failed to parse a moment ago"),
    }
}

fn finish<T>(value: T, errors: Vec<SyntaxError>) -> Result<T, Vec<SyntaxError>> {
    if errors.is_empty() {
        Ok(value)
    } else {
        finish_errors(errors)
    }
}

fn finish_errors<T>(mut errors: Vec<SyntaxError>) -> Result<T, Vec<SyntaxError>> {
    errors.sort_by_key(|e| (e.span.start, e.span.end));
    errors.dedup_by(|a, b| a.span.same_location(&b.span) && a.kind == b.kind);
    Err(errors)
}

/// A repaired copy of `text`, the same length, or `None` when nothing sensible can be done.
fn apply(text: &str, repair: &Repair) -> Option<String> {
    let mut bytes = text.as_bytes().to_vec();
    match *repair {
        Repair::Stop => return None,
        Repair::InsertSemicolon(at) => bytes[at] = b';',
        Repair::Blank(start, end) => {
            if start >= end {
                return None;
            }
            for b in &mut bytes[start..end] {
                if *b != b'\n' {
                    *b = b' ';
                }
            }
        }
    }
    // Only whole characters were replaced by ASCII, so the text stays UTF-8.
    String::from_utf8(bytes).ok()
}
