//! Symbolic differentiation: partial derivatives with respect to a leaf node (a variable,
//! `der(v)`, ...) and the total time derivative used by index reduction. Reads the graph and
//! adds the derivative's nodes to it; never changes existing nodes.
//!
//! Every rule is applied once per node reachable from the root, in id order (operands
//! before users), with the results memoised, so shared subexpressions are differentiated
//! once and deep chains need no recursion.

use rustc_hash::FxHashMap as HashMap;
use std::fmt;

use super::expr_graph::ExprGraph;
use super::node::{Crossing, ExprId, Fn1, Fn2, Node, Relation};
use super::walk::reachable;
use crate::flat::VarId;

/// Why an expression could not be differentiated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DiffError {
    /// A call of a user function, not inlined, whose arguments depend on the
    /// differentiation variable, and none of whose `derivative` annotations applies (its
    /// full name, or `#index` if the graph does not know it).
    UserFunction(String),
    /// `d/dt der(v)` was needed and the caller did not say which variable stands for `der(v)`.
    SecondDerivative(VarId),
}

impl fmt::Display for DiffError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DiffError::UserFunction(name) => write!(
                f,
                "cannot differentiate the call of `{name}`: it is not inlined and no derivative annotation of it applies (spec 12.7.1)"
            ),
            DiffError::SecondDerivative(v) => {
                write!(f, "cannot differentiate der(v{}) with respect to time", v.0)
            }
        }
    }
}

/// What to differentiate by.
enum By<'a> {
    /// A partial derivative: the given leaf node has derivative 1, every other leaf 0.
    Leaf(ExprId),
    /// The total time derivative; the callback gives `d/dt der(v)` if it is known.
    Time(&'a mut dyn FnMut(&mut ExprGraph, VarId) -> Option<ExprId>),
}

/// `∂e/∂v`, the partial derivative with respect to the variable `Var(v)`. `der(v)`, `pre(v)`
/// and `time` are independent of it. A delayed value `delay(x, T)` is treated as independent
/// of the current value of `v` (its derivative is 0) unless `T` is the constant 0.
pub fn diff(g: &mut ExprGraph, e: ExprId, v: VarId) -> Result<ExprId, DiffError> {
    let leaf = g.var(v);
    diff_leaf(g, e, leaf)
}

/// The partial derivative with respect to any leaf node (`Var`, `Der`, `Pre`, `Time`): the
/// leaf `wrt` has derivative 1, every other leaf 0.
pub fn diff_leaf(g: &mut ExprGraph, e: ExprId, wrt: ExprId) -> Result<ExprId, DiffError> {
    derive(g, e, &mut By::Leaf(wrt))
}

/// The total time derivative, `d e/dt`: `d v/dt = der(v)`, `d time/dt = 1`. Fails with
/// [`DiffError::SecondDerivative`] if `e` contains `der(v)`; use [`diff_time_with`] then.
pub fn diff_time(g: &mut ExprGraph, e: ExprId) -> Result<ExprId, DiffError> {
    diff_time_with(g, e, &mut |_, _| None)
}

/// The total time derivative, with `second(g, v)` giving `d/dt der(v)` (for index reduction
/// this is typically `der(w)` for the variable `w` introduced for `der(v)`); `None` makes the
/// differentiation fail with [`DiffError::SecondDerivative`].
pub fn diff_time_with(
    g: &mut ExprGraph,
    e: ExprId,
    second: &mut dyn FnMut(&mut ExprGraph, VarId) -> Option<ExprId>,
) -> Result<ExprId, DiffError> {
    derive(g, e, &mut By::Time(second))
}

fn derive(g: &mut ExprGraph, e: ExprId, by: &mut By) -> Result<ExprId, DiffError> {
    let zero = g.constant(0.0);
    let mut memo: HashMap<ExprId, ExprId> = HashMap::default();
    for id in reachable(g, &[e]) {
        let node = g.node(id).clone();
        let d: Vec<ExprId> = node
            .operands()
            .iter()
            .map(|o| memo.get(o).copied().unwrap_or(zero))
            .collect();
        let out = if node.operands().is_empty() {
            leaf_rule(g, id, &node, by)?
        } else if d.iter().all(|x| g.as_const(*x) == Some(0.0)) {
            // Nothing below depends on the variable: the derivative is 0 for every rule.
            zero
        } else {
            rule(g, id, &node, &d, by)?
        };
        memo.insert(id, out);
    }
    Ok(memo.get(&e).copied().unwrap_or(zero))
}

fn leaf_rule(g: &mut ExprGraph, id: ExprId, node: &Node, by: &mut By) -> Result<ExprId, DiffError> {
    match by {
        By::Leaf(wrt) => Ok(g.constant(if id == *wrt { 1.0 } else { 0.0 })),
        By::Time(second) => match node {
            Node::Var(v) => Ok(g.der(*v)),
            Node::Time => Ok(g.constant(1.0)),
            Node::Der(v) => second(g, *v).ok_or(DiffError::SecondDerivative(*v)),
            // Constants, pre(v) (piecewise constant), initial(), terminal().
            _ => Ok(g.constant(0.0)),
        },
    }
}

/// The derivative of a node with operands, given the operands' derivatives `d` (in the order
/// of [`Node::operands`]), not all zero.
fn rule(
    g: &mut ExprGraph,
    id: ExprId,
    node: &Node,
    d: &[ExprId],
    by: &By,
) -> Result<ExprId, DiffError> {
    Ok(match node {
        Node::Neg(_) => g.neg(d[0]),
        Node::Add(..) => g.add(d[0], d[1]),
        Node::Sub(..) => g.sub(d[0], d[1]),
        Node::Mul(a, b) => {
            let l = g.mul(d[0], *b);
            let r = g.mul(*a, d[1]);
            g.add(l, r)
        }
        // (a/b)' = (a' - (a/b)*b')/b, which reuses the quotient itself.
        Node::Div(_, b) => {
            let t = g.mul(id, d[1]);
            let n = g.sub(d[0], t);
            g.div(n, *b)
        }
        Node::Pow(a, b) => pow_rule(g, id, *a, *b, d[0], d[1]),
        Node::If(c, ..) => g.if_(*c, d[1], d[2]),
        Node::Fn1(f, a) => fn1_rule(g, id, *f, *a, d[0]),
        Node::Fn2(f, a, b) => fn2_rule(g, *f, *a, *b, d[0], d[1]),
        Node::Delay(_, t, tmax) => delay_rule(g, *t, *tmax, d, by),
        Node::Call(f, args) => return super::call_derivative::call_rule(g, *f, args, d),
        // Relations, logic, sample(): piecewise constant.
        _ => g.constant(0.0),
    })
}

/// `(a^b)' = b*a^(b-1)*a' + a^b*log(a)*b'`, each term only when its factor is nonzero, so a
/// constant exponent gives the familiar `b*a^(b-1)*a'` (defined for a ≤ 0).
fn pow_rule(g: &mut ExprGraph, id: ExprId, a: ExprId, b: ExprId, da: ExprId, db: ExprId) -> ExprId {
    let mut out = g.constant(0.0);
    if g.as_const(da) != Some(0.0) {
        let one = g.constant(1.0);
        let bm1 = g.sub(b, one);
        let p = g.pow(a, bm1);
        let t = g.mul(b, p);
        let t = g.mul(t, da);
        out = g.add(out, t);
    }
    if g.as_const(db) != Some(0.0) {
        let l = g.fn1(Fn1::Log, a);
        let t = g.mul(id, l);
        let t = g.mul(t, db);
        out = g.add(out, t);
    }
    out
}

fn fn1_rule(g: &mut ExprGraph, id: ExprId, f: Fn1, x: ExprId, dx: ExprId) -> ExprId {
    let one = g.constant(1.0);
    // The factor f'(x), or for Abs the whole result.
    let factor = match f {
        Fn1::Abs => {
            let zero = g.constant(0.0);
            let c = g.compare(Relation::Ge, Crossing::NoEvent, x, zero);
            let n = g.neg(dx);
            return g.if_(c, dx, n);
        }
        Fn1::Sign | Fn1::Ceil | Fn1::Floor | Fn1::Integer => return g.constant(0.0),
        Fn1::Sqrt => {
            let two = g.constant(2.0);
            let t = g.mul(two, id);
            return g.div(dx, t);
        }
        Fn1::Sin => g.fn1(Fn1::Cos, x),
        Fn1::Cos => {
            let s = g.fn1(Fn1::Sin, x);
            g.neg(s)
        }
        Fn1::Tan => inv_square(g, Fn1::Cos, x),
        Fn1::Asin | Fn1::Acos => {
            let xx = g.mul(x, x);
            let r = g.sub(one, xx);
            let r = g.fn1(Fn1::Sqrt, r);
            let q = g.div(one, r);
            if f == Fn1::Acos { g.neg(q) } else { q }
        }
        Fn1::Atan => {
            let xx = g.mul(x, x);
            let r = g.add(one, xx);
            g.div(one, r)
        }
        Fn1::Sinh => g.fn1(Fn1::Cosh, x),
        Fn1::Cosh => g.fn1(Fn1::Sinh, x),
        Fn1::Tanh => inv_square(g, Fn1::Cosh, x),
        Fn1::Exp => id,
        Fn1::Log => return g.div(dx, x),
        Fn1::Log10 => {
            let l = g.constant(std::f64::consts::LN_10);
            let t = g.mul(x, l);
            return g.div(dx, t);
        }
    };
    g.mul(factor, dx)
}

/// `1 / f(x)^2`.
fn inv_square(g: &mut ExprGraph, f: Fn1, x: ExprId) -> ExprId {
    let one = g.constant(1.0);
    let two = g.constant(2.0);
    let c = g.fn1(f, x);
    let c2 = g.pow(c, two);
    g.div(one, c2)
}

fn fn2_rule(g: &mut ExprGraph, f: Fn2, a: ExprId, b: ExprId, da: ExprId, db: ExprId) -> ExprId {
    match f {
        // atan2(y, x)' = (x*y' - y*x') / (x^2 + y^2)
        Fn2::Atan2 => {
            let l = g.mul(b, da);
            let r = g.mul(a, db);
            let n = g.sub(l, r);
            let aa = g.mul(a, a);
            let bb = g.mul(b, b);
            let s = g.add(aa, bb);
            g.div(n, s)
        }
        Fn2::Min | Fn2::Max => {
            let r = if f == Fn2::Min {
                Relation::Le
            } else {
                Relation::Ge
            };
            let c = g.compare(r, Crossing::NoEvent, a, b);
            g.if_(c, da, db)
        }
        Fn2::Div => g.constant(0.0),
        // mod and rem are sawtooth functions, not piecewise constant: between jumps
        // mod(x, y)' = x' - floor(x/y)*y' and rem(x, y)' = x' - div(x, y)*y'.
        Fn2::Mod | Fn2::Rem => {
            let q = if f == Fn2::Mod {
                let r = g.div(a, b);
                g.fn1(Fn1::Floor, r)
            } else {
                g.fn2(Fn2::Div, a, b)
            };
            let t = g.mul(q, db);
            g.sub(da, t)
        }
    }
}

/// Time derivative: `d/dt x(t - T(t)) = x'(t - T) * (1 - T')`. Partial derivative: the
/// delayed value does not depend on current values (0), except when the delay time is 0
/// and the delay is the identity: a constant 0 gives the input's derivative, a delay time
/// computed at run time gives `if T == 0 then x' else 0` (as the tape's tangent does).
fn delay_rule(g: &mut ExprGraph, t: ExprId, tmax: ExprId, d: &[ExprId], by: &By) -> ExprId {
    match by {
        By::Leaf(_) if g.as_const(t) == Some(0.0) => d[0],
        By::Leaf(_) if g.as_const(t).is_some() || g.as_const(d[0]) == Some(0.0) => g.constant(0.0),
        By::Leaf(_) => {
            let zero = g.constant(0.0);
            let instantaneous = g.compare(
                crate::symbolic::Relation::Eq,
                crate::symbolic::Crossing::NoEvent,
                t,
                zero,
            );
            g.if_(instantaneous, d[0], zero)
        }
        By::Time(_) if g.as_const(d[0]) == Some(0.0) => d[0],
        By::Time(_) => {
            let dx = g.intern(Node::Delay(d[0], t, tmax));
            let one = g.constant(1.0);
            let f = g.sub(one, d[1]);
            g.mul(dx, f)
        }
    }
}
