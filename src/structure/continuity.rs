//! Which variables change between events. Reads the DAE and the sorted blocks; changes
//! nothing. A variable varies continuously when the blocks compute it from a state, from
//! `time` or from another such variable; the rest (parameters, when-assigned variables,
//! and what the blocks compute from those alone, such as a Boolean `b = pre(k) > 2` or a
//! Logic value read from a table by a discrete index) are constant between events and
//! change only at events. The runtime uses it to leave such signals' delays out of the
//! step-size bound: their histories are piecewise constant and every jump's arrival is a
//! time event. One pass over the blocks in their order (each reads only what the blocks
//! before it computed), each expression walked once: linear in the system's size.

use super::causalize::{SolvedBlock, SortedSystem};
use super::dae::{Dae, Role};
use super::unknowns::Unknown;
use crate::symbolic::{Crossing, ExprId, Node};

/// The unknowns a block computes and the expressions it computes them from.
pub(super) fn block_parts(block: &SolvedBlock) -> (Vec<Unknown>, Vec<ExprId>) {
    match block {
        SolvedBlock::Explicit { unknown, value, .. } => (vec![*unknown], vec![*value]),
        SolvedBlock::Implicit {
            unknown, residual, ..
        } => (vec![*unknown], vec![*residual]),
        SolvedBlock::Torn(t) => {
            let unknowns = t.tear.iter().copied().chain(t.inner.iter().map(|i| i.0));
            let exprs = (t.inner.iter().map(|i| i.1)).chain(t.residuals.iter().map(|r| r.0));
            (unknowns.collect(), exprs.collect())
        }
    }
}

/// Per variable: whether it may change between events. The states (unknowns no block
/// computes) and aliases count as varying: the answer errs on the side of "varies".
pub fn varies_between_events(dae: &Dae, sorted: &SortedSystem) -> Vec<bool> {
    let n = dae.roles.len();
    let mut varies: Vec<bool> = (0..n)
        .map(|v| matches!(dae.roles[v], Role::Unknown | Role::Alias))
        .collect();
    for block in &sorted.blocks {
        let (unknowns, exprs) = block_parts(block);
        let own = |u: &Unknown| match u {
            Unknown::Var(v) => Some(v.0 as usize),
            _ => None,
        };
        for v in unknowns.iter().filter_map(own) {
            varies[v] = false;
        }
        let reads = exprs.iter().any(|e| reads_varying(dae, *e, &varies));
        for v in unknowns.iter().filter_map(own) {
            varies[v] = reads;
        }
    }
    varies
}

/// Whether `e` may change between events: it reads `time`, a derivative or a variable
/// `varies` flags, other than through a relation that makes events (its value changes only
/// at them; a `noEvent` one may change at any time).
pub fn reads_varying(dae: &Dae, e: ExprId, varies: &[bool]) -> bool {
    let mut seen = std::collections::BTreeSet::new();
    let mut stack = vec![e];
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        match dae.graph.node(id) {
            Node::Time | Node::Der(_) => return true,
            Node::Var(v) if varies.get(v.0 as usize).copied().unwrap_or(true) => return true,
            Node::Compare(_, Crossing::Event, ..) => {}
            node => stack.extend(node.operands()),
        }
    }
    false
}
