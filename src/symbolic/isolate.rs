//! Solving a residual `r = 0` for an unknown that appears linearly in it. Reads the graph
//! and adds the nodes of the solution (and of the derivative used to find it).
//!
//! `r` is affine in the unknown `u` exactly when `r = a*u + b` with `a`, `b` free of `u`.
//! We take `a = ∂r/∂u` and `b = r[u := 0]`; the decomposition is exact if `a` is free of `u`
//! and `u` never occurs under a node whose derivative rule is "0 almost everywhere" (a
//! relation, `floor`, `sign`, ...) or that hides it (delay, user function), because there the
//! derivative says nothing about how the value changes.

use super::diff::diff_leaf;
use super::expr_graph::ExprGraph;
use super::node::{ExprId, Fn1, Fn2, Node};
use super::walk::{contains, reachable, substitute};
use crate::flat::VarId;

/// The result of [`solve_for`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solvability {
    /// `r = coefficient*u + b`, so `u = value = -b/coefficient`. The caller decides whether the
    /// coefficient may vanish (a constant 0 cannot occur; an expression like `x` may be 0).
    Linear { value: ExprId, coefficient: ExprId },
    /// The unknown occurs, but not linearly (or not provably so).
    Nonlinear,
    /// The unknown does not occur.
    Absent,
}

/// Solves `residual = 0` for the variable `Var(v)`.
pub fn solve_for(g: &mut ExprGraph, residual: ExprId, v: VarId) -> Solvability {
    let u = g.var(v);
    solve_for_node(g, residual, u)
}

/// Solves `residual = 0` for a leaf node `unknown` (`Var(v)`, `Der(v)`, `Pre(v)`, `Time`).
pub fn solve_for_node(g: &mut ExprGraph, residual: ExprId, unknown: ExprId) -> Solvability {
    if !contains(g, residual, unknown) {
        return Solvability::Absent;
    }
    if hidden_or_piecewise(g, residual, unknown) {
        // `y = f(u)` with `inverse(u = f_inv(y))` (spec 12.8): `u = f_inv(y)`.
        return match super::inverse::solve(g, residual, unknown) {
            Some(value) => Solvability::Linear {
                value,
                coefficient: g.constant(1.0),
            },
            None => Solvability::Nonlinear,
        };
    }
    let Ok(a) = diff_leaf(g, residual, unknown) else {
        return Solvability::Nonlinear;
    };
    if contains(g, a, unknown) || g.as_const(a) == Some(0.0) {
        return Solvability::Nonlinear;
    }
    let zero = g.constant(0.0);
    let b = substitute(g, residual, unknown, zero);
    let nb = g.neg(b);
    let value = g.div(nb, a);
    Solvability::Linear {
        value,
        coefficient: a,
    }
}

/// Whether `unknown` occurs below a node whose derivative does not describe its value. One
/// forward pass computes "contains the unknown" for every reachable node.
fn hidden_or_piecewise(g: &ExprGraph, e: ExprId, unknown: ExprId) -> bool {
    let order = reachable(g, &[e]);
    let mut has = vec![false; order.len()];
    for (i, &id) in order.iter().enumerate() {
        let node = g.node(id);
        let ops = node.operands();
        let any = ops
            .iter()
            .any(|o| order.binary_search(o).is_ok_and(|j| has[j]));
        let hides = match node {
            Node::Compare(..) | Node::Sample(..) | Node::Delay(..) | Node::Call(..) => true,
            Node::Fn1(f, _) => matches!(f, Fn1::Sign | Fn1::Ceil | Fn1::Floor | Fn1::Integer),
            Node::Fn2(f, _, _) => matches!(f, Fn2::Div | Fn2::Mod | Fn2::Rem),
            _ => false,
        };
        if any && hides {
            return true;
        }
        has[i] = id == unknown || any;
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::print::to_text;

    fn name(v: VarId) -> String {
        [
            "m", "v", "A", "p", "k", "x", "q", "C", "dp", "a", "b", "y", "z",
        ][v.0 as usize]
            .to_string()
    }

    fn solved(g: &mut ExprGraph, r: ExprId, u: ExprId) -> (String, String) {
        match solve_for_node(g, r, u) {
            Solvability::Linear { value, coefficient } => {
                (to_text(g, value, &name), to_text(g, coefficient, &name))
            }
            other => panic!("not linear: {other:?}"),
        }
    }

    #[test]
    fn mass_spring_for_der_v() {
        let mut g = ExprGraph::new();
        let [m, v, a, p, k, x] = [0, 1, 2, 3, 4, 5].map(|i| g.var(VarId(i)));
        let dv = g.der(VarId(1));
        let _ = v;
        // m*der(v) - (A*p - k*x)
        let lhs = g.mul(m, dv);
        let ap = g.mul(a, p);
        let kx = g.mul(k, x);
        let rhs = g.sub(ap, kx);
        let r = g.sub(lhs, rhs);
        let (value, coef) = solved(&mut g, r, dv);
        assert_eq!(value, "(A*p - k*x)/m");
        assert_eq!(coef, "m");
        assert_eq!(solve_for(&mut g, r, VarId(1)), Solvability::Absent);
    }

    #[test]
    fn orifice_is_nonlinear_in_dp_linear_in_q() {
        let mut g = ExprGraph::new();
        let [q, c, dp] = [6, 7, 8].map(|i| g.var(VarId(i)));
        let s = g.fn1(Fn1::Sqrt, dp);
        let cs = g.mul(c, s);
        let r = g.sub(q, cs);
        assert_eq!(solve_for(&mut g, r, VarId(8)), Solvability::Nonlinear);
        let (value, coef) = solved(&mut g, r, q);
        assert_eq!(value, "C*sqrt(dp)");
        assert_eq!(coef, "1");
    }

    #[test]
    fn difference_for_either_side() {
        let mut g = ExprGraph::new();
        let [a, b] = [9, 10].map(|i| g.var(VarId(i)));
        let r = g.sub(a, b);
        assert_eq!(solved(&mut g, r, a), ("b".into(), "1".into()));
        assert_eq!(solved(&mut g, r, b), ("a".into(), "-1".into()));
    }

    #[test]
    fn product_for_factor() {
        let mut g = ExprGraph::new();
        let [x, y, z] = [5, 11, 12].map(|i| g.var(VarId(i)));
        let xy = g.mul(x, y);
        let r = g.sub(xy, z);
        assert_eq!(solved(&mut g, r, y), ("z/x".into(), "x".into()));
        // x*x = z is not linear in x.
        let xx = g.mul(x, x);
        let r2 = g.sub(xx, z);
        assert_eq!(solve_for_node(&mut g, r2, x), Solvability::Nonlinear);
    }

    #[test]
    fn relations_and_delays_hide_the_unknown() {
        let mut g = ExprGraph::new();
        let [x, y] = [5, 11].map(|i| g.var(VarId(i)));
        let zero = g.constant(0.0);
        let c = g.compare(
            super::super::Relation::Gt,
            super::super::Crossing::Event,
            x,
            zero,
        );
        let r = g.sub(c, y);
        assert_eq!(solve_for_node(&mut g, r, x), Solvability::Nonlinear);
        let d = g.intern(Node::Delay(x, zero, zero));
        let r = g.sub(d, y);
        assert_eq!(solve_for_node(&mut g, r, x), Solvability::Nonlinear);
    }
}
