//! The C functions of `ModelicaStrings` and the text-stream functions of `ModelicaInternal`
//! that `Modelica.Utilities.Strings` and `Modelica.Utilities.Streams` call, run natively by
//! their external names with the MSL's documented behaviour: indices count bytes from 1 (the
//! C functions are written for ASCII), a scan that fails returns `nextIndex = startIndex`
//! and a zero or empty value, `compare` returns 1/2/3 (`Less`/`Equal`/`Greater`),
//! `hashString` is the C library's AP hash.
//!
//! Reads the evaluated input arguments of the external call; produces the C function's
//! return value and the values of its output (pointer) arguments. `ModelicaInternal_print`
//! writes a line to standard error (standard output carries simulation results) or appends
//! it to the file named; the reading functions read the file named (a missing file is an
//! error). The other `ModelicaInternal` functions (directories, environment, time) stay
//! [`EvalErrorKind::ExternalFunction`](super::EvalErrorKind::ExternalFunction).

use super::Value;

/// The functions run here.
const NATIVE: &[&str] = &[
    "ModelicaStrings_length",
    "ModelicaStrings_substring",
    "ModelicaStrings_compare",
    "ModelicaStrings_scanReal",
    "ModelicaStrings_scanInteger",
    "ModelicaStrings_scanString",
    "ModelicaStrings_scanIdentifier",
    "ModelicaStrings_skipWhiteSpace",
    "ModelicaStrings_hashString",
    "ModelicaInternal_print",
    "ModelicaInternal_countLines",
    "ModelicaInternal_readLine",
    "ModelicaInternal_readFile",
    "ModelicaStreams_closeFile",
];

/// Whether `name` is one of the C functions run here.
pub(crate) fn is_native(name: &str) -> bool {
    NATIVE.contains(&name) || super::random::NATIVE.contains(&name)
}

/// Whether an `external` clause calls one of the C functions run here.
pub(crate) fn runs_natively(ext: &crate::syntax::ast::External) -> bool {
    ext.call
        .as_ref()
        .is_some_and(|c| is_native(&c.function.name))
}

/// What a call gives back: the C function's return value and its output arguments' values
/// in the order they are written in the call.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Returned {
    pub(crate) value: Option<Value>,
    pub(crate) outputs: Vec<Value>,
}

fn value(v: Value) -> Returned {
    Returned {
        value: Some(v),
        outputs: Vec::new(),
    }
}

fn outputs(outputs: Vec<Value>) -> Returned {
    Returned {
        value: None,
        outputs,
    }
}

/// Runs the C function `name` on the input arguments (the output arguments left out).
/// An error is the message, in words.
pub(crate) fn call(name: &str, args: &[Value]) -> Result<Returned, String> {
    if let Some(generated) = super::random::call(name, args) {
        return generated;
    }
    let a = Args(args);
    let result = match name {
        "ModelicaStrings_length" => value(int(a.text(0)?.len())),
        "ModelicaStrings_substring" => {
            value(Value::String(substring(a.text(0)?, a.int(1)?, a.int(2)?)))
        }
        "ModelicaStrings_compare" => value(Value::Integer(compare(
            a.text(0)?,
            a.text(1)?,
            a.boolean(2)?,
        ))),
        "ModelicaStrings_skipWhiteSpace" => value(int(skip_white(a.text(0)?.as_bytes(), a.at(1)?))),
        "ModelicaStrings_hashString" => value(Value::Integer(i64::from(hash(a.text(0)?)))),
        "ModelicaStrings_scanReal" => scan_real(a.text(0)?, a.at(1)?, a.boolean(2)?),
        "ModelicaStrings_scanInteger" => scan_integer(a.text(0)?, a.at(1)?, a.boolean(2)?),
        "ModelicaStrings_scanString" => scan_string(a.text(0)?, a.at(1)?),
        "ModelicaStrings_scanIdentifier" => scan_identifier(a.text(0)?, a.at(1)?),
        _ => return super::strings_streams::call(name, args),
    };
    Ok(result)
}

fn int(n: usize) -> Value {
    Value::Integer(i64::try_from(n).unwrap_or(i64::MAX))
}

/// The evaluated arguments, read by position.
pub(crate) struct Args<'a>(pub(crate) &'a [Value]);

impl Args<'_> {
    fn get(&self, k: usize) -> Result<&Value, String> {
        self.0
            .get(k)
            .ok_or_else(|| format!("argument {} is missing", k + 1))
    }

    pub(crate) fn text(&self, k: usize) -> Result<&str, String> {
        let v = self.get(k)?;
        v.as_str()
            .ok_or_else(|| format!("argument {} is {}, not a String", k + 1, v.type_text()))
    }

    pub(crate) fn int(&self, k: usize) -> Result<i64, String> {
        let v = self.get(k)?;
        v.as_integer()
            .ok_or_else(|| format!("argument {} is {}, not an Integer", k + 1, v.type_text()))
    }

    pub(crate) fn real(&self, k: usize) -> Result<f64, String> {
        let v = self.get(k)?;
        v.as_real()
            .ok_or_else(|| format!("argument {} is {}, not a Real", k + 1, v.type_text()))
    }

    /// A vector of Integers.
    pub(crate) fn ints(&self, k: usize) -> Result<Vec<i64>, String> {
        let v = self.get(k)?;
        let not = || {
            format!(
                "argument {} is {}, not an Integer vector",
                k + 1,
                v.type_text()
            )
        };
        match v {
            Value::Array(a) if a.ndims() == 1 => a
                .elements()
                .iter()
                .map(|e| e.as_integer().ok_or_else(not))
                .collect(),
            _ => Err(not()),
        }
    }

    fn boolean(&self, k: usize) -> Result<bool, String> {
        let v = self.get(k)?;
        v.as_bool()
            .ok_or_else(|| format!("argument {} is {}, not a Boolean", k + 1, v.type_text()))
    }

    /// A start index (from 1): below 1 is an error, as in the C functions' callers.
    fn at(&self, k: usize) -> Result<usize, String> {
        let i = self.int(k)?;
        usize::try_from(i)
            .ok()
            .filter(|i| *i >= 1)
            .ok_or_else(|| format!("the start index is {i}; it has to be at least 1"))
    }
}

/// `string[startIndex:endIndex]` as the MSL documents it: a start below 1 is 1, a negative
/// end is the start, an end past the string is its length, an end before the start (or a
/// start past the string) gives "".
pub(crate) fn substring(s: &str, start: i64, end: i64) -> String {
    let len = s.len() as i64;
    let start = start.max(1);
    let end = if end < 0 { start } else { end.min(len) };
    if start > len || end < start {
        return String::new();
    }
    let bytes = &s.as_bytes()[(start - 1) as usize..end as usize];
    String::from_utf8_lossy(bytes).into_owned()
}

/// 1 (less), 2 (equal) or 3 (greater), bytewise; without case sensitivity ASCII letters
/// compare as lower case.
pub(crate) fn compare(a: &str, b: &str, case_sensitive: bool) -> i64 {
    let fold = |s: &str| -> Vec<u8> {
        if case_sensitive {
            s.as_bytes().to_vec()
        } else {
            s.bytes().map(|c| c.to_ascii_lowercase()).collect()
        }
    };
    match fold(a).cmp(&fold(b)) {
        std::cmp::Ordering::Less => 1,
        std::cmp::Ordering::Equal => 2,
        std::cmp::Ordering::Greater => 3,
    }
}

/// The AP hash of the bytes of `s` (Arash Partow's), as `ModelicaStrings_hashString`.
pub(crate) fn hash(s: &str) -> i32 {
    let mut h: u32 = 0xAAAA_AAAA;
    for (i, &c) in s.as_bytes().iter().enumerate() {
        let c = u32::from(c);
        h ^= if i % 2 == 0 {
            (h << 7) ^ c.wrapping_mul(h >> 3)
        } else {
            !((h << 11).wrapping_add(c ^ (h >> 5)))
        };
    }
    h as i32
}

/// The byte at index `i` (from 1), 0 past the end (the C string's terminator).
fn byte(s: &[u8], i: usize) -> u8 {
    s.get(i.wrapping_sub(1)).copied().unwrap_or(0)
}

/// The index of the first byte from `i` that is not white space (C `isspace`).
fn skip_white(s: &[u8], mut i: usize) -> usize {
    while matches!(byte(s, i), b' ' | b'\t' | b'\n' | b'\r' | 0x0b | 0x0c) {
        i += 1;
    }
    i
}

fn digits(s: &[u8], i: usize) -> usize {
    (i..).take_while(|&k| byte(s, k).is_ascii_digit()).count()
}

/// The failed scan: `nextIndex = startIndex` and `zero`.
fn failed(start: usize, zero: Value) -> Returned {
    outputs(vec![int(start), zero])
}

/// `[sign] unsigned [. [unsigned]] [(e|E) [sign] unsigned]` after white space.
fn scan_real(text: &str, start: usize, unsigned: bool) -> Returned {
    let s = text.as_bytes();
    let token = skip_white(s, start);
    let mut n = usize::from(matches!(byte(s, token), b'+' | b'-'));
    if n == 1 && unsigned {
        return failed(start, Value::Real(0.0));
    }
    n += digits(s, token + n);
    if byte(s, token + n) == b'.' {
        n += 1 + digits(s, token + n + 1);
    }
    if matches!(byte(s, token + n), b'e' | b'E') {
        let sign = usize::from(matches!(byte(s, token + n + 1), b'+' | b'-'));
        let exp = digits(s, token + n + 1 + sign);
        if exp == 0 {
            return failed(start, Value::Real(0.0));
        }
        n += 1 + sign + exp;
    }
    let number = std::str::from_utf8(&s[token - 1..token - 1 + n]).ok();
    match number.and_then(|t| t.parse::<f64>().ok()) {
        Some(x) if n > 0 && n < 100 => outputs(vec![int(token + n), Value::Real(x)]),
        _ => failed(start, Value::Real(0.0)),
    }
}

/// `[sign] digits` after white space, not followed by `.`, `e` or `E` (a Real is no
/// Integer); a number that does not fit a C `int` fails.
fn scan_integer(text: &str, start: usize, unsigned: bool) -> Returned {
    let s = text.as_bytes();
    let token = skip_white(s, start);
    let sign = usize::from(matches!(byte(s, token), b'+' | b'-'));
    let n = digits(s, token + sign);
    let next = byte(s, token + sign + n);
    if (unsigned && sign == 1) || n == 0 || sign + n >= 100 || matches!(next, b'.' | b'e' | b'E') {
        return failed(start, Value::Integer(0));
    }
    let number = std::str::from_utf8(&s[token - 1..token - 1 + sign + n]).ok();
    match number.and_then(|t| t.parse::<i32>().ok()) {
        Some(x) => outputs(vec![int(token + sign + n), Value::Integer(i64::from(x))]),
        None => failed(start, Value::Integer(0)),
    }
}

/// A string in double quotes after white space (`\"` inside does not end it); its text
/// between the quotes, which must not be empty.
fn scan_string(text: &str, start: usize) -> Returned {
    let s = text.as_bytes();
    let token = skip_white(s, start);
    let empty = || failed(start, Value::String(String::new()));
    if byte(s, token) != b'"' {
        return empty();
    }
    let mut i = token + 1;
    loop {
        match byte(s, i) {
            0 => return empty(),
            b'"' if byte(s, i - 1) != b'\\' || i == token + 1 => break,
            _ => i += 1,
        }
    }
    if i == token + 1 {
        return empty();
    }
    let inner = String::from_utf8_lossy(&s[token..i - 1]).into_owned();
    outputs(vec![int(i + 1), Value::String(inner)])
}

/// A letter followed by letters, digits and underscores, after white space.
fn scan_identifier(text: &str, start: usize) -> Returned {
    let s = text.as_bytes();
    let token = skip_white(s, start);
    if !byte(s, token).is_ascii_alphabetic() {
        return failed(start, Value::String(String::new()));
    }
    let n = (token..)
        .take_while(|&k| byte(s, k).is_ascii_alphanumeric() || byte(s, k) == b'_')
        .count();
    let identifier = String::from_utf8_lossy(&s[token - 1..token - 1 + n]).into_owned();
    outputs(vec![int(token + n), Value::String(identifier)])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scanned(r: Returned) -> (i64, Value) {
        let next = r.outputs[0].as_integer().unwrap();
        (next, r.outputs[1].clone())
    }

    #[test]
    fn hash_matches_the_msl_documentation() {
        assert_eq!(hash("this is a test"), 1_827_717_433);
        assert_eq!(hash("Controller.noise1"), -1_025_762_750);
    }

    #[test]
    fn substring_follows_the_documented_clamping() {
        let s = "This is line 111";
        assert_eq!(substring(s, 9, 12), "line");
        assert_eq!(substring(s, 9, 0), "");
        assert_eq!(substring(s, 0, 4), "This");
        assert_eq!(substring(s, 9, -1), "l");
        assert_eq!(substring(s, 14, 100), "111");
        assert_eq!(substring(s, 17, 20), "");
    }

    #[test]
    fn compare_is_bytewise_and_optionally_case_blind() {
        assert_eq!(compare("a", "b", true), 1);
        assert_eq!(compare("abc", "abc", true), 2);
        assert_eq!(compare("b", "a", true), 3);
        assert_eq!(compare("ABC", "abc", true), 1);
        assert_eq!(compare("ABC", "abc", false), 2);
        assert_eq!(compare("ab", "abc", true), 1);
    }

    #[test]
    fn scan_real_reads_the_modelica_grammar() {
        let (n, x) = scanned(scan_real("  -2.5e3 rest", 1, false));
        assert_eq!((n, x), (9, Value::Real(-2500.0)));
        let (n, x) = scanned(scan_real("3. x", 1, false));
        assert_eq!((n, x), (3, Value::Real(3.0)));
        assert_eq!(scanned(scan_real("1e+ ", 1, false)).0, 1);
        assert_eq!(scanned(scan_real("-1", 1, true)).0, 1);
        assert_eq!(scanned(scan_real("abc", 2, false)), (2, Value::Real(0.0)));
    }

    #[test]
    fn scan_integer_refuses_reals_and_overflow() {
        assert_eq!(
            scanned(scan_integer("-123abc", 1, false)),
            (5, Value::Integer(-123))
        );
        assert_eq!(scanned(scan_integer("12.5", 1, false)).0, 1);
        assert_eq!(scanned(scan_integer("99999999999", 1, false)).0, 1);
        assert_eq!(scanned(scan_integer("+4", 1, true)).0, 1);
    }

    #[test]
    fn scan_string_and_identifier() {
        let r = scanned(scan_string(r#" "a \"b\" c" d"#, 1));
        assert_eq!(r, (13, Value::String(r#"a \"b\" c"#.into())));
        assert_eq!(scanned(scan_string(r#""""#, 1)).0, 1);
        assert_eq!(scanned(scan_string(r#""open"#, 1)).0, 1);
        let r = scanned(scan_identifier("  my_Var1 = 42", 1));
        assert_eq!(r, (10, Value::String("my_Var1".into())));
        assert_eq!(scanned(scan_identifier("_x", 1)).0, 1);
    }

    #[test]
    fn white_space_is_skipped_to_the_end() {
        assert_eq!(skip_white(b" \t\nx", 1), 4);
        assert_eq!(skip_white(b"  ", 1), 3);
    }
}
