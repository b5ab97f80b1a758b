//! The fast path's lexer: Modelica text -> tokens with byte offsets.
//!
//! Reads one file's text; produces the tokens the grammar's atomic rules would match
//! (`IDENT`, numbers, `STRING`, keywords, operators) or `None` for anything it is not sure the
//! pest grammar reads the same way (an unknown byte, an unterminated string or comment): the
//! caller then lets pest parse the file. Trivia (whitespace, comments) is skipped exactly as
//! the grammar's `WHITESPACE` and `COMMENT` rules skip it.

/// A token kind. Keywords are words the grammar's `keyword` rule reserves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum K {
    Ident,
    Int,
    Real,
    Str,
    Eof,
    LParen,
    RParen,
    LBrack,
    RBrack,
    LBrace,
    RBrace,
    Semi,
    Comma,
    Dot,
    Colon,
    /// `:=`
    Assign,
    /// `=`
    Eq,
    /// `==`, `<`, `<=`, `>`, `>=`, `<>`, `+`, `-`, `*`, `/`, `^` and the `.`-forms: binary
    /// or prefix operators, kept as written.
    Op,
    Kw(Kw),
}

macro_rules! keywords {
    ($($name:ident = $text:literal,)*) => {
        /// The reserved words of Modelica.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub(crate) enum Kw { $($name,)* }

        fn keyword(word: &[u8]) -> Option<Kw> {
            match word {
                $($text => Some(Kw::$name),)*
                _ => None,
            }
        }
    };
}

keywords! {
    Algorithm = b"algorithm", And = b"and", Annotation = b"annotation", Block = b"block",
    Break = b"break", Class = b"class", Connect = b"connect", Connector = b"connector",
    Constant = b"constant", Constrainedby = b"constrainedby", Der = b"der",
    Discrete = b"discrete", Each = b"each", Else = b"else", Elseif = b"elseif",
    Elsewhen = b"elsewhen", Encapsulated = b"encapsulated", End = b"end",
    Enumeration = b"enumeration", Equation = b"equation", Expandable = b"expandable",
    Extends = b"extends", External = b"external", False = b"false", Final = b"final",
    Flow = b"flow", For = b"for", Function = b"function", If = b"if", Import = b"import",
    Impure = b"impure", In = b"in", Initial = b"initial", Inner = b"inner", Input = b"input",
    Loop = b"loop", Model = b"model", Not = b"not", Operator = b"operator", Or = b"or",
    Outer = b"outer", Output = b"output", Package = b"package", Parameter = b"parameter",
    Partial = b"partial", Protected = b"protected", Public = b"public", Pure = b"pure",
    Record = b"record", Redeclare = b"redeclare", Replaceable = b"replaceable",
    Return = b"return", Stream = b"stream", Then = b"then", True = b"true", Type = b"type",
    When = b"when", While = b"while", Within = b"within",
}

/// One token: its kind and byte range.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tok {
    pub kind: K,
    /// No `//` between the start of the line that holds the token's end and that end: a
    /// span ending here needs none of the builder's trimming of comments (which looks for
    /// a `//` on that line; a lone `/`, a division, starts none).
    pub clean: bool,
    pub start: u32,
    pub end: u32,
}

/// The tokens of `src`, ending with one `Eof` token at the end of the text, or `None` when
/// some byte is not part of a token or of trivia as the grammar defines them.
pub(crate) fn lex(src: &str) -> Option<Vec<Tok>> {
    let b = src.as_bytes();
    let mut toks = Vec::with_capacity(b.len() / 4);
    let mut i = if b.starts_with("\u{FEFF}".as_bytes()) {
        3
    } else {
        0
    };
    loop {
        i = skip_trivia(b, i)?;
        if i >= b.len() {
            toks.push(tok(K::Eof, i, i));
            mark_clean_lines(b, &mut toks);
            return Some(toks);
        }
        let (kind, end) = token(b, i)?;
        toks.push(tok(kind, i, end));
        i = end;
    }
}

/// Sets [`Tok::clean`], in one pass over the text.
fn mark_clean_lines(b: &[u8], toks: &mut [Tok]) {
    let (mut at, mut comment, mut previous) = (0, false, 0u8);
    for t in toks {
        let end = t.end as usize;
        for &c in &b[at..end] {
            match c {
                b'\n' => comment = false,
                b'/' if previous == b'/' => comment = true,
                _ => {}
            }
            previous = c;
        }
        at = end;
        t.clean = !comment;
    }
}

fn tok(kind: K, start: usize, end: usize) -> Tok {
    Tok {
        kind,
        clean: false,
        start: start as u32,
        end: end as u32,
    }
}

/// The offset after the whitespace and comments at `i`; `None` for an unclosed `/*`.
fn skip_trivia(b: &[u8], mut i: usize) -> Option<usize> {
    loop {
        match b.get(i) {
            Some(b' ' | b'\t'..=b'\r') => i += 1,
            Some(b'/') if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            Some(b'/') if b.get(i + 1) == Some(&b'*') => {
                let close = find(&b[i + 2..], b"*/")?;
                i += 2 + close + 2;
            }
            _ => return Some(i),
        }
    }
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

fn is_ident_char(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

/// The token at `i` (not trivia, not the end).
fn token(b: &[u8], i: usize) -> Option<(K, usize)> {
    let c = b[i];
    let next = b.get(i + 1).copied().unwrap_or(0);
    let one = |k| Some((k, i + 1));
    match c {
        b'a'..=b'z' | b'A'..=b'Z' | b'_' => {
            let mut end = i + 1;
            while end < b.len() && is_ident_char(b[end]) {
                end += 1;
            }
            let kind = keyword(&b[i..end]).map_or(K::Ident, K::Kw);
            Some((kind, end))
        }
        b'0'..=b'9' => Some(number(b, i)),
        b'.' if next.is_ascii_digit() => Some(number(b, i)),
        b'"' => Some((K::Str, string_end(b, i)?)),
        b'\'' => Some((K::Ident, quoted_end(b, i)?)),
        b'(' => one(K::LParen),
        b')' => one(K::RParen),
        b'[' => one(K::LBrack),
        b']' => one(K::RBrack),
        b'{' => one(K::LBrace),
        b'}' => one(K::RBrace),
        b';' => one(K::Semi),
        b',' => one(K::Comma),
        b'.' if matches!(next, b'+' | b'-' | b'*' | b'/' | b'^') => Some((K::Op, i + 2)),
        b'.' => one(K::Dot),
        b':' if next == b'=' => Some((K::Assign, i + 2)),
        b':' => one(K::Colon),
        b'=' if next == b'=' => Some((K::Op, i + 2)),
        b'=' => one(K::Eq),
        b'<' if matches!(next, b'=' | b'>') => Some((K::Op, i + 2)),
        b'>' if next == b'=' => Some((K::Op, i + 2)),
        b'<' | b'>' | b'+' | b'-' | b'*' | b'/' | b'^' => one(K::Op),
        _ => None,
    }
}

/// `UNSIGNED_REAL` or `UNSIGNED_INTEGER`, as the grammar's ordered choice reads them.
fn number(b: &[u8], i: usize) -> (K, usize) {
    let digits = |mut j: usize| {
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        j
    };
    let int_end = digits(i);
    if b.get(int_end) == Some(&b'.') {
        let frac_end = digits(int_end + 1);
        return (K::Real, exponent(b, frac_end).unwrap_or(frac_end));
    }
    match exponent(b, int_end) {
        Some(end) => (K::Real, end),
        None => (K::Int, int_end),
    }
}

/// The end of an exponent `e[+-]digits` at `i`, if one is there.
fn exponent(b: &[u8], i: usize) -> Option<usize> {
    if !matches!(b.get(i), Some(b'e' | b'E')) {
        return None;
    }
    let mut j = i + 1;
    if matches!(b.get(j), Some(b'+' | b'-')) {
        j += 1;
    }
    let start = j;
    while j < b.len() && b[j].is_ascii_digit() {
        j += 1;
    }
    (j > start).then_some(j)
}

/// The end of a `STRING` at `i` (after the closing quote); `None` when unterminated.
fn string_end(b: &[u8], i: usize) -> Option<usize> {
    let mut j = i + 1;
    while j < b.len() {
        match b[j] {
            b'"' => return Some(j + 1),
            b'\\' => j += 2,
            _ => j += 1,
        }
    }
    None
}

/// The end of a quoted identifier at `i`; `None` for anything `q_ident` does not match.
fn quoted_end(b: &[u8], i: usize) -> Option<usize> {
    let mut j = i + 1;
    let mut first = true;
    loop {
        let c = *b.get(j)?;
        match c {
            b'\'' if !first => return Some(j + 1),
            b'\\' => {
                let e = *b.get(j + 1)?;
                if !matches!(
                    e,
                    b'\'' | b'"' | b'?' | b'\\' | b'a' | b'b' | b'f' | b'n' | b'r' | b't' | b'v'
                ) {
                    return None;
                }
                j += 2;
            }
            b'"' if !first => j += 1,
            _ if is_q_char(c) => j += 1,
            _ => return None,
        }
        first = false;
    }
}

fn is_q_char(c: u8) -> bool {
    c.is_ascii_alphanumeric() || b"_!#$%&()*+,-./:;<>=?@[]^{}|~ ".contains(&c)
}
