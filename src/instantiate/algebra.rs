//! Vector and matrix algebra on expanded arrays (spec 10.4, 10.6): the matrix constructor
//! `[a, b; c, d]` (concatenation after promotion to two dimensions), `cat`, and the products
//! `*` of vectors and matrices, each reduced to sums of scalar products.
//!
//! Reads [`Shaped`] expressions (arrays already expanded element by element); produces new
//! ones, or a shape error that gives both sizes.

use crate::flat::FlatExpr;
use crate::syntax::ast::{BinaryOp, Expr, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;

/// Why two shapes do not fit: the two descriptions for the error.
pub(crate) type Misfit = (String, String);

impl<'a> Instantiator<'a> {
    /// `[a, b; c, d]`: each row concatenated along the second dimension, the rows along the
    /// first; every element promoted to at least two dimensions.
    pub(crate) fn matrix(
        &mut self,
        rows: &'a [Vec<Expr>],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let mut joined = Vec::new();
        for row in rows {
            let mut parts = Vec::new();
            for item in row {
                parts.push(promote(self.translate(item, scope, locals)?, 2));
            }
            joined.push(self.fit(cat(1, parts), "the elements of a matrix row", span)?);
        }
        self.fit(cat(0, joined), "the rows of the matrix", span)
    }

    /// `l * r` where neither is a scalar: a scalar product, matrix-vector, vector-matrix or
    /// matrix-matrix product.
    pub(crate) fn product(&mut self, l: Shaped, r: Shaped, span: Span) -> Option<Shaped> {
        // A matrix-matrix product writes n * p sums of m terms each.
        if let ([n, m], [_, p]) = (l.dims.as_slice(), r.dims.as_slice()) {
            self.within_size_limit(&[*n, *m, *p], "this matrix product", span)?;
        }
        self.fit(multiply(l, r), "the operands of `*`", span)
    }

    /// `A ^ k` for a square matrix and a literal non-negative Integer `k`: `k` products
    /// (the identity for `k = 0`).
    pub(crate) fn matrix_power(&mut self, a: Shaped, k: &FlatExpr, span: Span) -> Option<Shaped> {
        let FlatExpr::Literal(crate::flat::Literal::Integer(k)) = *k else {
            self.unsupported(
                "a matrix power `A ^ k` with `k` other than an Integer literal",
                span,
            );
            return None;
        };
        if a.dims[0] != a.dims[1] || k < 0 {
            let kind = InstErrorKind::ShapeMismatch {
                what: "the operands of `^`".into(),
                left: a.shape_text(),
                right: format!("a square matrix to a power from 0, here {k}"),
            };
            self.error(kind, span);
            return None;
        }
        let n = a.dims[0];
        let one =
            |i: usize| FlatExpr::Literal(crate::flat::Literal::Integer(i64::from(i / n == i % n)));
        let mut result = Shaped {
            dims: vec![n, n],
            elements: (0..n * n).map(one).collect(),
        };
        for step in 0..k {
            result = if step == 0 {
                a.clone()
            } else {
                self.product(result, a.clone(), span)?
            };
        }
        Some(result)
    }

    /// The value of a result that may not fit, recording the error.
    pub(crate) fn fit(
        &mut self,
        result: Result<Shaped, Misfit>,
        what: &str,
        span: Span,
    ) -> Option<Shaped> {
        match result {
            Ok(s) => Some(s),
            Err((left, right)) => {
                let kind = InstErrorKind::ShapeMismatch {
                    what: what.into(),
                    left,
                    right,
                };
                self.error(kind, span);
                None
            }
        }
    }
}

/// `s` with trailing dimensions of size one up to `n` dimensions (spec 10.3.2 `promote`).
pub(crate) fn promote(mut s: Shaped, n: usize) -> Shaped {
    while s.dims.len() < n {
        s.dims.push(1);
    }
    s
}

/// Concatenation along dimension `k` (0-based): equal numbers of dimensions, equal sizes
/// except in dimension `k`.
pub(crate) fn cat(k: usize, parts: Vec<Shaped>) -> Result<Shaped, Misfit> {
    let Some(first) = parts.first() else {
        return Err(("no elements".into(), "at least one".into()));
    };
    let dims = first.dims.clone();
    if k >= dims.len() {
        return Err((first.shape_text(), format!("a dimension {}", k + 1)));
    }
    let fits = |p: &Shaped| {
        p.dims.len() == dims.len()
            && p.dims
                .iter()
                .zip(&dims)
                .enumerate()
                .all(|(d, (a, b))| d == k || a == b)
    };
    if let Some(bad) = parts.iter().find(|p| !fits(p)) {
        return Err((first.shape_text(), bad.shape_text()));
    }
    let outer: usize = dims[..k].iter().product();
    let mut out_dims = dims.clone();
    out_dims[k] = parts.iter().map(|p| p.dims[k]).sum();
    let mut elements = Vec::new();
    for o in 0..outer {
        for p in &parts {
            let chunk: usize = p.dims[k..].iter().product();
            elements.extend_from_slice(&p.elements[o * chunk..(o + 1) * chunk]);
        }
    }
    Ok(Shaped {
        dims: out_dims,
        elements,
    })
}

/// The products of spec 10.6.4 (Table 10.12) for two non-scalar operands.
pub(crate) fn multiply(l: Shaped, r: Shaped) -> Result<Shaped, Misfit> {
    let misfit = |l: &Shaped, r: &Shaped| Err((l.shape_text(), r.shape_text()));
    match (l.dims.as_slice(), r.dims.as_slice()) {
        ([n], [m]) if n == m => Ok(Shaped::scalar(dot(&l.elements, &r.elements))),
        ([n, m], [k]) if m == k => {
            let rows = (0..*n)
                .map(|i| dot(&l.elements[i * m..(i + 1) * m], &r.elements))
                .collect();
            Ok(vector(rows))
        }
        ([k], [m, n]) if k == m => {
            let columns = (0..*n)
                .map(|j| {
                    let column: Vec<FlatExpr> =
                        (0..*m).map(|i| r.elements[i * n + j].clone()).collect();
                    dot(&l.elements, &column)
                })
                .collect();
            Ok(vector(columns))
        }
        ([n, m], [k, p]) if m == k => {
            let mut elements = Vec::with_capacity(n * p);
            for i in 0..*n {
                for j in 0..*p {
                    let column: Vec<FlatExpr> =
                        (0..*m).map(|q| r.elements[q * p + j].clone()).collect();
                    elements.push(dot(&l.elements[i * m..(i + 1) * m], &column));
                }
            }
            Ok(Shaped {
                dims: vec![*n, *p],
                elements,
            })
        }
        _ => misfit(&l, &r),
    }
}

/// `a[1]*b[1] + a[2]*b[2] + ...`; zero for empty vectors.
pub(crate) fn dot(a: &[FlatExpr], b: &[FlatExpr]) -> FlatExpr {
    a.iter()
        .zip(b)
        .map(|(x, y)| FlatExpr::binary(BinaryOp::Mul, x.clone(), y.clone()))
        .reduce(|s, t| FlatExpr::binary(BinaryOp::Add, s, t))
        .unwrap_or(FlatExpr::real(0.0))
}

pub(crate) fn vector(elements: Vec<FlatExpr>) -> Shaped {
    Shaped {
        dims: vec![elements.len()],
        elements,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flat::VarId;

    fn vars(dims: Vec<usize>, first: u32) -> Shaped {
        let n: usize = dims.iter().product();
        Shaped {
            dims,
            elements: (0..n as u32)
                .map(|k| FlatExpr::Var(VarId(first + k)))
                .collect(),
        }
    }

    fn show(e: &FlatExpr) -> String {
        match e {
            FlatExpr::Var(v) => format!("v{}", v.0),
            FlatExpr::Binary(op, a, b) => format!("{} {} {}", show(a), op.symbol(), show(b)),
            other => format!("{other:?}"),
        }
    }

    fn text(s: &Shaped) -> Vec<String> {
        s.elements.iter().map(show).collect()
    }

    #[test]
    fn matrix_times_vector_and_vector_times_matrix() {
        let a = vars(vec![2, 3], 0);
        let x = vars(vec![3], 10);
        let y = multiply(a.clone(), x).unwrap();
        assert_eq!(y.dims, vec![2]);
        assert_eq!(text(&y)[1], "v3 * v10 + v4 * v11 + v5 * v12");
        let z = multiply(vars(vec![2], 20), a).unwrap();
        assert_eq!(z.dims, vec![3]);
        assert_eq!(text(&z)[2], "v20 * v2 + v21 * v5");
    }

    #[test]
    fn matrix_product_and_misfit() {
        let c = multiply(vars(vec![2, 3], 0), vars(vec![3, 2], 10)).unwrap();
        assert_eq!(c.dims, vec![2, 2]);
        assert_eq!(text(&c)[1], "v0 * v11 + v1 * v13 + v2 * v15");
        let bad = multiply(vars(vec![2, 3], 0), vars(vec![2], 10)).unwrap_err();
        assert_eq!(bad, ("an array [2, 3]".into(), "an array [2]".into()));
    }

    #[test]
    fn concatenation_along_each_dimension() {
        let a = vars(vec![2, 1], 0);
        let b = vars(vec![2, 2], 10);
        let side = cat(1, vec![a.clone(), b]).unwrap();
        assert_eq!(side.dims, vec![2, 3]);
        assert_eq!(text(&side), ["v0", "v10", "v11", "v1", "v12", "v13"]);
        let below = cat(0, vec![a.clone(), a]).unwrap();
        assert_eq!(below.dims, vec![4, 1]);
        assert!(cat(0, vec![vars(vec![2, 1], 0), vars(vec![2, 2], 0)]).is_err());
    }
}
