//! Rebuilding a node with new operands, through the simplifying constructors, and
//! rewriting whole expressions by a map on their leaves. Reads and extends the graph;
//! existing nodes never change.

use super::expr_graph::ExprGraph;
use super::node::{ExprId, Node};

impl ExprGraph {
    /// `node` with its operands replaced by `ops` (in the order of [`Node::operands`]).
    pub fn rebuild(&mut self, node: &Node, ops: &[ExprId]) -> ExprId {
        match node {
            Node::Neg(_) => self.neg(ops[0]),
            Node::Not(_) => self.not(ops[0]),
            Node::Fn1(f, _) => self.fn1(*f, ops[0]),
            Node::Add(..) => self.add(ops[0], ops[1]),
            Node::Sub(..) => self.sub(ops[0], ops[1]),
            Node::Mul(..) => self.mul(ops[0], ops[1]),
            Node::Div(..) => self.div(ops[0], ops[1]),
            Node::Pow(..) => self.pow(ops[0], ops[1]),
            Node::Compare(r, c, ..) => self.compare(*r, *c, ops[0], ops[1]),
            Node::And(..) => self.and(ops[0], ops[1]),
            Node::Or(..) => self.or(ops[0], ops[1]),
            Node::Fn2(f, ..) => self.fn2(*f, ops[0], ops[1]),
            Node::Sample(..) => self.intern(Node::Sample(ops[0], ops[1])),
            Node::If(..) => self.if_(ops[0], ops[1], ops[2]),
            Node::Delay(..) => self.intern(Node::Delay(ops[0], ops[1], ops[2])),
            Node::Call(f, _) => self.intern(Node::Call(*f, ops.to_vec())),
            leaf => self.intern(leaf.clone()),
        }
    }

    /// Which nodes are reachable from `roots` (indexed by node id), in one pass.
    pub fn reachable(&self, roots: &[ExprId]) -> Vec<bool> {
        let mut reachable = vec![false; self.len()];
        let mut stack: Vec<ExprId> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if !std::mem::replace(&mut reachable[id.0 as usize], true) {
                stack.extend(self.node(id).operands());
            }
        }
        reachable
    }

    /// Rewrites `roots`: every leaf for which `map` returns a replacement is replaced, and
    /// every node above is rebuilt (and so simplified). Returns the new roots in order.
    /// Iterative, in id order: operands always have smaller ids than their users.
    pub fn rewrite(
        &mut self,
        roots: &[ExprId],
        map: &mut dyn FnMut(&mut ExprGraph, &Node) -> Option<ExprId>,
    ) -> Vec<ExprId> {
        let reachable = self.reachable(roots);
        let mut new_id: Vec<Option<ExprId>> = vec![None; reachable.len()];
        for index in (0..reachable.len()).filter(|i| reachable[*i]) {
            let node = self.node(ExprId(index as u32)).clone();
            let ops: Vec<ExprId> = node
                .operands()
                .iter()
                .map(|o| new_id[o.0 as usize].unwrap_or(*o))
                .collect();
            let replaced = if ops.is_empty() {
                map(self, &node)
            } else {
                None
            };
            new_id[index] = Some(replaced.unwrap_or_else(|| self.rebuild(&node, &ops)));
        }
        roots
            .iter()
            .map(|r| new_id[r.0 as usize].unwrap_or(*r))
            .collect()
    }
}
