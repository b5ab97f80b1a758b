//! Operators on values: arithmetic, relations and logic, on scalars and arrays.
//!
//! Reads two (or one) [`Value`]s and an operator of the syntax tree; produces the result or
//! an error without a span. Integer arithmetic is checked (overflow is an error), `/` and `^`
//! give Reals, a Real result that is not finite is an error. Array rules follow the
//! specification's section 10.6: `+ -` need equal sizes, `.+ .- .* ./ .^` also broadcast a
//! scalar, `*` scales or forms vector/matrix products, `/` divides by a scalar, `^` raises a
//! scalar or a square matrix, relations take scalars, `and or not` work element-wise.

use std::cmp::Ordering;

use super::arrays::check_size;
use super::error::{EvalErrorKind, KindResult};
use super::{Array, MAX_LOOP_ITERATIONS, Value};
use crate::syntax::ast::{BinaryOp, UnaryOp};

/// A scalar number.
#[derive(Clone, Copy)]
pub(crate) enum Num {
    Int(i64),
    Real(f64),
}

impl Num {
    pub(crate) fn of(v: &Value) -> Option<Num> {
        match v {
            Value::Integer(i) => Some(Num::Int(*i)),
            Value::Real(x) => Some(Num::Real(*x)),
            _ => None,
        }
    }

    pub(crate) fn real(self) -> f64 {
        match self {
            Num::Int(i) => i as f64,
            Num::Real(x) => x,
        }
    }
}

/// A Real result, or an error when it is not finite.
pub(crate) fn finite(x: f64, operation: impl FnOnce() -> String) -> KindResult<Value> {
    if x.is_finite() {
        Ok(Value::Real(x))
    } else {
        Err(EvalErrorKind::RealOverflow {
            operation: operation(),
        })
    }
}

pub(crate) fn unary(op: UnaryOp, v: Value) -> KindResult<Value> {
    match v {
        Value::Array(a) => map(a, |e| unary(op, e)),
        scalar => unary_scalar(op, scalar),
    }
}

fn unary_scalar(op: UnaryOp, v: Value) -> KindResult<Value> {
    let bad = |v: &Value| EvalErrorKind::UnaryType {
        op: op.symbol().to_string(),
        operand: v.type_text(),
    };
    match (op, &v) {
        (UnaryOp::Not, Value::Boolean(b)) => Ok(Value::Boolean(!b)),
        (UnaryOp::Plus | UnaryOp::ElemPlus, Value::Integer(_) | Value::Real(_)) => Ok(v),
        (UnaryOp::Minus | UnaryOp::ElemMinus, Value::Real(x)) => Ok(Value::Real(-x)),
        (UnaryOp::Minus | UnaryOp::ElemMinus, Value::Integer(i)) => i
            .checked_neg()
            .map(Value::Integer)
            .ok_or_else(|| EvalErrorKind::IntegerOverflow {
                operation: format!("-({i})"),
            }),
        _ => Err(bad(&v)),
    }
}

/// Applies `f` to every element.
pub(crate) fn map(a: Array, mut f: impl FnMut(Value) -> KindResult<Value>) -> KindResult<Value> {
    let (dims, elements) = a.into_parts();
    let elements = elements
        .into_iter()
        .map(&mut f)
        .collect::<KindResult<Vec<_>>>()?;
    Ok(Value::Array(Array::from_parts(dims, elements)))
}

pub(crate) fn binary(op: BinaryOp, a: Value, b: Value) -> KindResult<Value> {
    use BinaryOp::*;
    let both_scalar = a.dims().is_empty() && b.dims().is_empty();
    if both_scalar {
        return scalar_binary(op, &a, &b);
    }
    match op {
        Add | Sub | And | Or => elementwise(op, a, b, false),
        ElemAdd | ElemSub | ElemMul | ElemDiv | ElemPow => elementwise(op, a, b, true),
        Mul if a.dims().is_empty() || b.dims().is_empty() => elementwise(op, a, b, true),
        Mul => multiply(a, b),
        Div if b.dims().is_empty() => elementwise(op, a, b, true),
        Pow => matrix_power(a, b),
        Div => Err(mismatch(op, &a, &b)),
        Lt | Le | Gt | Ge | Eq | Ne => Err(EvalErrorKind::BinaryTypes {
            op: op.symbol().to_string(),
            lhs: a.type_text(),
            rhs: b.type_text(),
        }),
    }
}

fn mismatch(op: BinaryOp, a: &Value, b: &Value) -> EvalErrorKind {
    EvalErrorKind::ShapeMismatch {
        op: op.symbol().to_string(),
        lhs: a.dims().to_vec(),
        rhs: b.dims().to_vec(),
    }
}

/// Element by element; with `broadcast`, a scalar operand pairs with every element.
fn elementwise(op: BinaryOp, a: Value, b: Value, broadcast: bool) -> KindResult<Value> {
    match (a, b) {
        (Value::Array(x), Value::Array(y)) => {
            if x.dims() != y.dims() {
                let (lhs, rhs) = (x.dims().to_vec(), y.dims().to_vec());
                return Err(EvalErrorKind::ShapeMismatch {
                    op: op.symbol().into(),
                    lhs,
                    rhs,
                });
            }
            let (dims, xs) = x.into_parts();
            let elements = xs
                .iter()
                .zip(y.elements())
                .map(|(p, q)| scalar_binary(op, p, q))
                .collect::<KindResult<Vec<_>>>()?;
            Ok(Value::Array(Array::from_parts(dims, elements)))
        }
        (Value::Array(x), s) if broadcast => map(x, |e| scalar_binary(op, &e, &s)),
        (s, Value::Array(y)) if broadcast => map(y, |e| scalar_binary(op, &s, &e)),
        (a, b) => Err(mismatch(op, &a, &b)),
    }
}

/// An operator on two scalars. Element-wise operators act as their plain forms here.
pub(crate) fn scalar_binary(op: BinaryOp, a: &Value, b: &Value) -> KindResult<Value> {
    use BinaryOp::*;
    let base = match op {
        ElemAdd => Add,
        ElemSub => Sub,
        ElemMul => Mul,
        ElemDiv => Div,
        ElemPow => Pow,
        other => other,
    };
    let bad = || EvalErrorKind::BinaryTypes {
        op: op.symbol().to_string(),
        lhs: a.type_text(),
        rhs: b.type_text(),
    };
    match base {
        Add | Sub | Mul | Div | Pow => arithmetic(base, a, b).ok_or_else(bad)?,
        And | Or => match (a, b) {
            (Value::Boolean(x), Value::Boolean(y)) => Ok(Value::Boolean(if base == And {
                *x && *y
            } else {
                *x || *y
            })),
            _ => Err(bad()),
        },
        _ => {
            let ordering = compare(a, b).ok_or_else(bad)?;
            Ok(Value::Boolean(relation(base, ordering)))
        }
    }
}

fn relation(op: BinaryOp, o: Ordering) -> bool {
    match op {
        BinaryOp::Lt => o == Ordering::Less,
        BinaryOp::Le => o != Ordering::Greater,
        BinaryOp::Gt => o == Ordering::Greater,
        BinaryOp::Ge => o != Ordering::Less,
        BinaryOp::Eq => o == Ordering::Equal,
        _ => o != Ordering::Equal,
    }
}

/// The order of two scalars of one kind: numbers, Booleans (`false < true`), strings,
/// literals of one enumeration. `None` for anything else.
pub(crate) fn compare(a: &Value, b: &Value) -> Option<Ordering> {
    match (a, b) {
        (Value::Integer(x), Value::Integer(y)) => Some(x.cmp(y)),
        (Value::Boolean(x), Value::Boolean(y)) => Some(x.cmp(y)),
        (Value::String(x), Value::String(y)) => Some(x.cmp(y)),
        (
            Value::Enum {
                type_name: t,
                index: i,
                ..
            },
            Value::Enum {
                type_name: u,
                index: j,
                ..
            },
        ) if super::iterate::same_enum_type(t, u) => Some(i.cmp(j)),
        _ => Num::of(a)?.real().partial_cmp(&Num::of(b)?.real()),
    }
}

/// `+ - * / ^` on numbers, `+` on strings; `None` for other operand types.
fn arithmetic(op: BinaryOp, a: &Value, b: &Value) -> Option<KindResult<Value>> {
    if let (BinaryOp::Add, Value::String(x), Value::String(y)) = (op, a, b) {
        return Some(concat(x, y));
    }
    let text = || format!("{a} {} {b}", op.symbol());
    Some(match (Num::of(a)?, Num::of(b)?) {
        (Num::Int(x), Num::Int(y))
            if matches!(op, BinaryOp::Add | BinaryOp::Sub | BinaryOp::Mul) =>
        {
            let r = match op {
                BinaryOp::Add => x.checked_add(y),
                BinaryOp::Sub => x.checked_sub(y),
                _ => x.checked_mul(y),
            };
            r.map(Value::Integer)
                .ok_or_else(|| EvalErrorKind::IntegerOverflow { operation: text() })
        }
        (x, y) => real_arithmetic(op, x.real(), y.real(), text),
    })
}

fn concat(x: &str, y: &str) -> KindResult<Value> {
    if x.len() + y.len() > super::MAX_STRING_BYTES {
        return Err(EvalErrorKind::StringTooLong {
            limit: super::MAX_STRING_BYTES,
        });
    }
    Ok(Value::String(format!("{x}{y}")))
}

fn real_arithmetic(op: BinaryOp, x: f64, y: f64, text: impl Fn() -> String) -> KindResult<Value> {
    let r = match op {
        BinaryOp::Add => x + y,
        BinaryOp::Sub => x - y,
        BinaryOp::Mul => x * y,
        BinaryOp::Div if y == 0.0 => {
            return Err(EvalErrorKind::DivisionByZero { operation: text() });
        }
        BinaryOp::Div => x / y,
        _ => return power(x, y, text),
    };
    finite(r, text)
}

/// `x ^ y` as C's `pow`, with its exceptional cases as errors.
fn power(x: f64, y: f64, text: impl Fn() -> String) -> KindResult<Value> {
    if x == 0.0 && y < 0.0 {
        return Err(EvalErrorKind::DivisionByZero { operation: text() });
    }
    if x < 0.0 && y.fract() != 0.0 {
        return Err(EvalErrorKind::Domain {
            function: "^".into(),
            argument: text(),
        });
    }
    finite(x.powf(y), text)
}

/// `*` of two arrays: vector·vector, vector*matrix, matrix*vector, matrix*matrix.
fn multiply(a: Value, b: Value) -> KindResult<Value> {
    let (Value::Array(x), Value::Array(y)) = (&a, &b) else {
        return Err(mismatch(BinaryOp::Mul, &a, &b));
    };
    let (l, m, vector_left) = match x.dims() {
        [m] => (1, *m, true),
        [l, m] => (*l, *m, false),
        _ => return Err(mismatch(BinaryOp::Mul, &a, &b)),
    };
    let (m2, n, vector_right) = match y.dims() {
        [m2] => (*m2, 1, true),
        [m2, n] => (*m2, *n, false),
        _ => return Err(mismatch(BinaryOp::Mul, &a, &b)),
    };
    if m != m2 {
        return Err(mismatch(BinaryOp::Mul, &a, &b));
    }
    let product = matmul(x.elements(), y.elements(), (l, m, n))?;
    let dims = match (vector_left, vector_right) {
        (true, true) => vec![],
        (true, false) => vec![n],
        (false, true) => vec![l],
        (false, false) => vec![l, n],
    };
    Ok(Value::from_dims(dims, product))
}

/// The `l x n` product of row-major `l x m` and `m x n` element lists. An empty sum is 0.0.
fn matmul(x: &[Value], y: &[Value], (l, m, n): (usize, usize, usize)) -> KindResult<Vec<Value>> {
    check_size(&[l, n])?;
    let mut out = Vec::with_capacity(l * n);
    for i in 0..l {
        for j in 0..n {
            let mut sum: Option<Value> = None;
            for k in 0..m {
                let term = scalar_binary(BinaryOp::Mul, &x[i * m + k], &y[k * n + j])?;
                sum = Some(match sum {
                    None => term,
                    Some(s) => scalar_binary(BinaryOp::Add, &s, &term)?,
                });
            }
            out.push(sum.unwrap_or(Value::Real(0.0)));
        }
    }
    Ok(out)
}

/// `A ^ k` for a square matrix and an Integer `k >= 0`: repeated multiplication.
fn matrix_power(a: Value, b: Value) -> KindResult<Value> {
    let square = matches!(a.dims(), [r, c] if r == c);
    let (Value::Array(m), Some(k), true) = (&a, b.as_integer(), square) else {
        return Err(mismatch(BinaryOp::Pow, &a, &b));
    };
    if k < 0 {
        let argument = format!("{a} ^ {k}");
        return Err(EvalErrorKind::Domain {
            function: "^".into(),
            argument,
        });
    }
    if k as u64 > MAX_LOOP_ITERATIONS as u64 {
        let limit = MAX_LOOP_ITERATIONS;
        return Err(EvalErrorKind::LoopLimit {
            function: None,
            limit,
        });
    }
    let n = m.dims()[0];
    let mut result: Vec<Value> = (0..n * n)
        .map(|p| Value::Integer(i64::from(p / n == p % n)))
        .collect();
    for step in 0..k {
        result = if step == 0 {
            m.elements().to_vec()
        } else {
            matmul(&result, m.elements(), (n, n, n))?
        };
    }
    Ok(Value::Array(Array::from_parts(vec![n, n], result)))
}
