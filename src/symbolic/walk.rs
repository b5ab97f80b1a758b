//! Traversal helpers shared by differentiation, solving, printing and the tape compiler:
//! the nodes reachable from some roots in id (topological) order, substitution, and an
//! iterative reference evaluator. Rebuilding a node with new operands is the one
//! [`ExprGraph::rebuild`] (in `rebuild.rs`, with `rewrite`). Reads the graph; `substitute`
//! may add nodes to it.

use rustc_hash::{FxHashMap, FxHashSet};

use super::expr_graph::{ExprGraph, apply_fn1, apply_fn2, relation_holds};
use super::node::{ExprId, Node};

/// Every node reachable from `roots`, ascending by id. Operands have smaller ids than their
/// users, so the result is a topological order. Uses an explicit stack (deep chains are
/// fine) and a set sized by the reachable part, not by the whole graph, so calling it once
/// per equation on a large graph stays cheap.
pub fn reachable(g: &ExprGraph, roots: &[ExprId]) -> Vec<ExprId> {
    let mut seen: FxHashSet<ExprId> = FxHashSet::default();
    let mut stack: Vec<ExprId> = roots.to_vec();
    let mut out = Vec::new();
    while let Some(id) = stack.pop() {
        if (id.0 as usize) >= g.len() || !seen.insert(id) {
            continue;
        }
        out.push(id);
        stack.extend(g.node(id).operands());
    }
    // Sorting makes the order independent of the set's iteration (which is never used).
    out.sort_unstable();
    out
}

/// The nodes the values of `roots` depend on, ascending: [`reachable`], except that a
/// user-function call leads only to the arguments its function can read
/// ([`ExprGraph::call_reads`]). The structural analysis' incidences.
pub fn reachable_read(g: &ExprGraph, roots: &[ExprId]) -> Vec<ExprId> {
    let mut seen: FxHashSet<ExprId> = FxHashSet::default();
    let mut stack: Vec<ExprId> = roots.to_vec();
    let mut out = Vec::new();
    while let Some(id) = stack.pop() {
        if (id.0 as usize) >= g.len() || !seen.insert(id) {
            continue;
        }
        out.push(id);
        match g.node(id) {
            Node::Call(f, args) => stack.extend(g.call_reads(*f, args)),
            node => stack.extend(node.operands()),
        }
    }
    out.sort_unstable();
    out
}

/// `e` with every occurrence of the node `target` replaced by `with`, simplified on the way
/// (so substituting `x := 0` into `a*x + b` gives `b`). Iterative, in id order.
pub fn substitute(g: &mut ExprGraph, e: ExprId, target: ExprId, with: ExprId) -> ExprId {
    let order = reachable(g, &[e]);
    let mut map: FxHashMap<ExprId, ExprId> = FxHashMap::default();
    for id in order {
        let new = if id == target {
            with
        } else {
            let node = g.node(id).clone();
            let ops: Vec<ExprId> = node
                .operands()
                .iter()
                .map(|o| map.get(o).copied().unwrap_or(*o))
                .collect();
            g.rebuild(&node, &ops)
        };
        map.insert(id, new);
    }
    map.get(&e).copied().unwrap_or(e)
}

/// Whether the node `target` occurs in `e`.
pub fn contains(g: &ExprGraph, e: ExprId, target: ExprId) -> bool {
    target <= e && reachable(g, &[e]).binary_search(&target).is_ok()
}

/// A straightforward evaluator, used as the reference the tape is tested against and for
/// evaluating parameter expressions. `leaf` gives the value of `Var`, `Param`, `Der`, `Pre`, `Time`,
/// `Initial`, `Terminal` and `Sample` nodes; `call` evaluates user functions. Relations are
/// evaluated literally (no event hysteresis) and `delay(e, T, Tmax)` evaluates to the current
/// value of `e`, i.e. as if the delay time were zero — the reference has no history.
pub fn eval_reference(
    g: &ExprGraph,
    e: ExprId,
    leaf: &dyn Fn(&Node) -> f64,
    call: &dyn Fn(u32, &[f64]) -> f64,
) -> f64 {
    let order = reachable(g, &[e]);
    let mut vals: Vec<f64> = Vec::with_capacity(order.len());
    let pos = |id: ExprId| order.binary_search(&id).unwrap_or(0);
    for &id in &order {
        let v = |o: ExprId| vals[pos(o)];
        let b = |x: bool| if x { 1.0 } else { 0.0 };
        let value = match g.node(id) {
            Node::Const(c) => c.value(),
            n @ (Node::Var(_)
            | Node::Param(_)
            | Node::Der(_)
            | Node::Pre(_)
            | Node::Time
            | Node::Initial
            | Node::Terminal
            | Node::Sample(..)) => leaf(n),
            Node::Neg(a) => -v(*a),
            Node::Add(x, y) => v(*x) + v(*y),
            Node::Sub(x, y) => v(*x) - v(*y),
            Node::Mul(x, y) => v(*x) * v(*y),
            Node::Div(x, y) => v(*x) / v(*y),
            // As the tape: a small constant integer exponent by repeated multiplication.
            Node::Pow(x, y) => match g.as_const(*y) {
                Some(n) if n == n.trunc() && n.abs() <= 16.0 => v(*x).powi(n as i32),
                _ => v(*x).powf(v(*y)),
            },
            Node::Compare(r, _, x, y) => b(relation_holds(*r, v(*x), v(*y))),
            Node::And(x, y) => b(v(*x) != 0.0 && v(*y) != 0.0),
            Node::Or(x, y) => b(v(*x) != 0.0 || v(*y) != 0.0),
            Node::Not(x) => b(v(*x) == 0.0),
            Node::If(c, x, y) => {
                if v(*c) != 0.0 {
                    v(*x)
                } else {
                    v(*y)
                }
            }
            Node::Fn1(f, x) => apply_fn1(*f, v(*x)),
            Node::Fn2(f, x, y) => apply_fn2(*f, v(*x), v(*y)),
            Node::Delay(x, _, _) => v(*x),
            Node::Call(f, args) => {
                let xs: Vec<f64> = args.iter().map(|a| v(*a)).collect();
                call(*f, &xs)
            }
        };
        vals.push(value);
    }
    vals.last().copied().unwrap_or(f64::NAN)
}
