//! A small scanner over Modelica text for error reporting and recovery only (the parser is
//! pest's): finds the token at an offset, the end of the token before it, and where the
//! statement around an offset begins and ends. It never fails: unknown bytes are one-char
//! tokens, and an unterminated string or comment runs to the end of the text.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TokenKind {
    Word,
    Number,
    String,
    Punct,
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Token {
    pub kind: TokenKind,
    pub start: usize,
    pub end: usize,
}

/// The operators and punctuation of Modelica, longest first.
pub(crate) const PUNCTUATION: &[&str] = &[
    ".^", ".*", "./", ".+", ".-", ":=", "<=", ">=", "==", "<>", "(", ")", "[", "]", "{", "}", ";",
    ",", ".", ":", "=", "+", "-", "*", "/", "^", "<", ">",
];

pub(crate) const KEYWORDS: &[&str] = &[
    "algorithm",
    "and",
    "annotation",
    "block",
    "break",
    "class",
    "connect",
    "connector",
    "constant",
    "constrainedby",
    "der",
    "discrete",
    "each",
    "else",
    "elseif",
    "elsewhen",
    "encapsulated",
    "end",
    "enumeration",
    "equation",
    "expandable",
    "extends",
    "external",
    "false",
    "final",
    "flow",
    "for",
    "function",
    "if",
    "import",
    "impure",
    "in",
    "initial",
    "inner",
    "input",
    "loop",
    "model",
    "not",
    "operator",
    "or",
    "outer",
    "output",
    "package",
    "parameter",
    "partial",
    "protected",
    "public",
    "pure",
    "record",
    "redeclare",
    "replaceable",
    "return",
    "stream",
    "then",
    "true",
    "type",
    "when",
    "while",
    "within",
];

pub(crate) fn is_keyword(word: &str) -> bool {
    KEYWORDS.contains(&word)
}

/// Skips whitespace and comments from `i`; returns the offset of the next token.
pub(crate) fn skip_trivia(src: &str, mut i: usize) -> usize {
    let b = src.as_bytes();
    while i < b.len() {
        if b[i].is_ascii_whitespace() {
            i += 1;
        } else if src[i..].starts_with("//") {
            i = src[i..].find('\n').map_or(b.len(), |n| i + n);
        } else if src[i..].starts_with("/*") {
            i = src[i + 2..].find("*/").map_or(b.len(), |n| i + 2 + n + 2);
        } else if src[i..].starts_with('\u{FEFF}') {
            i += '\u{FEFF}'.len_utf8();
        } else {
            break;
        }
    }
    i
}

/// The token that starts at `i` (which must not be trivia), or `None` at the end.
pub(crate) fn token_at(src: &str, i: usize) -> Option<Token> {
    let rest = src.get(i..)?;
    let c = rest.chars().next()?;
    let len = if c == '"' {
        string_len(rest, '"')
    } else if c == '\'' {
        string_len(rest, '\'')
    } else if c.is_ascii_alphabetic() || c == '_' {
        rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(rest.len())
    } else if c.is_ascii_digit() {
        number_len(rest)
    } else if let Some(p) = PUNCTUATION.iter().find(|p| rest.starts_with(**p)) {
        p.len()
    } else {
        c.len_utf8()
    };
    let kind = match c {
        '"' => TokenKind::String,
        '\'' | 'a'..='z' | 'A'..='Z' | '_' => TokenKind::Word,
        '0'..='9' => TokenKind::Number,
        _ => TokenKind::Punct,
    };
    Some(Token {
        kind,
        start: i,
        end: i + len,
    })
}

/// Length of a quoted string or Q-identifier; to the end of the text when unterminated.
fn string_len(rest: &str, quote: char) -> usize {
    closed_string_len(rest, quote).unwrap_or(rest.len())
}

fn closed_string_len(rest: &str, quote: char) -> Option<usize> {
    let mut escaped = false;
    for (k, c) in rest.char_indices().skip(1) {
        match c {
            _ if escaped => escaped = false,
            '\\' => escaped = true,
            c if c == quote => return Some(k + 1),
            _ => {}
        }
    }
    None
}

fn number_len(rest: &str) -> usize {
    let b = rest.as_bytes();
    let mut k = b.iter().take_while(|c| c.is_ascii_digit()).count();
    if b.get(k) == Some(&b'.') {
        k += 1;
        k += b[k..].iter().take_while(|c| c.is_ascii_digit()).count();
    }
    if matches!(b.get(k), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(b.get(k + 1), Some(b'+' | b'-')));
        let digits = b[k + 1 + sign..]
            .iter()
            .take_while(|c| c.is_ascii_digit())
            .count();
        if digits > 0 {
            k += 1 + sign + digits;
        }
    }
    k
}

/// All tokens of the text, in order.
pub(crate) fn tokens(src: &str) -> Vec<Token> {
    let mut out = Vec::new();
    let mut i = skip_trivia(src, 0);
    while let Some(t) = token_at(src, i) {
        out.push(t);
        i = skip_trivia(src, t.end);
    }
    out
}

/// Whether a string starting at `i` is closed before the end of the text.
pub(crate) fn string_is_terminated(src: &str, i: usize) -> bool {
    closed_string_len(&src[i..], '"').is_some()
}
