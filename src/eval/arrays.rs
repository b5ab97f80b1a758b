//! Arrays: construction (`{...}`, `[...]`, `cat`, promotion), indexing, indexed assignment and
//! fields of records.
//!
//! Reads [`Value`]s and evaluated subscripts ([`Sel`]); produces values, or errors without a
//! span (the caller adds it). Every array built here is checked against
//! [`MAX_ARRAY_ELEMENTS`] before it is allocated.

use super::error::{EvalErrorKind, KindResult, wrong_type};
use super::{Array, MAX_ARRAY_ELEMENTS, Value};

/// One evaluated subscript, 0-based.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Sel {
    /// A scalar subscript: removes the dimension.
    One(usize),
    /// A vector subscript: keeps the dimension, with these positions.
    Many(Vec<usize>),
    /// `:`, or a dimension without subscript.
    All,
}

/// The element count of an array with sizes `dims`, if it is within the limit. Each size
/// is limited too, so that an empty array cannot have a size of 10^18 along another
/// dimension.
pub(crate) fn check_size(dims: &[usize]) -> KindResult<usize> {
    let size = dims.iter().fold(1u128, |n, d| n.saturating_mul(*d as u128));
    let largest = dims.iter().copied().max().unwrap_or(0) as u128;
    if size > MAX_ARRAY_ELEMENTS as u128 || largest > MAX_ARRAY_ELEMENTS as u128 {
        return Err(EvalErrorKind::ArrayTooLarge {
            size: u64::try_from(size.max(largest)).unwrap_or(u64::MAX),
            limit: MAX_ARRAY_ELEMENTS,
        });
    }
    Ok(size as usize)
}

/// A subscript value for a dimension of `size` (the `dim`-th, from 1).
pub(crate) fn selection(value: Value, size: usize, dim: usize) -> KindResult<Sel> {
    match value {
        Value::Array(a) if a.ndims() == 1 => {
            let positions = a
                .elements()
                .iter()
                .map(|v| position(v, size, dim))
                .collect::<KindResult<_>>()?;
            Ok(Sel::Many(positions))
        }
        Value::Array(a) => Err(wrong_type(
            "a subscript",
            "a scalar or a vector",
            Value::Array(a).type_text(),
        )),
        scalar => Ok(Sel::One(position(&scalar, size, dim)?)),
    }
}

/// A scalar subscript -> 0-based position. Booleans index `false` = 1, `true` = 2;
/// enumeration literals by their position.
fn position(v: &Value, size: usize, dim: usize) -> KindResult<usize> {
    let index = match v {
        Value::Integer(i) => *i,
        Value::Enum { index, .. } => i64::from(*index),
        Value::Boolean(b) => i64::from(*b) + 1,
        other => return Err(wrong_type("a subscript", "Integer", other.type_text())),
    };
    if index >= 1 && (index as u128) <= size as u128 {
        Ok(index as usize - 1)
    } else {
        Err(EvalErrorKind::IndexOutOfRange { index, size, dim })
    }
}

/// The positions picked along one dimension.
enum Pick<'s> {
    One(usize),
    List(&'s [usize]),
    /// All of `0..n`.
    Range(usize),
}

impl Pick<'_> {
    fn len(&self) -> usize {
        match self {
            Pick::One(_) => 1,
            Pick::List(v) => v.len(),
            Pick::Range(n) => *n,
        }
    }

    fn get(&self, i: usize) -> usize {
        match self {
            Pick::One(p) => *p,
            Pick::List(v) => v[i],
            Pick::Range(_) => i,
        }
    }
}

/// For each dimension the positions picked, and the sizes of the result.
fn picks<'s>(dims: &[usize], sels: &'s [Sel]) -> (Vec<Pick<'s>>, Vec<usize>) {
    let mut picks = Vec::with_capacity(dims.len());
    let mut kept = Vec::new();
    for (k, &n) in dims.iter().enumerate() {
        let pick = match sels.get(k) {
            Some(Sel::One(i)) => Pick::One(*i),
            Some(Sel::Many(v)) => Pick::List(v),
            Some(Sel::All) | None => Pick::Range(n),
        };
        if !matches!(pick, Pick::One(_)) {
            kept.push(pick.len());
        }
        picks.push(pick);
    }
    (picks, kept)
}

/// Row-major strides of an array with sizes `dims`.
pub(crate) fn strides(dims: &[usize]) -> Vec<usize> {
    let mut strides = vec![1usize; dims.len()];
    for k in (0..dims.len().saturating_sub(1)).rev() {
        strides[k] = strides[k + 1].saturating_mul(dims[k + 1]);
    }
    strides
}

/// The flat positions of all combinations of picks, in row-major order. Callers check the
/// count first.
fn flat_positions(dims: &[usize], picks: &[Pick]) -> Vec<usize> {
    let strides = strides(dims);
    let total: usize = picks.iter().map(Pick::len).product();
    let mut out = Vec::with_capacity(total);
    if total == 0 {
        return out;
    }
    let mut idx = vec![0usize; picks.len()];
    loop {
        let flat = idx
            .iter()
            .zip(picks)
            .zip(&strides)
            .map(|((i, p), s)| p.get(*i) * s)
            .sum();
        out.push(flat);
        let mut k = picks.len();
        loop {
            if k == 0 {
                return out;
            }
            k -= 1;
            idx[k] += 1;
            if idx[k] < picks[k].len() {
                break;
            }
            idx[k] = 0;
        }
    }
}

/// `a[sels]`.
pub(crate) fn select(a: &Array, sels: &[Sel]) -> KindResult<Value> {
    let (picks, kept) = picks(a.dims(), sels);
    check_size(&kept)?;
    let elements = flat_positions(a.dims(), &picks)
        .into_iter()
        .map(|p| a.elements()[p].clone())
        .collect();
    Ok(Value::from_dims(kept, elements))
}

/// `v[sels]` for any value; no subscripts give the value itself.
pub(crate) fn select_value(value: &Value, sels: &[Sel]) -> KindResult<Value> {
    match value {
        _ if sels.is_empty() => Ok(value.clone()),
        Value::Array(a) => select(a, sels),
        _ => Err(EvalErrorKind::TooManySubscripts {
            given: sels.len(),
            ndims: 0,
        }),
    }
}

/// `a[sels] := new`. The right-hand side must have the size of the selection; elements are
/// assigned in the order of the subscripts, so `v[{1, 1}] := {2, 3}` leaves `v[1] = 3`.
pub(crate) fn assign_selected(a: &mut Array, sels: &[Sel], new: Value) -> KindResult<()> {
    let (picks, kept) = picks(a.dims(), sels);
    if new.dims() != kept.as_slice() {
        return Err(EvalErrorKind::ShapeMismatch {
            op: ":=".into(),
            lhs: kept,
            rhs: new.dims().to_vec(),
        });
    }
    check_size(&kept)?;
    let positions = flat_positions(a.dims(), &picks);
    let values = match new {
        Value::Array(b) => b.into_elements(),
        scalar => vec![scalar],
    };
    let elements = a.elements_mut();
    for (p, v) in positions.into_iter().zip(values) {
        elements[p] = conform(v, &elements[p]);
    }
    Ok(())
}

/// A new value for a place that holds `old`: an Integer put where a Real was becomes Real.
pub(crate) fn conform(new: Value, old: &Value) -> Value {
    let old_is_real = match old {
        Value::Array(a) => matches!(a.elements().first(), Some(Value::Real(_))),
        other => matches!(other, Value::Real(_)),
    };
    if old_is_real { to_real(new) } else { new }
}

/// Integers (also inside arrays) converted to Real; other values unchanged.
pub(crate) fn to_real(v: Value) -> Value {
    match v {
        Value::Integer(i) => Value::Real(i as f64),
        Value::Array(a) => {
            let (dims, elements) = a.into_parts();
            Value::Array(Array::from_parts(
                dims,
                elements.into_iter().map(to_real).collect(),
            ))
        }
        other => other,
    }
}

/// `r.name`; for an array of records, the array of their fields.
pub(crate) fn field(value: Value, name: &str) -> KindResult<Value> {
    match value {
        Value::Record { type_name, fields } => fields
            .into_iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
            .ok_or(EvalErrorKind::NoSuchField {
                record: type_name,
                field: name.to_string(),
            }),
        Value::Array(a) => {
            let (dims, elements) = a.into_parts();
            let fields = elements
                .into_iter()
                .map(|e| field(e, name))
                .collect::<KindResult<Vec<_>>>()?;
            combine(dims, fields, ".")
        }
        other => Err(EvalErrorKind::NoSuchField {
            record: other.type_text(),
            field: name.to_string(),
        }),
    }
}

/// Values of equal sizes `d` laid out as an array of sizes `outer ++ d`.
pub(crate) fn combine(outer: Vec<usize>, values: Vec<Value>, op: &str) -> KindResult<Value> {
    let inner = values.first().map_or(Vec::new(), |v| v.dims().to_vec());
    let mut dims = outer;
    dims.extend_from_slice(&inner);
    check_size(&dims)?;
    let mut elements = Vec::new();
    for v in values {
        if v.dims() != inner.as_slice() {
            return Err(EvalErrorKind::ShapeMismatch {
                op: op.to_string(),
                lhs: inner,
                rhs: v.dims().to_vec(),
            });
        }
        match v {
            Value::Array(a) => elements.extend(a.into_elements()),
            scalar => elements.push(scalar),
        }
    }
    unify(&mut elements)?;
    Ok(Value::from_dims(dims, elements))
}

/// `{a, b, c}`: a new first dimension.
pub(crate) fn stack(values: Vec<Value>) -> KindResult<Value> {
    combine(vec![values.len()], values, "{...}")
}

/// The broad kind of a scalar, for type compatibility: numbers mix, the rest must match.
fn kind_of(v: &Value) -> (u8, &str) {
    match v {
        Value::Real(_) | Value::Integer(_) => (0, ""),
        Value::Boolean(_) => (1, ""),
        Value::String(_) => (2, ""),
        Value::Enum { type_name, .. } => (3, type_name.rsplit('.').next().unwrap_or("")),
        Value::Record { type_name, .. } => (4, type_name),
        Value::Array(_) => (5, ""),
    }
}

/// Checks that elements have one type; Integers become Real when a Real is among them.
pub(crate) fn unify(elements: &mut [Value]) -> KindResult<()> {
    let Some(first) = elements.first() else {
        return Ok(());
    };
    let kind = kind_of(first);
    if let Some(other) = elements.iter().find(|e| kind_of(e) != kind) {
        return Err(EvalErrorKind::MixedTypes {
            first: first.type_text(),
            other: other.type_text(),
        });
    }
    if elements.iter().any(|e| matches!(e, Value::Real(_))) {
        for e in elements.iter_mut() {
            if let Value::Integer(i) = e {
                *e = Value::Real(*i as f64);
            }
        }
    }
    Ok(())
}

/// `promote(v, n)`: sizes 1 added at the end up to `n` dimensions.
pub(crate) fn promote(v: Value, n: usize) -> Value {
    let nd = v.dims().len();
    if nd >= n {
        return v;
    }
    let (mut dims, elements) = match v {
        Value::Array(a) => a.into_parts(),
        scalar => (Vec::new(), vec![scalar]),
    };
    dims.resize(n, 1);
    Value::Array(Array::from_parts(dims, elements))
}

/// `cat(k + 1, values...)`: concatenation along the 0-based dimension `k`.
pub(crate) fn cat(k: usize, values: Vec<Value>) -> KindResult<Value> {
    let mut arrays = Vec::with_capacity(values.len());
    for v in values {
        match v {
            Value::Array(a) => arrays.push(a),
            other => {
                let what = "an argument of `cat`";
                return Err(wrong_type(what, "an array", other.type_text()));
            }
        }
    }
    let dims = cat_dims(k, &arrays)?;
    if check_size(&dims)? == 0 {
        return Ok(Value::from_dims(dims, Vec::new()));
    }
    let elements = cat_elements(k, &dims, &arrays)?;
    Ok(Value::from_dims(dims, elements))
}

/// The sizes of the concatenation along dimension `k` (0-based).
fn cat_dims(k: usize, arrays: &[Array]) -> KindResult<Vec<usize>> {
    let Some(first) = arrays.first() else {
        return Err(wrong_type("`cat`", "at least one array", "nothing".into()));
    };
    let nd = first.ndims();
    if k >= nd {
        let (dim, function) = (k as i64 + 1, "cat".to_string());
        return Err(EvalErrorKind::BadDimension {
            function,
            dim,
            ndims: nd,
        });
    }
    let mut dims = first.dims().to_vec();
    dims[k] = 0;
    for a in arrays {
        let fits = a.ndims() == nd && (0..nd).all(|j| j == k || a.dims()[j] == first.dims()[j]);
        if !fits {
            let (lhs, rhs) = (first.dims().to_vec(), a.dims().to_vec());
            return Err(EvalErrorKind::ShapeMismatch {
                op: "cat".into(),
                lhs,
                rhs,
            });
        }
        dims[k] = dims[k].saturating_add(a.dims()[k]);
    }
    Ok(dims)
}

fn cat_elements(k: usize, dims: &[usize], arrays: &[Array]) -> KindResult<Vec<Value>> {
    let outer: usize = dims[..k].iter().product();
    let inner: usize = dims[k + 1..].iter().product();
    let mut elements = Vec::with_capacity(outer * dims[k] * inner);
    for o in 0..outer {
        for a in arrays {
            let block = a.dims()[k] * inner;
            elements.extend_from_slice(&a.elements()[o * block..(o + 1) * block]);
        }
    }
    unify(&mut elements)?;
    Ok(elements)
}

/// `[a, b]` (k = 1) and `[a; b]` (k = 0): operands promoted to at least two dimensions.
pub(crate) fn concatenate_promoted(k: usize, values: Vec<Value>) -> KindResult<Value> {
    let n = values
        .iter()
        .map(|v| v.dims().len())
        .max()
        .unwrap_or(0)
        .max(2);
    let promoted = values.into_iter().map(|v| promote(v, n)).collect();
    cat(k, promoted)
}

/// The slices of an array along its first dimension (the values a `for` loop takes).
pub(crate) fn slices(a: Array) -> KindResult<Vec<Value>> {
    let (dims, elements) = a.into_parts();
    check_size(&dims[..1])?;
    let inner = dims[1..].to_vec();
    let block: usize = inner.iter().product();
    if block == 0 {
        check_size(&inner)?;
        let empty = Value::from_dims(inner, Vec::new());
        return Ok(vec![empty; dims[0]]);
    }
    let mut out = Vec::with_capacity(dims[0]);
    let mut rest = elements.into_iter();
    for _ in 0..dims[0] {
        let part: Vec<Value> = rest.by_ref().take(block).collect();
        out.push(Value::from_dims(inner.clone(), part));
    }
    Ok(out)
}
