//! Test support: random expressions built from a small "program" of operations, and the
//! leaf values and user function the tests evaluate them with. Test builds only.

use super::expr_graph::ExprGraph;
use super::node::{Crossing, ExprId, Fn1, Fn2, Node, Relation};
use crate::flat::VarId;

/// One operation: kind, three operand picks (indices into the nodes built so far, modulo
/// their count) and a constant.
pub type Op = (u8, u16, u16, u16, f64);

/// Random instructions for the property tests that build programs with [`build`].
pub fn op() -> impl proptest::strategy::Strategy<Value = Op> {
    use proptest::prelude::*;
    (
        any::<u8>(),
        any::<u16>(),
        any::<u16>(),
        any::<u16>(),
        -2.0..2.0f64,
    )
}

pub const NVARS: u32 = 4;

/// Builds the program and returns every node it produced (leaves first). `smooth` limits it
/// to operations that are smooth everywhere (for finite-difference checks); otherwise it
/// also uses der/pre/time leaves, relations, logic, piecewise functions, delays, samples
/// and calls.
pub fn build(g: &mut ExprGraph, prog: &[Op], smooth: bool) -> Vec<ExprId> {
    let mut ids: Vec<ExprId> = (0..NVARS).map(|i| g.var(VarId(i))).collect();
    if !smooth {
        ids.push(g.der(VarId(0)));
        ids.push(g.intern(Node::Pre(VarId(1))));
        ids.push(g.time());
    }
    for &(op, a, b, c, k) in prog {
        let n = ids.len();
        let (a, b, c) = (
            ids[a as usize % n],
            ids[b as usize % n],
            ids[c as usize % n],
        );
        let e = if smooth || op % 2 == 0 {
            smooth_op(g, op / 2, a, b, k)
        } else {
            rough_op(g, op / 2, a, b, c, k)
        };
        ids.push(e);
    }
    ids
}

fn smooth_op(g: &mut ExprGraph, op: u8, a: ExprId, b: ExprId, k: f64) -> ExprId {
    let one = g.constant(1.0);
    let two = g.constant(2.0);
    let half = g.constant(0.5);
    match op % 20 {
        0 => g.add(a, b),
        1 => g.sub(a, b),
        2 => g.mul(a, b),
        3 => g.neg(a),
        4 => g.fn1(Fn1::Sin, a),
        5 => g.fn1(Fn1::Cos, a),
        6 => g.fn1(Fn1::Tanh, a),
        7 => g.fn1(Fn1::Atan, a),
        8 => {
            let bb = g.mul(b, b);
            let d = g.add(one, bb);
            g.div(a, d)
        }
        9 => {
            let aa = g.mul(a, a);
            let s = g.add(one, aa);
            g.fn1(Fn1::Sqrt, s)
        }
        10 => {
            let s = g.fn1(Fn1::Sin, a);
            g.fn1(Fn1::Exp, s)
        }
        11 => {
            let n = g.constant(if k > 0.0 { 2.0 } else { 3.0 });
            g.pow(a, n)
        }
        12 => {
            let s = g.fn1(Fn1::Sin, a);
            let base = g.add(two, s);
            let e = g.fn1(Fn1::Cos, b);
            g.pow(base, e)
        }
        13 => {
            let c = g.constant(k);
            g.mul(c, a)
        }
        14 => {
            let c = g.fn1(Fn1::Cos, b);
            let x = g.add(two, c);
            g.fn2(Fn2::Atan2, a, x)
        }
        15 | 16 => {
            let s = g.fn1(Fn1::Sin, a);
            let x = g.add(two, s);
            g.fn1(if op % 20 == 15 { Fn1::Log } else { Fn1::Log10 }, x)
        }
        17 => {
            let s = g.fn1(Fn1::Sin, a);
            g.fn1(if k > 0.0 { Fn1::Sinh } else { Fn1::Cosh }, s)
        }
        18 => {
            let s = g.fn1(Fn1::Sin, a);
            let h = g.mul(half, s);
            let f = [Fn1::Asin, Fn1::Acos, Fn1::Tan][(k.abs() * 10.0) as usize % 3];
            g.fn1(f, h)
        }
        _ => {
            let c = g.constant(k);
            g.add(c, a)
        }
    }
}

fn rough_op(g: &mut ExprGraph, op: u8, a: ExprId, b: ExprId, c: ExprId, k: f64) -> ExprId {
    let rels = [
        Relation::Lt,
        Relation::Le,
        Relation::Gt,
        Relation::Ge,
        Relation::Eq,
        Relation::Ne,
    ];
    let rel = rels[(k.abs() * 7.0) as usize % 6];
    match op % 16 {
        0 => g.compare(rel, Crossing::Event, a, b),
        1 => g.compare(rel, Crossing::NoEvent, a, b),
        2 => g.and(a, b),
        3 => g.or(a, b),
        4 => g.not(a),
        5 => g.if_(a, b, c),
        6 => {
            let f = [
                Fn1::Abs,
                Fn1::Sign,
                Fn1::Floor,
                Fn1::Ceil,
                Fn1::Integer,
                Fn1::Sqrt,
                Fn1::Log,
            ];
            g.fn1(f[(k.abs() * 10.0) as usize % f.len()], a)
        }
        7 => {
            let f = [Fn2::Min, Fn2::Max, Fn2::Div, Fn2::Mod, Fn2::Rem];
            g.fn2(f[(k.abs() * 10.0) as usize % f.len()], a, b)
        }
        8 => g.intern(Node::Delay(a, b, c)),
        9 => g.intern(Node::Sample(a, b)),
        10 => g.intern(if k > 0.0 {
            Node::Initial
        } else {
            Node::Terminal
        }),
        11 => g.intern(Node::Call((k.abs() * 3.0) as u32 % 3, vec![a, b])),
        12 => g.pow(a, b),
        13 => g.div(a, b),
        14 => g.mul(a, b),
        _ => g.sub(a, b),
    }
}

/// Leaf values for the reference evaluator, matching [`slot_of`] and [`ctx_values`]: slots
/// 0..4 are x0..x3, slot 4 is der(x0), slot 5 pre(x1); time is `xs[6]`.
pub fn leaf(xs: &[f64]) -> impl Fn(&Node) -> f64 + '_ {
    move |n: &Node| match n {
        Node::Var(v) => xs[v.0 as usize],
        Node::Der(_) => xs[4],
        Node::Pre(_) => xs[5],
        Node::Time => xs[6],
        Node::Initial | Node::Sample(..) => 1.0,
        _ => 0.0,
    }
}

pub fn slot_of(n: &Node) -> Option<u32> {
    match n {
        Node::Var(v) => Some(v.0),
        Node::Der(_) => Some(4),
        Node::Pre(_) => Some(5),
        _ => None,
    }
}

/// The user functions of the tests: smooth, so finite differences of them are accurate.
pub fn user(f: u32, args: &[f64]) -> f64 {
    (f as f64 + 1.0) * args.iter().sum::<f64>().sin()
}

/// `a` and `b` agree: equal, both NaN, or within a relative tolerance.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan()) || (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}
