//! `String(x, ...)`: the text of a Real, Integer, Boolean or enumeration value.
//!
//! Reads the value and the options `significantDigits` (Reals, default 6), `minimumLength`,
//! `leftJustified` and `format` (a C-style conversion such as `"8.3f"`, `"e"`, `"-6d"`),
//! positionally after the value or by name. Produces a String; Reals are written as C's
//! `%.<n>g` writes them, so `String(1.0)` is `"1"` and `String(1e6)` is `"1e+06"`.

use super::builtins::arity;
use super::error::{EvalErrorKind, KindResult, wrong_type};
use super::{MAX_STRING_BYTES, Value};

/// The largest precision or width accepted in an option or format.
const MAX_DIGITS: usize = 1000;

struct Options {
    significant_digits: usize,
    minimum_length: usize,
    left_justified: bool,
    format: Option<String>,
}

pub(crate) fn string(args: Vec<Value>, named: Vec<(String, Value)>) -> KindResult<Value> {
    let given = args.len() + named.len();
    let mut args = args.into_iter();
    let Some(x) = args.next() else {
        return Err(arity("String", given, "1 to 4"));
    };
    let order: &[&str] = match x {
        Value::Real(_) => &["significantDigits", "minimumLength", "leftJustified"],
        Value::Integer(_) | Value::Boolean(_) | Value::Enum { .. } => {
            &["minimumLength", "leftJustified"]
        }
        other => {
            let expected = "a Real, Integer, Boolean or enumeration value";
            let what = "the argument of `String`";
            return Err(wrong_type(what, expected, other.type_text()));
        }
    };
    let formattable = matches!(x, Value::Real(_) | Value::Integer(_));
    let options = gather_options(args.collect(), named, order, formattable)?;
    let options = read_options(options)?;
    let text = match &options.format {
        Some(f) => printf(f, &x)?,
        None => plain(&x, options.significant_digits),
    };
    pad(text, options.minimum_length, options.left_justified)
}

/// The options by name: positional ones in `order`, then named ones (`format` only for
/// numbers).
fn gather_options(
    positional: Vec<Value>,
    named: Vec<(String, Value)>,
    order: &[&str],
    formattable: bool,
) -> KindResult<Vec<(String, Value)>> {
    let given = 1 + positional.len() + named.len();
    let mut options: Vec<(String, Value)> = Vec::new();
    for (i, v) in positional.into_iter().enumerate() {
        let Some(name) = order.get(i) else {
            let expected = format!("at most {}", order.len() + 1);
            return Err(arity("String", given, &expected));
        };
        options.push((name.to_string(), v));
    }
    for (name, v) in named {
        let known = order.contains(&name.as_str()) || (formattable && name == "format");
        let function = "String".to_string();
        if !known {
            return Err(EvalErrorKind::UnknownArgument { function, name });
        }
        if options.iter().any(|(n, _)| *n == name) {
            return Err(EvalErrorKind::DuplicateArgument { function, name });
        }
        options.push((name, v));
    }
    Ok(options)
}

fn read_options(given: Vec<(String, Value)>) -> KindResult<Options> {
    let mut o = Options {
        significant_digits: 6,
        minimum_length: 0,
        left_justified: true,
        format: None,
    };
    for (name, v) in given {
        let what = || format!("`{name}` of `String`");
        match (name.as_str(), v) {
            ("significantDigits", Value::Integer(n)) => o.significant_digits = digits(&name, n)?,
            ("minimumLength", Value::Integer(n)) => o.minimum_length = n.max(0) as usize,
            ("leftJustified", Value::Boolean(b)) => o.left_justified = b,
            ("format", Value::String(s)) => o.format = Some(s),
            ("leftJustified", other) => {
                return Err(wrong_type(what(), "a Boolean", other.type_text()));
            }
            ("format", other) => return Err(wrong_type(what(), "a String", other.type_text())),
            (_, other) => return Err(wrong_type(what(), "an Integer", other.type_text())),
        }
    }
    Ok(o)
}

fn digits(name: &str, n: i64) -> KindResult<usize> {
    match usize::try_from(n) {
        Ok(d) if d <= MAX_DIGITS => Ok(d),
        _ => Err(EvalErrorKind::Domain {
            function: "String".into(),
            argument: format!("{name} = {n}"),
        }),
    }
}

/// The default text of a value.
fn plain(x: &Value, significant_digits: usize) -> String {
    match x {
        Value::Real(r) => general(*r, significant_digits, false, false),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::Enum { literal, .. } => literal.clone(),
        other => other.to_string(),
    }
}

fn pad(text: String, minimum: usize, left: bool) -> KindResult<Value> {
    if minimum > MAX_STRING_BYTES {
        return Err(EvalErrorKind::StringTooLong {
            limit: MAX_STRING_BYTES,
        });
    }
    let fill = " ".repeat(minimum.saturating_sub(text.chars().count()));
    Ok(Value::String(if left {
        format!("{text}{fill}")
    } else {
        format!("{fill}{text}")
    }))
}

/// C's `%.<precision>g`: scientific notation when the exponent is below -4 or not below the
/// precision, else fixed; trailing zeros removed unless `alternate` (`#`).
pub(crate) fn general(x: f64, precision: usize, alternate: bool, upper: bool) -> String {
    let p = precision.max(1);
    let sci = format!("{:.*e}", p - 1, x);
    let (mantissa, exponent) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    if exponent < -4 || exponent >= p as i32 {
        let mantissa = if alternate {
            mantissa.to_string()
        } else {
            strip_zeros(mantissa)
        };
        return format!("{mantissa}{}", exponent_text(exponent, upper));
    }
    let decimals = (p as i32 - 1 - exponent) as usize;
    let fixed = format!("{x:.decimals$}");
    if alternate {
        fixed
    } else {
        strip_zeros(&fixed)
    }
}

/// C's `%.<precision>e`: `1.500000e+02`.
fn scientific(x: f64, precision: usize, upper: bool) -> String {
    let sci = format!("{:.*e}", precision, x);
    let (mantissa, exponent) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    format!("{mantissa}{}", exponent_text(exponent, upper))
}

fn exponent_text(exponent: i32, upper: bool) -> String {
    let e = if upper { 'E' } else { 'e' };
    let sign = if exponent < 0 { '-' } else { '+' };
    format!("{e}{sign}{:02}", exponent.unsigned_abs())
}

fn strip_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// A C conversion `[%][flags][width][.precision]conversion` (`f e E g G d i`) of `x`.
fn printf(format: &str, x: &Value) -> KindResult<String> {
    let bad = || EvalErrorKind::Domain {
        function: "String".into(),
        argument: format!("format = \"{format}\""),
    };
    let spec = format.strip_prefix('%').unwrap_or(format);
    let flags: String = spec.chars().take_while(|c| "-+ 0#".contains(*c)).collect();
    let rest = &spec[flags.len()..];
    let width_text: String = rest.chars().take_while(char::is_ascii_digit).collect();
    let rest = &rest[width_text.len()..];
    let (precision_text, rest) = match rest.strip_prefix('.') {
        Some(r) => {
            let p: String = r.chars().take_while(char::is_ascii_digit).collect();
            let tail = &r[p.len()..];
            (Some(p), tail)
        }
        None => (None, rest),
    };
    let number = |t: &str| t.parse::<usize>().ok().filter(|n| *n <= MAX_DIGITS);
    let width = if width_text.is_empty() {
        0
    } else {
        number(&width_text).ok_or_else(bad)?
    };
    let precision = match &precision_text {
        None => None,
        Some(p) if p.is_empty() => Some(0),
        Some(p) => Some(number(p).ok_or_else(bad)?),
    };
    let mut chars = rest.chars();
    let (Some(conversion), None) = (chars.next(), chars.next()) else {
        return Err(bad());
    };
    let body = convert(conversion, precision, flags.contains('#'), x).ok_or_else(bad)?;
    Ok(justify(body, &flags, width))
}

/// The digits of one conversion, without padding; `None` for an unknown conversion or a
/// Real given to `d`/`i`.
fn convert(
    conversion: char,
    precision: Option<usize>,
    alternate: bool,
    x: &Value,
) -> Option<String> {
    let real = x.as_real()?;
    let p = precision.unwrap_or(6);
    match conversion {
        'f' | 'F' => Some(format!("{real:.p$}")),
        'e' | 'E' => Some(scientific(real, p, conversion == 'E')),
        'g' | 'G' => Some(general(real, p, alternate, conversion == 'G')),
        'd' | 'i' => x.as_integer().map(|i| i.to_string()),
        _ => None,
    }
}

/// Sign flags and padding to `width`: `-` pads on the right, `0` with zeros after the sign.
fn justify(body: String, flags: &str, width: usize) -> String {
    let negative = body.starts_with('-');
    let digits = body.trim_start_matches('-');
    let sign = match (negative, flags.contains('+'), flags.contains(' ')) {
        (true, _, _) => "-",
        (false, true, _) => "+",
        (false, false, true) => " ",
        _ => "",
    };
    let length = sign.len() + digits.chars().count();
    let fill = width.saturating_sub(length);
    if flags.contains('-') {
        format!("{sign}{digits}{}", " ".repeat(fill))
    } else if flags.contains('0') {
        format!("{sign}{}{digits}", "0".repeat(fill))
    } else {
        format!("{}{sign}{digits}", " ".repeat(fill))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Expected texts are what C's printf writes for the same conversions.
    #[test]
    fn general_format_matches_c() {
        assert_eq!(general(1.0, 6, false, false), "1");
        assert_eq!(general(0.1, 6, false, false), "0.1");
        assert_eq!(general(2.0 / 3.0, 6, false, false), "0.666667");
        assert_eq!(general(123456789.0, 6, false, false), "1.23457e+08");
        assert_eq!(general(100000.0, 6, false, false), "100000");
        assert_eq!(general(1e6, 6, false, false), "1e+06");
        assert_eq!(general(0.0001, 6, false, false), "0.0001");
        assert_eq!(general(1e-5, 6, false, false), "1e-05");
        assert_eq!(general(-2.5e-300, 3, false, false), "-2.5e-300");
        assert_eq!(general(0.0, 6, false, false), "0");
        assert_eq!(general(1.23456, 3, false, true), "1.23");
        assert_eq!(general(1.5, 4, true, false), "1.500");
    }

    #[test]
    fn printf_conversions_match_c() {
        let x = Value::Real(1.23456);
        assert_eq!(printf("8.3f", &x).unwrap(), "   1.235");
        assert_eq!(printf("%-8.2f", &x).unwrap(), "1.23    ");
        assert_eq!(printf("+.1e", &x).unwrap(), "+1.2e+00");
        assert_eq!(printf("E", &Value::Real(-1234.5)).unwrap(), "-1.234500E+03");
        assert_eq!(printf("06d", &Value::Integer(-42)).unwrap(), "-00042");
        assert_eq!(printf("g", &Value::Integer(7)).unwrap(), "7");
        assert!(printf("d", &Value::Real(1.5)).is_err());
        assert!(printf("8.3q", &x).is_err());
        assert!(printf("", &x).is_err());
    }
}
