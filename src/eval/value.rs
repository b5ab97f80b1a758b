//! The values compile-time evaluation produces: scalars, enumeration literals, arrays and
//! records.
//!
//! Reads nothing; produced by the evaluator and by an [`Env`](super::Env). An [`Array`] is
//! flat and row-major with at least one dimension; its elements are never arrays themselves.
//! `Display` writes a value as a Modelica literal (`1.5`, `{1, 2}`, `E.a`, `R(x = 1)`; an
//! empty array as `zeros(2, 0)`).

use std::fmt;

/// A compile-time value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
    /// A literal of an enumeration type; `index` is its position counted from 1, the value
    /// of `Integer(E.a)`.
    Enum {
        type_name: String,
        index: u32,
        literal: String,
    },
    Array(Array),
    /// A record value; fields in declaration order.
    Record {
        type_name: String,
        fields: Vec<(String, Value)>,
    },
}

/// A rectangular array: `dims` (at least one), elements in row-major order.
#[derive(Clone, Debug, PartialEq)]
pub struct Array {
    dims: Vec<usize>,
    elements: Vec<Value>,
}

impl Array {
    /// An array of the given sizes; `None` unless there is at least one dimension, the
    /// element count is the product of the sizes and no element is an array.
    pub fn new(dims: Vec<usize>, elements: Vec<Value>) -> Option<Array> {
        let count = dims.iter().try_fold(1usize, |n, d| n.checked_mul(*d))?;
        let flat = elements.iter().all(|e| !matches!(e, Value::Array(_)));
        (!dims.is_empty() && count == elements.len() && flat).then_some(Array { dims, elements })
    }

    /// A vector of scalar (non-array) elements; `None` if an element is an array.
    pub fn vector(elements: Vec<Value>) -> Option<Array> {
        Array::new(vec![elements.len()], elements)
    }

    /// Callers guarantee the invariants of [`Array::new`].
    pub(crate) fn from_parts(dims: Vec<usize>, elements: Vec<Value>) -> Array {
        debug_assert!(Array::new(dims.clone(), elements.clone()).is_some());
        Array { dims, elements }
    }

    pub fn dims(&self) -> &[usize] {
        &self.dims
    }

    pub fn ndims(&self) -> usize {
        self.dims.len()
    }

    pub fn elements(&self) -> &[Value] {
        &self.elements
    }

    pub(crate) fn elements_mut(&mut self) -> &mut [Value] {
        &mut self.elements
    }

    pub fn into_elements(self) -> Vec<Value> {
        self.elements
    }

    pub fn into_parts(self) -> (Vec<usize>, Vec<Value>) {
        (self.dims, self.elements)
    }

    /// The number of elements.
    pub fn len(&self) -> usize {
        self.elements.len()
    }

    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }
}

impl Value {
    /// A value with these sizes: the single element when `dims` is empty, else an array.
    pub(crate) fn from_dims(dims: Vec<usize>, mut elements: Vec<Value>) -> Value {
        if dims.is_empty() {
            elements.pop().unwrap_or(Value::Integer(0))
        } else {
            Value::Array(Array::from_parts(dims, elements))
        }
    }

    /// The sizes of the value: empty for a scalar.
    pub fn dims(&self) -> &[usize] {
        match self {
            Value::Array(a) => a.dims(),
            _ => &[],
        }
    }

    /// The elements of an array, or the value itself for a scalar.
    pub(crate) fn scalars(&self) -> &[Value] {
        match self {
            Value::Array(a) => a.elements(),
            other => std::slice::from_ref(other),
        }
    }

    /// The field at `path` of a record value (nested records followed); the value itself
    /// for an empty path.
    pub fn field_path(self, path: &[String]) -> Option<Value> {
        path.iter().try_fold(self, |v, name| match v {
            Value::Record { fields, .. } => match name.split_once('[') {
                // `T[2,3]`: an element of an array field.
                Some((base, index)) => {
                    let field = fields.into_iter().find(|(n, _)| n == base)?.1;
                    field.element_at(index.strip_suffix(']')?)
                }
                None => fields.into_iter().find(|(n, _)| n == name).map(|(_, v)| v),
            },
            _ => None,
        })
    }

    /// The element of an array at the written 1-based indices (`2,3`).
    fn element_at(self, index: &str) -> Option<Value> {
        let Value::Array(a) = self else { return None };
        let index: Vec<usize> = (index.split(','))
            .map(|i| i.trim().parse().ok())
            .collect::<Option<_>>()?;
        if index.len() != a.dims().len() {
            return None;
        }
        let mut at = 0;
        for (i, d) in index.iter().zip(a.dims()) {
            if *i == 0 || i > d {
                return None;
            }
            at = at * d + (i - 1);
        }
        a.into_elements().into_iter().nth(at)
    }

    /// The value as a Real: Reals and Integers.
    pub fn as_real(&self) -> Option<f64> {
        match self {
            Value::Real(x) => Some(*x),
            Value::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }

    pub fn as_integer(&self) -> Option<i64> {
        match self {
            Value::Integer(i) => Some(*i),
            _ => None,
        }
    }

    pub fn as_bool(&self) -> Option<bool> {
        match self {
            Value::Boolean(b) => Some(*b),
            _ => None,
        }
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::String(s) => Some(s),
            _ => None,
        }
    }

    /// The type as people write it: `Real`, `Integer[3]`, `E`, `R`, `Real[2, 0]`.
    pub fn type_text(&self) -> String {
        match self {
            Value::Array(a) => {
                let element = a
                    .elements()
                    .first()
                    .map_or("array".to_string(), |e| e.type_text());
                format!("{element}{}", dims_text(a.dims()))
            }
            other => other.scalar_type_text().to_string(),
        }
    }

    fn scalar_type_text(&self) -> &str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) => "Integer",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
            Value::Enum { type_name, .. } => type_name,
            Value::Record { type_name, .. } => type_name,
            Value::Array(_) => "array",
        }
    }
}

/// Sizes as written after a type: `[2, 3]`; empty for a scalar.
pub fn dims_text(dims: &[usize]) -> String {
    if dims.is_empty() {
        return String::new();
    }
    let sizes: Vec<String> = dims.iter().map(|d| d.to_string()).collect();
    format!("[{}]", sizes.join(", "))
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x:?}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => write!(f, "\"{}\"", escape(s)),
            Value::Enum {
                type_name, literal, ..
            } => write!(f, "{type_name}.{literal}"),
            Value::Array(a) if a.is_empty() => {
                let sizes: Vec<String> = a.dims().iter().map(|d| d.to_string()).collect();
                write!(f, "zeros({})", sizes.join(", "))
            }
            Value::Array(a) => write_nested(f, a.dims(), a.elements()),
            Value::Record { type_name, fields } => {
                write!(f, "{type_name}(")?;
                for (i, (name, value)) in fields.iter().enumerate() {
                    let sep = if i == 0 { "" } else { ", " };
                    write!(f, "{sep}{name} = {value}")?;
                }
                write!(f, ")")
            }
        }
    }
}

/// `{{1, 2}, {3, 4}}` for dims `[2, 2]`.
fn write_nested(f: &mut fmt::Formatter<'_>, dims: &[usize], elements: &[Value]) -> fmt::Result {
    let Some((&n, inner)) = dims.split_first() else {
        return match elements.first() {
            Some(e) => write!(f, "{e}"),
            None => Ok(()),
        };
    };
    let block: usize = inner.iter().product();
    write!(f, "{{")?;
    for i in 0..n {
        if i > 0 {
            write!(f, ", ")?;
        }
        let part = elements.get(i * block..(i + 1) * block).unwrap_or(&[]);
        write_nested(f, inner, part)?;
    }
    write!(f, "}}")
}

/// A string's text as a Modelica literal body: `"` and `\` escaped, control characters too.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            c => out.push(c),
        }
    }
    out
}

/// The text of a string literal as written between the quotes -> the string it stands for.
pub(crate) fn unescape(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    let mut chars = raw.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('r') => out.push('\r'),
            Some('a') => out.push('\u{7}'),
            Some('b') => out.push('\u{8}'),
            Some('f') => out.push('\u{c}'),
            Some('v') => out.push('\u{b}'),
            Some(other) => out.push(other),
            None => out.push('\\'),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrays_check_their_invariants() {
        assert!(Array::new(vec![2, 2], vec![Value::Integer(1); 4]).is_some());
        assert!(Array::new(vec![2, 2], vec![Value::Integer(1); 3]).is_none());
        assert!(Array::new(vec![], vec![Value::Integer(1)]).is_none());
        let inner = Value::Array(Array::vector(vec![Value::Integer(1)]).unwrap());
        assert!(Array::vector(vec![inner]).is_none());
        assert!(Array::new(vec![usize::MAX, 3], vec![]).is_none());
    }

    #[test]
    fn values_display_as_modelica_literals() {
        let m = Array::new(
            vec![2, 2],
            vec![1, 2, 3, 4].into_iter().map(Value::Integer).collect(),
        );
        assert_eq!(Value::Array(m.unwrap()).to_string(), "{{1, 2}, {3, 4}}");
        assert_eq!(Value::Real(1.0).to_string(), "1.0");
        assert_eq!(Value::Real(-0.25).to_string(), "-0.25");
        assert_eq!(Value::String("a\"b".into()).to_string(), "\"a\\\"b\"");
        let r = Value::Record {
            type_name: "R".into(),
            fields: vec![("x".into(), Value::Boolean(true))],
        };
        assert_eq!(r.to_string(), "R(x = true)");
        let empty = Value::Array(Array::new(vec![2, 0], vec![]).unwrap());
        assert_eq!(empty.to_string(), "zeros(2, 0)");
        assert_eq!(empty.type_text(), "array[2, 0]");
    }

    #[test]
    fn string_escapes_are_read() {
        assert_eq!(unescape(r#"a\"b\\c\nd"#), "a\"b\\c\nd");
        assert_eq!(unescape(r"\'\?"), "'?");
    }
}
