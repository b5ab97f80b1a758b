//! Built-in array functions inside equations (spec 10.3): `size`, `ndims`, `fill`, `zeros`,
//! `ones`, `identity`, `linspace`, `cat`, `array`, `transpose`, `diagonal`, `cross`, `skew`,
//! `outerProduct`, `symmetric`, `scalar`, `vector`, `matrix`, and ranges `a:b:c`. Sizes and
//! dimension numbers must be known when compiling and are evaluated; the other arguments
//! are expanded arrays, rearranged element by element.
//!
//! Reads the call's AST arguments; produces [`Shaped`] expressions or errors.

use crate::eval::Value;
use crate::flat::{FlatExpr, Literal};
use crate::syntax::ast::{BinaryOp, Expr, FunctionArg, FunctionArgs, Span};

use super::Instantiator;
use super::algebra::{cat, promote, vector};
use super::error::InstErrorKind;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;

/// The array functions this module expands.
pub(crate) const ARRAY_FUNCTIONS: &[&str] = &[
    "fill",
    "zeros",
    "ones",
    "linspace",
    "cat",
    "identity",
    "diagonal",
    "transpose",
    "size",
    "ndims",
    "scalar",
    "vector",
    "matrix",
    "cross",
    "skew",
    "outerProduct",
    "symmetric",
    "array",
];

impl<'a> Instantiator<'a> {
    /// A call of one of [`ARRAY_FUNCTIONS`].
    pub(crate) fn array_function(
        &mut self,
        name: &str,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let exprs = self.plain_arguments(name, args, span)?;
        let sized = matches!(name, "fill" | "zeros" | "ones" | "identity" | "linspace");
        if sized || matches!(name, "cat" | "size") {
            return self.sized_function(name, &exprs, scope, locals, span);
        }
        let mut shaped = Vec::new();
        for e in &exprs {
            shaped.push(self.translate(e, scope, locals)?);
        }
        if name == "array" {
            return self.fit(stack(shaped), "the arguments of `array`", span);
        }
        let result = match (name, shaped.as_slice()) {
            ("ndims", [a]) => Ok(integer_scalar(a.dims.len())),
            ("transpose", [a]) => transpose(a),
            ("diagonal", [a]) => diagonal(a),
            ("cross", [a, b]) => cross(a, b),
            ("skew", [a]) => skew(a),
            ("outerProduct", [a, b]) => {
                let dims = [a.elements.len(), b.elements.len()];
                self.within_size_limit(&dims, "the array built by `outerProduct`", span)?;
                outer_product(a, b)
            }
            ("symmetric", [a]) => symmetric(a),
            ("scalar", [a]) => scalar(a),
            ("vector", [a]) => to_vector(a),
            ("matrix", [a]) => to_matrix(a),
            _ => return self.argument_count(name, exprs.len(), span),
        };
        self.fit(result, &format!("the argument of `{name}`"), span)
    }

    /// Functions with sizes or dimension numbers among their arguments.
    fn sized_function(
        &mut self,
        name: &str,
        exprs: &[&'a Expr],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let what = format!("a size in `{name}`");
        let limited = format!("the array built by `{name}`");
        let size = |inst: &mut Self, e: &Expr| -> Option<usize> {
            let n = inst.structural_integer(e, scope, locals, &what)?;
            if n < 0 {
                let reason = format!("it is {n}");
                let kind = InstErrorKind::NotStructural {
                    what: what.clone(),
                    reason,
                };
                inst.error(kind, e.span);
                return None;
            }
            Some(n as usize)
        };
        match (name, exprs) {
            ("fill", [value, sizes @ ..]) if !sizes.is_empty() => {
                let value = self.translate_scalar(value, scope, locals)?;
                let dims: Vec<usize> =
                    sizes.iter().map(|e| size(self, e)).collect::<Option<_>>()?;
                self.within_size_limit(&dims, &limited, span)?;
                Some(filled(value, dims))
            }
            ("zeros" | "ones", sizes) if !sizes.is_empty() => {
                let dims: Vec<usize> =
                    sizes.iter().map(|e| size(self, e)).collect::<Option<_>>()?;
                self.within_size_limit(&dims, &limited, span)?;
                let one = i64::from(name == "ones");
                Some(filled(FlatExpr::Literal(Literal::Integer(one)), dims))
            }
            ("identity", [n]) => {
                let n = size(self, n)?;
                self.within_size_limit(&[n, n], &limited, span)?;
                Some(identity(n))
            }
            ("linspace", [x1, x2, n]) => {
                let x1 = self.translate_scalar(x1, scope, locals)?;
                let x2 = self.translate_scalar(x2, scope, locals)?;
                let n = size(self, n)?;
                self.within_size_limit(&[n], &limited, span)?;
                Some(linspace(x1, x2, n))
            }
            ("cat", [k, parts @ ..]) if !parts.is_empty() => {
                let k = size(self, k)?;
                let mut shaped = Vec::new();
                for p in parts {
                    shaped.push(self.translate(p, scope, locals)?);
                }
                let result = cat(k.max(1) - 1, shaped).and_then(|s| {
                    if k == 0 {
                        Err(("dimension 0".into(), "a dimension from 1".into()))
                    } else {
                        Ok(s)
                    }
                });
                self.fit(result, "the arguments of `cat`", span)
            }
            ("size", [a]) => {
                let a = self.translate(a, scope, locals)?;
                Some(vector(a.dims.iter().map(|&d| integer(d)).collect()))
            }
            ("size", [a, k]) => {
                let a = self.translate(a, scope, locals)?;
                let k = size(self, k)?;
                match a.dims.get(k.wrapping_sub(1)) {
                    Some(&d) => Some(integer_scalar(d)),
                    None => {
                        let result = Err((a.shape_text(), format!("a dimension {k}")));
                        self.fit(result, "the arguments of `size`", span)
                    }
                }
            }
            _ => self.argument_count(name, exprs.len(), span),
        }
    }

    /// The positional arguments; named ones and partial application are not taken here.
    fn plain_arguments(
        &mut self,
        name: &str,
        args: &'a FunctionArgs,
        span: Span,
    ) -> Option<Vec<&'a Expr>> {
        if !args.named.is_empty() {
            self.unsupported(&format!("named arguments of `{name}`"), span);
            return None;
        }
        let mut out = Vec::new();
        for a in &args.positional {
            match a {
                FunctionArg::Expr(e) => out.push(e),
                FunctionArg::Partial { span, .. } => {
                    self.unsupported("function partial application", *span);
                    return None;
                }
            }
        }
        Some(out)
    }

    fn argument_count(&mut self, name: &str, given: usize, span: Span) -> Option<Shaped> {
        let kind = InstErrorKind::ShapeMismatch {
            what: format!("the arguments of `{name}`"),
            left: format!("{given} argument(s)"),
            right: "the function's inputs (spec 10.3)".into(),
        };
        self.error(kind, span);
        None
    }

    /// A range `a:b` or `a:s:b`, evaluated when compiling.
    pub(crate) fn range(&mut self, e: &'a Expr, scope: Scope, locals: &Locals) -> Option<Shaped> {
        self.range_within_limit(e, scope, locals)?;
        let value = self.structural(e, scope, locals, "a range")?;
        let Value::Array(array) = value else {
            return None;
        };
        // Integers, Reals or enumeration literals (`E.a:E.c`, spec 3.7.3).
        let elements = (array.elements().iter())
            .map(super::flat_variables::literal)
            .collect::<Option<Vec<_>>>()?;
        Some(vector(elements))
    }
}

fn integer(n: usize) -> FlatExpr {
    FlatExpr::Literal(Literal::Integer(n as i64))
}

fn integer_scalar(n: usize) -> Shaped {
    Shaped::scalar(integer(n))
}

fn filled(value: FlatExpr, dims: Vec<usize>) -> Shaped {
    let n = dims.iter().product();
    Shaped {
        dims,
        elements: vec![value; n],
    }
}

fn identity(n: usize) -> Shaped {
    let elements = (0..n * n)
        .map(|k| integer(usize::from(k / n == k % n)))
        .collect();
    Shaped {
        dims: vec![n, n],
        elements,
    }
}

/// `x1 + (x2 - x1) * (i - 1) / (n - 1)` for `i` in `1..=n`, the ends exact.
fn linspace(x1: FlatExpr, x2: FlatExpr, n: usize) -> Shaped {
    let elements = (0..n)
        .map(|i| match i {
            0 => x1.clone(),
            _ if i + 1 == n => x2.clone(),
            _ => {
                let step = FlatExpr::binary(BinaryOp::Sub, x2.clone(), x1.clone());
                let fraction = FlatExpr::real(i as f64 / (n - 1) as f64);
                let offset = FlatExpr::binary(BinaryOp::Mul, step, fraction);
                FlatExpr::binary(BinaryOp::Add, x1.clone(), offset)
            }
        })
        .collect();
    vector(elements)
}

/// `array(a, b, ...)`: arrays of equal shape stacked along a new first dimension.
fn stack(parts: Vec<Shaped>) -> Result<Shaped, (String, String)> {
    let Some(first) = parts.first() else {
        return Err(("no arguments".into(), "at least one".into()));
    };
    let inner = first.dims.clone();
    if let Some(bad) = parts.iter().find(|p| p.dims != inner) {
        return Err((first.shape_text(), bad.shape_text()));
    }
    let dims = [vec![parts.len()], inner].concat();
    Ok(Shaped {
        dims,
        elements: parts.into_iter().flat_map(|p| p.elements).collect(),
    })
}

type Result<T, E = (String, String)> = std::result::Result<T, E>;

fn expected(a: &Shaped, wanted: &str) -> Result<Shaped> {
    Err((a.shape_text(), wanted.into()))
}

fn transpose(a: &Shaped) -> Result<Shaped> {
    let [n, m, rest @ ..] = a.dims.as_slice() else {
        return expected(a, "an array of at least two dimensions");
    };
    let chunk: usize = rest.iter().product();
    let mut elements = Vec::with_capacity(a.elements.len());
    for j in 0..*m {
        for i in 0..*n {
            let at = (i * m + j) * chunk;
            elements.extend_from_slice(&a.elements[at..at + chunk]);
        }
    }
    let dims = [vec![*m, *n], rest.to_vec()].concat();
    Ok(Shaped { dims, elements })
}

fn diagonal(a: &Shaped) -> Result<Shaped> {
    let [n] = a.dims.as_slice() else {
        return expected(a, "a vector");
    };
    let n = *n;
    let elements = (0..n * n)
        .map(|k| {
            if k / n == k % n {
                a.elements[k / n].clone()
            } else {
                integer(0)
            }
        })
        .collect();
    Ok(Shaped {
        dims: vec![n, n],
        elements,
    })
}

fn three(a: &Shaped) -> Result<[FlatExpr; 3]> {
    match a.elements.as_slice() {
        [x, y, z] if a.dims == [3] => Ok([x.clone(), y.clone(), z.clone()]),
        _ => Err((a.shape_text(), "a vector of 3 elements".into())),
    }
}

fn minus_product(a: &FlatExpr, b: &FlatExpr, c: &FlatExpr, d: &FlatExpr) -> FlatExpr {
    let mul = |x: &FlatExpr, y: &FlatExpr| FlatExpr::binary(BinaryOp::Mul, x.clone(), y.clone());
    FlatExpr::binary(BinaryOp::Sub, mul(a, b), mul(c, d))
}

fn cross(a: &Shaped, b: &Shaped) -> Result<Shaped> {
    let [x1, y1, z1] = three(a)?;
    let [x2, y2, z2] = three(b)?;
    Ok(vector(vec![
        minus_product(&y1, &z2, &z1, &y2),
        minus_product(&z1, &x2, &x1, &z2),
        minus_product(&x1, &y2, &y1, &x2),
    ]))
}

fn skew(a: &Shaped) -> Result<Shaped> {
    let [x, y, z] = three(a)?;
    let neg =
        |e: &FlatExpr| FlatExpr::Unary(crate::syntax::ast::UnaryOp::Minus, Box::new(e.clone()));
    let zero = integer(0);
    let elements = vec![
        zero.clone(),
        neg(&z),
        y.clone(),
        z,
        zero.clone(),
        neg(&x),
        neg(&y),
        x,
        zero,
    ];
    Ok(Shaped {
        dims: vec![3, 3],
        elements,
    })
}

fn outer_product(a: &Shaped, b: &Shaped) -> Result<Shaped> {
    let ([n], [m]) = (a.dims.as_slice(), b.dims.as_slice()) else {
        return Err((
            a.shape_text(),
            format!("two vectors, with {}", b.shape_text()),
        ));
    };
    let mut elements = Vec::with_capacity(n * m);
    for x in &a.elements {
        for y in &b.elements {
            elements.push(FlatExpr::binary(BinaryOp::Mul, x.clone(), y.clone()));
        }
    }
    Ok(Shaped {
        dims: vec![*n, *m],
        elements,
    })
}

/// The upper triangle mirrored below the diagonal.
fn symmetric(a: &Shaped) -> Result<Shaped> {
    let [n, m] = a.dims.as_slice() else {
        return expected(a, "a square matrix");
    };
    if n != m {
        return expected(a, "a square matrix");
    }
    let n = *n;
    let elements = (0..n * n)
        .map(|k| {
            let (i, j) = (k / n, k % n);
            a.elements[i.min(j) * n + i.max(j)].clone()
        })
        .collect();
    Ok(Shaped {
        dims: vec![n, n],
        elements,
    })
}

fn scalar(a: &Shaped) -> Result<Shaped> {
    if a.dims.iter().all(|&d| d == 1) {
        Ok(Shaped::scalar(a.elements[0].clone()))
    } else {
        expected(a, "an array whose sizes are all 1")
    }
}

fn to_vector(a: &Shaped) -> Result<Shaped> {
    if a.dims.iter().filter(|&&d| d > 1).count() > 1 {
        return expected(a, "an array with at most one size above 1");
    }
    Ok(vector(a.elements.clone()))
}

fn to_matrix(a: &Shaped) -> Result<Shaped> {
    if a.dims.iter().skip(2).any(|&d| d != 1) {
        return expected(a, "an array whose sizes after the second are 1");
    }
    let mut m = promote(a.clone(), 2);
    m.dims.truncate(2);
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flat::VarId;

    fn vars(dims: Vec<usize>) -> Shaped {
        let n: usize = dims.iter().product();
        Shaped {
            dims,
            elements: (0..n as u32).map(|k| FlatExpr::Var(VarId(k))).collect(),
        }
    }

    fn ids(s: &Shaped) -> Vec<i64> {
        s.elements
            .iter()
            .map(|e| match e {
                FlatExpr::Var(v) => i64::from(v.0),
                FlatExpr::Literal(Literal::Integer(i)) => -1 - i,
                _ => -100,
            })
            .collect()
    }

    #[test]
    fn transpose_and_symmetric_rearrange_elements() {
        let t = transpose(&vars(vec![2, 3])).unwrap();
        assert_eq!(t.dims, vec![3, 2]);
        assert_eq!(ids(&t), [0, 3, 1, 4, 2, 5]);
        let s = symmetric(&vars(vec![2, 2])).unwrap();
        assert_eq!(ids(&s), [0, 1, 1, 3]);
        assert!(transpose(&vars(vec![3])).is_err());
    }

    #[test]
    fn identity_diagonal_and_reshaping() {
        assert_eq!(ids(&identity(2)), [-2, -1, -1, -2]);
        assert_eq!(ids(&diagonal(&vars(vec![2])).unwrap()), [0, -1, -1, 1]);
        assert_eq!(to_matrix(&vars(vec![3])).unwrap().dims, vec![3, 1]);
        assert_eq!(to_vector(&vars(vec![1, 3])).unwrap().dims, vec![3]);
        assert!(to_vector(&vars(vec![2, 2])).is_err());
        assert!(scalar(&vars(vec![1, 1])).unwrap().dims.is_empty());
        assert!(scalar(&vars(vec![2])).is_err());
        assert_eq!(
            stack(vec![vars(vec![2]), vars(vec![2])]).unwrap().dims,
            vec![2, 2]
        );
    }

    #[test]
    fn cross_needs_three_elements() {
        assert_eq!(cross(&vars(vec![3]), &vars(vec![3])).unwrap().dims, vec![3]);
        let error = cross(&vars(vec![2]), &vars(vec![3])).unwrap_err();
        assert_eq!(error.0, "an array [2]");
        assert_eq!(skew(&vars(vec![3])).unwrap().dims, vec![3, 3]);
        assert_eq!(
            outer_product(&vars(vec![2]), &vars(vec![3])).unwrap().dims,
            vec![2, 3]
        );
    }
}
