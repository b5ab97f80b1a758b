//! Built-in array functions (specification section 10.3): `size`, `ndims`, `fill`, `zeros`,
//! `ones`, `linspace`, `identity`, `diagonal`, `cat`, `array`, `transpose`, `symmetric`,
//! `outerProduct`, `cross`, `skew`, `scalar`, `vector`, `matrix`.
//!
//! Reads evaluated arguments; produces the array (checked against the size limit before it
//! is allocated) or an error without a span.

use super::arrays::{self, check_size};
use super::builtins::{arity, exactly};
use super::error::{EvalErrorKind, KindResult, wrong_type};
use super::ops::Num;
use super::{Array, Value, dims_text};

pub(crate) const NAMES: &[&str] = &[
    "size",
    "ndims",
    "fill",
    "zeros",
    "ones",
    "linspace",
    "identity",
    "diagonal",
    "cat",
    "array",
    "transpose",
    "symmetric",
    "outerProduct",
    "cross",
    "skew",
    "scalar",
    "vector",
    "matrix",
];

pub(crate) fn apply(name: &str, args: Vec<Value>) -> KindResult<Value> {
    match name {
        "size" => size(args),
        "ndims" => exactly::<1>(name, args).map(|[a]| Value::Integer(a.dims().len() as i64)),
        "fill" => {
            let mut args = args.into_iter();
            let Some(s) = args.next() else {
                return Err(arity(name, 0, "at least 2"));
            };
            fill(name, s, args.collect(), 2)
        }
        "zeros" | "ones" => {
            let s = Value::Integer(i64::from(name == "ones"));
            fill(name, s, args, 1)
        }
        "linspace" => linspace(exactly(name, args)?),
        "identity" => {
            let [n] = exactly(name, args)?;
            let n = size_argument(name, &n)?;
            check_size(&[n, n])?;
            let elements = (0..n * n).map(|p| Value::Integer(i64::from(p / n == p % n)));
            square(n, elements.collect())
        }
        "diagonal" => diagonal(exactly(name, args)?),
        "cat" => cat(args),
        "array" => arrays::stack(args),
        "transpose" => transpose(exactly(name, args)?),
        "symmetric" => symmetric(exactly(name, args)?),
        "outerProduct" => outer_product(exactly(name, args)?),
        "cross" => cross(exactly(name, args)?),
        "skew" => skew(exactly(name, args)?),
        "scalar" => scalar(exactly(name, args)?),
        "vector" => vector(exactly(name, args)?),
        _ => matrix(exactly(name, args)?),
    }
}

/// A size argument: an Integer >= 0.
fn size_argument(function: &str, v: &Value) -> KindResult<usize> {
    match v {
        Value::Integer(n) => usize::try_from(*n).map_err(|_| EvalErrorKind::BadSize {
            function: function.to_string(),
            value: *n,
        }),
        other => Err(wrong_type(
            format!("a size argument of `{function}`"),
            "an Integer",
            other.type_text(),
        )),
    }
}

/// `size(A)` (all sizes) and `size(A, k)`.
fn size(args: Vec<Value>) -> KindResult<Value> {
    let given = args.len();
    let mut args = args.into_iter();
    match (args.next(), args.next(), args.next()) {
        (Some(a), k, None) => size_of(a.dims(), k),
        _ => Err(arity("size", given, "1 or 2")),
    }
}

/// `size` of a value with sizes `dims`: all of them, or the `k`-th.
pub(crate) fn size_of(dims: &[usize], k: Option<Value>) -> KindResult<Value> {
    let Some(k) = k else {
        let sizes = dims.iter().map(|d| Value::Integer(*d as i64)).collect();
        return arrays::stack(sizes);
    };
    let Some(k) = k.as_integer() else {
        let what = "the dimension of `size`";
        return Err(wrong_type(what, "an Integer", k.type_text()));
    };
    match usize::try_from(k)
        .ok()
        .filter(|k| (1..=dims.len()).contains(k))
    {
        Some(k) => Ok(Value::Integer(dims[k - 1] as i64)),
        None => Err(EvalErrorKind::BadDimension {
            function: "size".into(),
            dim: k,
            ndims: dims.len(),
        }),
    }
}

/// `fill(s, n1, n2, ...)`: sizes `n ++ size(s)`, every block a copy of `s`.
fn fill(name: &str, s: Value, sizes: Vec<Value>, min_args: usize) -> KindResult<Value> {
    if sizes.is_empty() {
        return Err(arity(name, min_args - 1, &format!("at least {min_args}")));
    }
    let mut dims = sizes
        .iter()
        .map(|n| size_argument(name, n))
        .collect::<KindResult<Vec<_>>>()?;
    dims.extend_from_slice(s.dims());
    let count = check_size(&dims)?;
    let block = s.scalars();
    let elements = if block.is_empty() {
        Vec::new()
    } else {
        block.iter().cycle().take(count).cloned().collect()
    };
    Ok(Value::Array(Array::from_parts(dims, elements)))
}

/// `linspace(x1, x2, n)`: `x1 + (x2 - x1) * (i - 1) / (n - 1)` for `i` in `1:n`, `n >= 2`.
fn linspace([x1, x2, n]: [Value; 3]) -> KindResult<Value> {
    let real = |v: &Value| {
        Num::of(v).map(Num::real).ok_or_else(|| {
            wrong_type(
                "an end point of `linspace`",
                "Integer or Real",
                v.type_text(),
            )
        })
    };
    let (a, b) = (real(&x1)?, real(&x2)?);
    let count = size_argument("linspace", &n)?;
    if count < 2 {
        let argument = format!("n = {n}");
        return Err(EvalErrorKind::Domain {
            function: "linspace".into(),
            argument,
        });
    }
    check_size(&[count])?;
    let last = (count - 1) as f64;
    let elements = (0..count)
        .map(|i| Value::Real(a + (b - a) * i as f64 / last))
        .collect();
    Ok(Value::Array(Array::from_parts(vec![count], elements)))
}

fn square(n: usize, elements: Vec<Value>) -> KindResult<Value> {
    check_size(&[n, n])?;
    Ok(Value::Array(Array::from_parts(vec![n, n], elements)))
}

/// A vector argument of `function`, as its elements.
fn vector_argument(function: &str, v: Value, len: Option<usize>) -> KindResult<Vec<Value>> {
    let fits = v.dims().len() == 1 && len.is_none_or(|n| v.dims()[0] == n);
    let numeric = v.scalars().iter().all(|e| Num::of(e).is_some());
    match v {
        Value::Array(a) if fits && numeric => Ok(a.into_elements()),
        other => {
            let expected = match len {
                Some(n) => format!("a vector of {n} numbers"),
                None => "a vector of numbers".to_string(),
            };
            Err(wrong_type(
                format!("the argument of `{function}`"),
                &expected,
                other.type_text(),
            ))
        }
    }
}

/// `diagonal(v)`: `v` on the diagonal, zeros elsewhere.
fn diagonal([v]: [Value; 1]) -> KindResult<Value> {
    let elements = vector_argument("diagonal", v, None)?;
    let n = elements.len();
    check_size(&[n, n])?;
    let zero = match elements.first() {
        Some(Value::Real(_)) => Value::Real(0.0),
        _ => Value::Integer(0),
    };
    let mut out = vec![zero; n * n];
    for (i, e) in elements.into_iter().enumerate() {
        out[i * n + i] = e;
    }
    square(n, out)
}

/// `cat(k, A, B, ...)`.
fn cat(args: Vec<Value>) -> KindResult<Value> {
    let mut args = args.into_iter();
    let (Some(k), Some(first)) = (args.next(), args.next()) else {
        return Err(arity("cat", 0, "at least 2"));
    };
    let Some(k) = k.as_integer() else {
        return Err(wrong_type(
            "the dimension of `cat`",
            "an Integer",
            k.type_text(),
        ));
    };
    let ndims = first.dims().len();
    let Some(k0) = usize::try_from(k).ok().and_then(|k| k.checked_sub(1)) else {
        return Err(EvalErrorKind::BadDimension {
            function: "cat".into(),
            dim: k,
            ndims,
        });
    };
    arrays::cat(k0, std::iter::once(first).chain(args).collect())
}

/// `transpose(A)`: the first two dimensions swapped.
fn transpose([a]: [Value; 1]) -> KindResult<Value> {
    let Value::Array(a) = a else {
        return Err(wrong_type(
            "the argument of `transpose`",
            "an array of 2 or more dimensions",
            a.type_text(),
        ));
    };
    if a.ndims() < 2 {
        let found = Value::Array(a).type_text();
        return Err(wrong_type(
            "the argument of `transpose`",
            "an array of 2 or more dimensions",
            found,
        ));
    }
    let mut dims = a.dims().to_vec();
    dims.swap(0, 1);
    if a.is_empty() {
        return Ok(Value::Array(Array::from_parts(dims, Vec::new())));
    }
    let (m, n) = (dims[0], dims[1]);
    let inner: usize = dims[2..].iter().product();
    let mut out = Vec::with_capacity(a.len());
    for j in 0..m {
        for i in 0..n {
            let start = (i * m + j) * inner;
            out.extend_from_slice(&a.elements()[start..start + inner]);
        }
    }
    Ok(Value::Array(Array::from_parts(dims, out)))
}

/// The elements of a square matrix argument and its size.
fn square_argument(function: &str, a: Value) -> KindResult<(Vec<Value>, usize)> {
    match a {
        Value::Array(a) if matches!(a.dims(), [r, c] if r == c) => {
            let n = a.dims()[0];
            Ok((a.into_elements(), n))
        }
        other => Err(wrong_type(
            format!("the argument of `{function}`"),
            "a square matrix",
            other.type_text(),
        )),
    }
}

/// `symmetric(A)`: the upper triangle (with the diagonal) mirrored.
fn symmetric([a]: [Value; 1]) -> KindResult<Value> {
    let (elements, n) = square_argument("symmetric", a)?;
    let out = (0..n * n)
        .map(|p| {
            let (i, j) = (p / n, p % n);
            elements[if i <= j { p } else { j * n + i }].clone()
        })
        .collect();
    square(n, out)
}

fn reals(elements: &[Value]) -> Vec<f64> {
    elements
        .iter()
        .map(|e| Num::of(e).map_or(0.0, Num::real))
        .collect()
}

fn real_array(dims: Vec<usize>, values: Vec<f64>) -> KindResult<Value> {
    check_size(&dims)?;
    if let Some(x) = values.iter().find(|x| !x.is_finite()) {
        let operation = format!("an element {x} of dimensions {}", dims_text(&dims));
        return Err(EvalErrorKind::RealOverflow { operation });
    }
    let elements = values.into_iter().map(Value::Real).collect();
    Ok(Value::Array(Array::from_parts(dims, elements)))
}

/// `outerProduct(x, y)`: the matrix `x[i] * y[j]`.
fn outer_product([x, y]: [Value; 2]) -> KindResult<Value> {
    let x = reals(&vector_argument("outerProduct", x, None)?);
    let y = reals(&vector_argument("outerProduct", y, None)?);
    check_size(&[x.len(), y.len()])?;
    let values = x
        .iter()
        .flat_map(|a| y.iter().map(move |b| a * b))
        .collect();
    real_array(vec![x.len(), y.len()], values)
}

/// `cross(x, y)` of 3-vectors.
fn cross([x, y]: [Value; 2]) -> KindResult<Value> {
    let x = reals(&vector_argument("cross", x, Some(3))?);
    let y = reals(&vector_argument("cross", y, Some(3))?);
    let values = vec![
        x[1] * y[2] - x[2] * y[1],
        x[2] * y[0] - x[0] * y[2],
        x[0] * y[1] - x[1] * y[0],
    ];
    real_array(vec![3], values)
}

/// `skew(x)`: the matrix with `skew(x) * y = cross(x, y)`.
fn skew([x]: [Value; 1]) -> KindResult<Value> {
    let x = reals(&vector_argument("skew", x, Some(3))?);
    let values = vec![0.0, -x[2], x[1], x[2], 0.0, -x[0], -x[1], x[0], 0.0];
    real_array(vec![3, 3], values)
}

/// `scalar(A)`: the one element of an array whose sizes are all 1.
fn scalar([a]: [Value; 1]) -> KindResult<Value> {
    match a {
        Value::Array(a) if a.dims().iter().all(|d| *d == 1) => {
            Ok(a.into_elements().pop().unwrap_or(Value::Integer(0)))
        }
        Value::Array(a) => Err(wrong_type(
            "the argument of `scalar`",
            "an array with all sizes 1",
            Value::Array(a).type_text(),
        )),
        other => Ok(other),
    }
}

/// `vector(A)`: all elements as a vector, if at most one size exceeds 1.
fn vector([a]: [Value; 1]) -> KindResult<Value> {
    match a {
        Value::Array(a) if a.dims().iter().filter(|d| **d > 1).count() <= 1 => {
            let n = a.len();
            Ok(Value::Array(Array::from_parts(vec![n], a.into_elements())))
        }
        Value::Array(a) => Err(wrong_type(
            "the argument of `vector`",
            "an array with at most one size above 1",
            Value::Array(a).type_text(),
        )),
        other => Ok(Value::Array(Array::from_parts(vec![1], vec![other]))),
    }
}

/// `matrix(A)`: a scalar or vector promoted to a matrix; the first two dimensions of an
/// array whose further sizes are 1.
fn matrix([a]: [Value; 1]) -> KindResult<Value> {
    if a.dims().len() <= 2 {
        return Ok(arrays::promote(a, 2));
    }
    match a {
        Value::Array(a) if a.dims()[2..].iter().all(|d| *d == 1) => {
            let dims = a.dims()[..2].to_vec();
            Ok(Value::Array(Array::from_parts(dims, a.into_elements())))
        }
        other => Err(wrong_type(
            "the argument of `matrix`",
            "an array with sizes 1 after the second dimension",
            other.type_text(),
        )),
    }
}
