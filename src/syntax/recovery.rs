//! pest error -> [`SyntaxError`] and a repair for recovery.
//!
//! Reads a failed parse: the offset, pest's expected rules and the tokens it tried there
//! (error detail is on). Decides what the user most likely got wrong (a missing `;`, a
//! chained `^`, a keyword used as a name, ...) and how to patch the text to go on.

use pest::error::{Error, ErrorVariant, InputLocation};

use super::ast::{FileId, Span};
use super::error::{Construct, Expected, Found, SyntaxError, SyntaxErrorKind};
use super::grammar::Rule;
use super::tokens::{self, KEYWORDS, Token, TokenKind, is_keyword, skip_trivia, token_at};

/// How to patch the text before parsing again.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Repair {
    /// Put a `;` at this offset (a whitespace byte).
    InsertSemicolon(usize),
    /// Replace this byte range by spaces.
    Blank(usize, usize),
    Stop,
}

/// Tokens that end or separate a construct: when pest wanted one of these, naming it is
/// more helpful than listing every operator that could have continued the expression.
const CLOSERS: &[&str] = &[
    ";", ")", "]", "}", "end", "then", "loop", "else", "elseif", "elsewhen", "=", ":=", "in",
];
/// Tokens that can begin an expression; folded into [`Expected::Expression`].
const EXPRESSION_STARTS: &[&str] = &[
    "(", "[", "{", ".", "der", "initial", "pure", "true", "false", "end", "if", "not", "+", "-",
    ".+", ".-",
];
/// Tokens that can begin an element; folded into [`Expected::Element`].
const ELEMENT_STARTS: &[&str] = &[
    "import",
    "extends",
    "redeclare",
    "final",
    "inner",
    "outer",
    "replaceable",
    "flow",
    "stream",
    "discrete",
    "parameter",
    "constant",
    "input",
    "output",
    "encapsulated",
    "partial",
    "class",
    "model",
    "record",
    "block",
    "connector",
    "expandable",
    "type",
    "package",
    "function",
    "operator",
    "pure",
    "impure",
    ".",
];
const EQUATION_STARTS: &[&str] = &["connect", "when", "for", "if"];
const STATEMENT_STARTS: &[&str] = &["while", "return", "break", "when", "for", "if", "("];

pub(crate) fn diagnose(text: &str, file: FileId, e: &Error<Rule>) -> (SyntaxError, Repair) {
    let pos = match e.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    let at = |start: usize, end: usize| Span::new(file, start, end);
    let positives = match &e.variant {
        ErrorVariant::ParsingError { positives, .. } => positives.clone(),
        ErrorVariant::CustomError { .. } => {
            return (
                SyntaxError::new(SyntaxErrorKind::TooDeep, at(pos, pos)),
                Repair::Stop,
            );
        }
    };
    let attempts = e.parse_attempts();
    let tried: Vec<&'static str> = attempts
        .iter()
        .flat_map(|a| a.expected_tokens())
        .filter_map(token_word)
        .collect();
    let context = attempts
        .iter()
        .flat_map(|a| a.call_stacks())
        .filter_map(|s| s.deepest.get_rule().copied())
        .filter_map(construct_of)
        .min_by_key(|c| context_rank(*c));
    let found_token = token_at(text, pos);
    let found_text = found_token.map(|t| shown(&text[t.start..t.end]));
    let span = found_token.map_or(at(pos, pos), |t| {
        at(t.start, t.start + shown(&text[t.start..t.end]).len())
    });

    if let Some(special) = special_case(text, pos, found_token, &tried, &positives) {
        let unterminated = matches!(
            special,
            SyntaxErrorKind::UnterminatedString
                | SyntaxErrorKind::UnterminatedComment
                | SyntaxErrorKind::UnterminatedQuotedName
        );
        let repair = if unterminated {
            Repair::Stop
        } else {
            blank_statement(text, pos)
        };
        return (SyntaxError::new(special, span), repair);
    }
    let expected = summarize(&tried, &positives);
    let found = found_text.map_or(Found::EndOfFile, |t| Found::Token(t.to_string()));
    let kind = SyntaxErrorKind::Unexpected {
        expected: expected.clone(),
        found,
        context,
    };
    if expected.contains(&Expected::Token(";"))
        && let Some(end) =
            previous_token_end(text, pos).filter(|&end| newline_between(text, end, pos))
    {
        let repair = if text
            .as_bytes()
            .get(end)
            .is_some_and(u8::is_ascii_whitespace)
        {
            Repair::InsertSemicolon(end)
        } else {
            blank_statement(text, pos)
        };
        return (SyntaxError::new(kind, at(end, end)), repair);
    }
    (SyntaxError::new(kind, span), blank_statement(text, pos))
}

/// The mistakes that deserve their own message rather than "expected ..., found ...".
fn special_case(
    text: &str,
    pos: usize,
    found: Option<Token>,
    tried: &[&str],
    positives: &[Rule],
) -> Option<SyntaxErrorKind> {
    if text[pos..].starts_with("/*") && !text[pos + 2..].contains("*/") {
        return Some(SyntaxErrorKind::UnterminatedComment);
    }
    if text[pos..].starts_with('"') && !tokens::string_is_terminated(text, pos) {
        return Some(SyntaxErrorKind::UnterminatedString);
    }
    let found = found?;
    let word = &text[found.start..found.end];
    if word.starts_with('\'') && (word.len() < 2 || !word.ends_with('\'') || word.contains('\n')) {
        return Some(SyntaxErrorKind::UnterminatedQuotedName);
    }
    let glued_to_number =
        pos > 0 && (text.as_bytes()[pos - 1].is_ascii_digit() || text.as_bytes()[pos - 1] == b'.');
    if glued_to_number && (word.starts_with('e') || word.starts_with('E')) {
        return Some(SyntaxErrorKind::BadNumber);
    }
    if word == "within" {
        return Some(SyntaxErrorKind::WithinNotFirst);
    }
    if word == "=" && pos > 0 && text.as_bytes()[pos - 1] == b':' {
        return Some(SyntaxErrorKind::WrongAssignment {
            in_algorithm: false,
        });
    }
    if word == "=" && tried.contains(&":=") && !tried.contains(&"=") {
        return Some(SyntaxErrorKind::WrongAssignment { in_algorithm: true });
    }
    let wants_expression = tried.contains(&"der");
    let wants_only_name = positives.contains(&Rule::IDENT)
        && !positives
            .iter()
            .any(|r| format!("{r:?}").starts_with("kw_"));
    if found.kind == TokenKind::Word && is_keyword(word) && wants_only_name && !wants_expression {
        return Some(SyntaxErrorKind::KeywordAsName {
            keyword: word.to_string(),
        });
    }
    None
}

/// The few things worth naming, from everything pest tried at the offset: a closing token
/// if one was possible (only `;` when `;` was), else the kind of construct wanted, else the
/// first few tokens.
fn summarize(tried: &[&'static str], positives: &[Rule]) -> Vec<Expected> {
    let has = |t: &str| tried.contains(&t);
    if has(";") {
        return vec![Expected::Token(";")];
    }
    let (category, starts) = if has("import") {
        (Some(Expected::Element), ELEMENT_STARTS)
    } else if has("connect") {
        (Some(Expected::Equation), EQUATION_STARTS)
    } else if has("while") {
        (Some(Expected::Statement), STATEMENT_STARTS)
    } else if has("der")
        || positives.contains(&Rule::primary)
        || positives.contains(&Rule::expression)
    {
        (Some(Expected::Expression), EXPRESSION_STARTS)
    } else if positives.contains(&Rule::IDENT) {
        (Some(Expected::Name), EXPRESSION_STARTS)
    } else {
        (None, &[][..])
    };
    // `end` begins an expression in a subscript: it is a closer only where no expression fits.
    let wants_expression = category == Some(Expected::Expression);
    let closers: Vec<Expected> = CLOSERS
        .iter()
        .filter(|c| has(c) && !(wants_expression && EXPRESSION_STARTS.contains(c)))
        .map(|c| Expected::Token(c))
        .collect();
    if !closers.is_empty() {
        return closers;
    }
    let mut expected: Vec<Expected> = category.into_iter().collect();
    let others = tried
        .iter()
        .filter(|t| !starts.contains(t) && !EXPRESSION_STARTS.contains(t));
    expected.extend(others.take(6).map(|t| Expected::Token(t)));
    expected.sort();
    expected.dedup();
    expected
}

/// The Modelica token among pest's attempts, as a static word (whitespace, comment starts
/// and character ranges are dropped).
fn token_word(t: impl std::fmt::Display) -> Option<&'static str> {
    let token = t.to_string();
    tokens::PUNCTUATION
        .iter()
        .chain(KEYWORDS.iter())
        .find(|w| **w == token)
        .copied()
}

/// Which construct names the place best when pest was inside several: the statement-level
/// ones first; an expression before the subscripts or arguments it may have been continuing.
fn context_rank(c: Construct) -> u8 {
    match c {
        Construct::Expression => 1,
        Construct::FunctionArguments => 2,
        Construct::Subscripts => 3,
        _ => 0,
    }
}

/// The construct a rule belongs to, for "after the component declaration".
fn construct_of(rule: Rule) -> Option<Construct> {
    Some(match rule {
        Rule::component_declaration
        | Rule::declaration
        | Rule::component_declaration1
        | Rule::condition_attribute => Construct::ComponentDeclaration,
        Rule::component_clause | Rule::component_list | Rule::type_prefix => {
            Construct::ComponentDeclaration
        }
        Rule::modification
        | Rule::class_modification
        | Rule::argument
        | Rule::element_modification => Construct::Modification,
        Rule::equation
        | Rule::simple_equation
        | Rule::call_equation
        | Rule::if_equation
        | Rule::for_equation
        | Rule::when_equation
        | Rule::connect_clause => Construct::Equation,
        Rule::statement
        | Rule::assignment
        | Rule::call_statement
        | Rule::multi_assignment
        | Rule::if_statement
        | Rule::for_statement
        | Rule::while_statement
        | Rule::when_statement => Construct::Statement,
        Rule::import_clause => Construct::Import,
        Rule::extends_clause => Construct::Extends,
        Rule::within_clause => Construct::Within,
        Rule::stored_class
        | Rule::class_definition
        | Rule::long_class_specifier
        | Rule::short_class_specifier => Construct::ClassDefinition,
        Rule::class_prefixes | Rule::class_kind => Construct::ClassHeader,
        Rule::function_call_args | Rule::function_arguments | Rule::named_argument => {
            Construct::FunctionArguments
        }
        Rule::array_subscripts | Rule::subscript => Construct::Subscripts,
        Rule::annotation_clause => Construct::Annotation,
        Rule::external_clause | Rule::external_function_call => Construct::ExternalClause,
        Rule::expression
        | Rule::simple_expression
        | Rule::primary
        | Rule::operator_expression
        | Rule::parenthesized
        | Rule::binary_operator
        | Rule::prefix_operator => Construct::Expression,
        _ => return None,
    })
}

/// A found token as shown in a message: its first line, at most 40 characters (an
/// unterminated quote would otherwise run to the end of the file).
fn shown(token: &str) -> &str {
    let line = token.split('\n').next().unwrap_or(token);
    match line.char_indices().nth(40) {
        Some((cut, _)) => &line[..cut],
        None => line,
    }
}

/// The last token that ends at or before `pos`.
fn previous_token(text: &str, pos: usize) -> Option<Token> {
    let mut i = skip_trivia(text, 0);
    let mut last = None;
    while let Some(t) = token_at(text, i).filter(|t| t.end <= pos) {
        last = Some(t);
        i = skip_trivia(text, t.end);
    }
    last
}

fn previous_token_end(text: &str, pos: usize) -> Option<usize> {
    previous_token(text, pos).map(|t| t.end)
}

fn newline_between(text: &str, start: usize, end: usize) -> bool {
    end >= text.len() || text[start..end].contains('\n')
}

/// Blank from the start of the statement around `pos` (after the previous `;`, section
/// keyword or class header) through the next `;`.
fn blank_statement(text: &str, pos: usize) -> Repair {
    let all = tokens::tokens(text);
    let word = |t: &Token| &text[t.start..t.end];
    let here = all.iter().position(|t| t.end > pos).unwrap_or(all.len());
    let Some(stop) = all[here..].iter().find(|t| word(t) == ";") else {
        return Repair::Stop;
    };
    let mut start = 0;
    for k in (0..here).rev() {
        let w = word(&all[k]);
        let header = k > 0
            && is_class_keyword(word(&all[k - 1]))
            && all[k].kind == TokenKind::Word
            && !(k > 1 && word(&all[k - 2]) == "end");
        if matches!(
            w,
            ";" | "equation" | "algorithm" | "public" | "protected" | "then" | "else" | "loop"
        ) || header
        {
            start = all[k].end;
            break;
        }
    }
    // Blanking half of an `if ... end if` would only produce follow-on errors: stop instead.
    let region = all.iter().filter(|t| t.start >= start && t.end <= stop.end);
    let mut previous = "";
    for t in region {
        let w = word(t);
        if matches!(
            w,
            "if" | "for" | "when" | "while" | "end" | "else" | "elseif" | "elsewhen"
        ) && previous != "end"
        {
            return Repair::Stop;
        }
        previous = w;
    }
    Repair::Blank(start, stop.end)
}

fn is_class_keyword(w: &str) -> bool {
    matches!(
        w,
        "model"
            | "class"
            | "package"
            | "function"
            | "record"
            | "block"
            | "connector"
            | "type"
            | "operator"
    )
}
