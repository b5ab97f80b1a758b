//! The hash-consed expression graph and its simplifying constructors.
//!
//! Every constructor returns the id of an existing equal node if there is one. The
//! simplifications are those that hold for every finite value of the operands
//! (`x + 0 = x`, `x * 1 = x`, `x * 0 = 0`, constant folding, `--x = x`, `if true then a else
//! b = a`); they never reorder operands, so printing stays close to what was written.

use rustc_hash::FxHashMap as HashMap;

use super::node::{Const, Crossing, ExprId, Fn1, Fn2, Node, Relation};
use crate::flat::VarId;

/// The nodes, in order of creation: a node's operands always have smaller ids, so a
/// forward pass over ids is a topological order.
#[derive(Clone, Debug, Default)]
pub struct ExprGraph {
    nodes: Vec<Node>,
    /// Per node: whether it reads a tunable parameter ([`Node::Param`]) and otherwise only
    /// constants and constant operations (see [`ExprGraph::is_tunable`]).
    tunable: Vec<bool>,
    // Lookup only; ids come from `nodes`, so iteration order never matters.
    index: HashMap<Node, ExprId>,
    /// The derivative annotations of the functions of [`Node::Call`]s (`call_derivative`).
    pub(super) calls: super::call_derivative::CallRules,
}

impl ExprGraph {
    pub fn new() -> ExprGraph {
        ExprGraph::default()
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub fn node(&self, id: ExprId) -> &Node {
        &self.nodes[id.0 as usize]
    }

    /// Stores `node` unless an equal one exists; no simplification.
    pub fn intern(&mut self, node: Node) -> ExprId {
        if let Some(id) = self.index.get(&node) {
            return *id;
        }
        let id = ExprId(self.nodes.len() as u32);
        let tunable = self.reads_only_tunable(&node);
        self.nodes.push(node.clone());
        self.tunable.push(tunable);
        self.index.insert(node, id);
        id
    }

    /// Forgets every node created since the graph had `len` nodes (an inlining that was
    /// abandoned). Older nodes never refer to newer ones, so the rest stays whole.
    pub fn rollback(&mut self, len: usize) {
        while self.nodes.len() > len {
            if let Some(node) = self.nodes.pop() {
                self.index.remove(&node);
            }
            self.tunable.pop();
        }
    }

    pub fn constant(&mut self, value: f64) -> ExprId {
        self.intern(Node::Const(Const::new(value)))
    }

    pub fn var(&mut self, v: VarId) -> ExprId {
        self.intern(Node::Var(v))
    }

    /// The tunable parameter `v` (see [`Node::Param`]).
    pub fn param(&mut self, v: VarId) -> ExprId {
        self.intern(Node::Param(v))
    }

    /// Whether `id` is a parameter expression that reads a tunable parameter: a
    /// [`Node::Param`], or a constant operation whose operands are constants or such
    /// expressions, at least one of them. Constant during a run, but not a constant node;
    /// a graph without tunable parameters has none.
    pub fn is_tunable(&self, id: ExprId) -> bool {
        self.tunable.get(id.0 as usize).copied().unwrap_or(false)
    }

    /// A constant, or a parameter expression of tunable parameters: fixed during a run.
    pub fn is_run_constant(&self, id: ExprId) -> bool {
        self.as_const(id).is_some() || self.is_tunable(id)
    }

    fn reads_only_tunable(&self, node: &Node) -> bool {
        if let Node::Param(_) = node {
            return true;
        }
        let operands = node.operands();
        node.is_constant_operation()
            && operands.iter().any(|o| self.is_tunable(*o))
            && operands.iter().all(|o| self.is_run_constant(*o))
    }

    pub fn der(&mut self, v: VarId) -> ExprId {
        self.intern(Node::Der(v))
    }

    pub fn time(&mut self) -> ExprId {
        self.intern(Node::Time)
    }

    /// The value of a constant node.
    pub fn as_const(&self, id: ExprId) -> Option<f64> {
        match self.node(id) {
            Node::Const(c) => Some(c.value()),
            _ => None,
        }
    }

    fn is(&self, id: ExprId, value: f64) -> bool {
        self.as_const(id) == Some(value)
    }

    pub fn neg(&mut self, a: ExprId) -> ExprId {
        match self.node(a).clone() {
            Node::Const(c) => self.constant(-c.value()),
            Node::Neg(inner) => inner,
            _ => self.intern(Node::Neg(a)),
        }
    }

    pub fn add(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if let Some(v) = self.fold(a, b, |x, y| x + y) {
            return v;
        }
        if self.is(a, 0.0) {
            return b;
        }
        if self.is(b, 0.0) {
            return a;
        }
        if let Node::Neg(nb) = *self.node(b) {
            return self.sub(a, nb);
        }
        self.intern(Node::Add(a, b))
    }

    pub fn sub(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if let Some(v) = self.fold(a, b, |x, y| x - y) {
            return v;
        }
        if a == b {
            return self.constant(0.0);
        }
        if self.is(b, 0.0) {
            return a;
        }
        if self.is(a, 0.0) {
            return self.neg(b);
        }
        if let Node::Neg(nb) = *self.node(b) {
            return self.add(a, nb);
        }
        self.intern(Node::Sub(a, b))
    }

    pub fn mul(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if let Some(v) = self.fold(a, b, |x, y| x * y) {
            return v;
        }
        if self.is(a, 0.0) || self.is(b, 0.0) {
            return self.constant(0.0);
        }
        if self.is(a, 1.0) {
            return b;
        }
        if self.is(b, 1.0) {
            return a;
        }
        if self.is(a, -1.0) {
            return self.neg(b);
        }
        if self.is(b, -1.0) {
            return self.neg(a);
        }
        self.intern(Node::Mul(a, b))
    }

    pub fn div(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b))
            && y != 0.0
        {
            return self.constant(x / y);
        }
        // `0/x` is 0 as `0*x` is (in `mul`): a charge `Tau*is/vt` with `Tau = 0` vanishes,
        // and with it the derivative it multiplies (the library's semiconductors).
        if self.is(a, 0.0) && !self.is(b, 0.0) {
            return a;
        }
        if self.is(b, 1.0) {
            return a;
        }
        if self.is(b, -1.0) {
            return self.neg(a);
        }
        self.intern(Node::Div(a, b))
    }

    pub fn pow(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if let Some(v) = self.fold(a, b, f64::powf) {
            return v;
        }
        if self.is(b, 1.0) {
            return a;
        }
        if self.is(b, 0.0) {
            return self.constant(1.0);
        }
        self.intern(Node::Pow(a, b))
    }

    pub fn compare(&mut self, r: Relation, c: Crossing, a: ExprId, b: ExprId) -> ExprId {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            return self.boolean(relation_holds(r, x, y));
        }
        // A relation of parameters never changes during a run: no event (spec 3.8.3).
        let c = if self.is_run_constant(a) && self.is_run_constant(b) {
            Crossing::NoEvent
        } else {
            c
        };
        self.intern(Node::Compare(r, c, a, b))
    }

    pub fn boolean(&mut self, value: bool) -> ExprId {
        self.constant(if value { 1.0 } else { 0.0 })
    }

    pub fn and(&mut self, a: ExprId, b: ExprId) -> ExprId {
        match (self.as_const(a), self.as_const(b)) {
            (Some(0.0), _) => a,
            (_, Some(0.0)) => b,
            (Some(_), _) => b,
            (_, Some(_)) => a,
            _ => self.intern(Node::And(a, b)),
        }
    }

    pub fn or(&mut self, a: ExprId, b: ExprId) -> ExprId {
        match (self.as_const(a), self.as_const(b)) {
            (Some(x), _) if x != 0.0 => self.boolean(true),
            (_, Some(y)) if y != 0.0 => self.boolean(true),
            (Some(_), _) => b,
            (_, Some(_)) => a,
            _ => self.intern(Node::Or(a, b)),
        }
    }

    pub fn not(&mut self, a: ExprId) -> ExprId {
        match self.node(a).clone() {
            Node::Const(c) => self.boolean(c.value() == 0.0),
            Node::Not(inner) => inner,
            _ => self.intern(Node::Not(a)),
        }
    }

    pub fn if_(&mut self, c: ExprId, a: ExprId, b: ExprId) -> ExprId {
        if let Some(x) = self.as_const(c) {
            return if x != 0.0 { a } else { b };
        }
        if a == b {
            return a;
        }
        self.intern(Node::If(c, a, b))
    }

    pub fn fn1(&mut self, f: Fn1, a: ExprId) -> ExprId {
        if let Some(x) = self.as_const(a) {
            return self.constant(apply_fn1(f, x));
        }
        self.intern(Node::Fn1(f, a))
    }

    pub fn fn2(&mut self, f: Fn2, a: ExprId, b: ExprId) -> ExprId {
        if let Some(v) = self.fold(a, b, |x, y| apply_fn2(f, x, y)) {
            return v;
        }
        self.intern(Node::Fn2(f, a, b))
    }

    fn fold(&mut self, a: ExprId, b: ExprId, f: impl Fn(f64, f64) -> f64) -> Option<ExprId> {
        let (x, y) = (self.as_const(a)?, self.as_const(b)?);
        Some(self.constant(f(x, y)))
    }

    /// Every variable (`Var`) the expression reads, ascending, without repeats. `Der(v)` and
    /// `Pre(v)` are not included.
    pub fn variables(&self, root: ExprId) -> Vec<VarId> {
        let mut out = Vec::new();
        self.visit(root, &mut |node| {
            if let Node::Var(v) = node {
                out.push(*v);
            }
        });
        out.sort();
        out.dedup();
        out
    }

    /// Calls `f` once for every node reachable from `root`.
    pub fn visit(&self, root: ExprId, f: &mut dyn FnMut(&Node)) {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack = vec![root];
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.0 as usize], true) {
                continue;
            }
            let node = self.node(id);
            f(node);
            stack.extend(node.operands());
        }
    }
}

pub fn relation_holds(r: Relation, x: f64, y: f64) -> bool {
    match r {
        Relation::Lt => x < y,
        Relation::Le => x <= y,
        Relation::Gt => x > y,
        Relation::Ge => x >= y,
        Relation::Eq => x == y,
        Relation::Ne => x != y,
    }
}

pub fn apply_fn1(f: Fn1, x: f64) -> f64 {
    match f {
        Fn1::Abs => x.abs(),
        Fn1::Sign => {
            if x > 0.0 {
                1.0
            } else if x < 0.0 {
                -1.0
            } else {
                0.0
            }
        }
        Fn1::Sqrt => x.sqrt(),
        Fn1::Sin => x.sin(),
        Fn1::Cos => x.cos(),
        Fn1::Tan => x.tan(),
        Fn1::Asin => x.asin(),
        Fn1::Acos => x.acos(),
        Fn1::Atan => x.atan(),
        Fn1::Sinh => x.sinh(),
        Fn1::Cosh => x.cosh(),
        Fn1::Tanh => x.tanh(),
        Fn1::Exp => x.exp(),
        Fn1::Log => x.ln(),
        Fn1::Log10 => x.log10(),
        Fn1::Ceil => x.ceil(),
        Fn1::Floor | Fn1::Integer => x.floor(),
    }
}

pub fn apply_fn2(f: Fn2, x: f64, y: f64) -> f64 {
    match f {
        Fn2::Atan2 => x.atan2(y),
        Fn2::Min => x.min(y),
        Fn2::Max => x.max(y),
        Fn2::Div => (x / y).trunc(),
        Fn2::Mod => x - (x / y).floor() * y,
        Fn2::Rem => x - (x / y).trunc() * y,
    }
}
