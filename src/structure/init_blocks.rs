//! The order of the initialization: reads the incidence of the initial equations on the
//! unknowns of the initialization (as `init` builds it) and its maximum matching; writes
//! the [`InitBlock`]s, the strongly connected components of the matched part sorted by
//! the structure stage's BLT (`graph::blt`, Tarjan), so the runtime solves each from the
//! values the blocks before it determined (`q = 1/p` after `p = 2`, not at p's start).
//! Unmatched equations (restating others, kept last) and unmatched unknowns (keeping
//! their start values) take part in no block. A block of one equation `u = f(known)` is
//! marked explicit ([`explicit_sign`]): the runtime evaluates it instead of solving it.

use super::graph::{Incidence, Matching, blt};
use crate::symbolic::{ExprGraph, ExprId, Node};

/// One block of the initialization: `equations` (indices into `InitSystem::equations`)
/// solved together for `unknowns` (indices into the initialization's unknowns in the
/// runtime's order: the solved states, then the discrete variables, then the `pre`
/// values).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct InitBlock {
    pub equations: Vec<u32>,
    pub unknowns: Vec<u32>,
    /// `Some(s)`: the block is one equation `s*u + g = 0` (`s` = 1 or -1) with `g` free of
    /// its one unknown `u`, an assignment `u = -s*g` (`seed = fixedSeed`, `pre(state) =
    /// initialState(seed)` of the MSL's noise blocks) that the runtime evaluates: Newton's
    /// finite differences would hand a function of an Integer `u` a non-integer.
    pub explicit: Option<i8>,
    /// Per unknown: whether it is an Integer, Boolean or enumeration, which only takes
    /// integer values (a finite difference steps it by 1, a Newton step is rounded).
    pub integral: Vec<bool>,
}

/// The blocks of `inc` under `matching`, in evaluation order, renumbered to the
/// equations' order once the unmatched ones are moved last and to the matched unknowns'
/// order.
pub fn init_blocks(inc: &Incidence, matching: &Matching) -> Vec<InitBlock> {
    let equation_at = positions(matching.eq_to_var.iter().map(Option::is_some));
    let unknown_at = positions(matching.var_to_eq.iter().map(Option::is_some));
    blt(inc, matching)
        .into_iter()
        .map(|b| InitBlock {
            equations: b.eqs.iter().map(|e| equation_at[*e as usize]).collect(),
            unknowns: b.vars.iter().map(|v| unknown_at[*v as usize]).collect(),
            ..InitBlock::default()
        })
        .collect()
}

/// The sign `s` when `residual` reads `s*u + g` with `g` free of the unknown `u` (`is_u`
/// tells the nodes that are `u`, `free_of` the expressions that do not read it): `u - g`
/// and `u + g` (1), `g - u` and `-u` (-1), `u` alone (1: `u = 0` folded).
pub fn explicit_sign(
    graph: &ExprGraph,
    residual: ExprId,
    is_u: impl Fn(&Node) -> bool,
    mut free_of: impl FnMut(ExprId) -> bool,
) -> Option<i8> {
    let u = |e: ExprId| is_u(graph.node(e));
    if u(residual) {
        return Some(1);
    }
    match *graph.node(residual) {
        Node::Sub(a, b) if u(a) && free_of(b) => Some(1),
        Node::Sub(a, b) if u(b) && free_of(a) => Some(-1),
        Node::Add(a, b) if (u(a) && free_of(b)) || (u(b) && free_of(a)) => Some(1),
        Node::Neg(a) if u(a) => Some(-1),
        _ => None,
    }
}

/// For each item, its position among the kept items (those flagged), in order; the
/// dropped items get `u32::MAX` (no block names them).
fn positions(kept: impl Iterator<Item = bool>) -> Vec<u32> {
    let mut next = 0;
    kept.map(|k| {
        if k {
            next += 1;
            next - 1
        } else {
            u32::MAX
        }
    })
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::graph::maximum_matching;

    #[test]
    fn a_reciprocal_comes_after_what_it_divides_by() {
        // Equation 0 `q = 1/p` reads p and q; equation 1 `p = 2` reads p.
        let mut inc = Incidence::new(2);
        inc.push_row(vec![0, 1]);
        inc.push_row(vec![0]);
        let blocks = init_blocks(&inc, &maximum_matching(&inc));
        let order: Vec<Vec<u32>> = blocks.iter().map(|b| b.equations.clone()).collect();
        assert_eq!(order, vec![vec![1], vec![0]]);
        assert_eq!(blocks[0].unknowns, vec![0]);
        assert_eq!(blocks[1].unknowns, vec![1]);
    }

    #[test]
    fn an_unmatched_equation_is_in_no_block_and_the_rest_are_renumbered() {
        // Two equations on one unknown: one restates the other and moves last.
        let mut inc = Incidence::new(1);
        inc.push_row(vec![0]);
        inc.push_row(vec![0]);
        let blocks = init_blocks(&inc, &maximum_matching(&inc));
        assert_eq!(blocks.len(), 1);
        assert_eq!(blocks[0].equations, vec![0]);
        assert_eq!(blocks[0].unknowns, vec![0]);
    }

    #[test]
    fn an_assignment_is_explicit_either_way_round_and_a_loop_on_itself_is_not() {
        use crate::flat::VarId;
        let mut g = ExprGraph::new();
        let (u, k) = (g.var(VarId(0)), g.var(VarId(1)));
        let two = g.constant(2.0);
        let f = g.mul(two, k);
        let is_u = |node: &Node| *node == Node::Var(VarId(0));
        // `u` free of `f`: only `u` itself reads it.
        let reads_u = |e: ExprId| e == u;
        let u_minus_f = g.sub(u, f);
        let f_minus_u = g.sub(f, u);
        let f_plus_u = g.add(f, u);
        let u_u = g.mul(u, u);
        let square = g.sub(u_u, f);
        assert_eq!(explicit_sign(&g, u_minus_f, is_u, |e| !reads_u(e)), Some(1));
        assert_eq!(
            explicit_sign(&g, f_minus_u, is_u, |e| !reads_u(e)),
            Some(-1)
        );
        assert_eq!(explicit_sign(&g, f_plus_u, is_u, |e| !reads_u(e)), Some(1));
        assert_eq!(explicit_sign(&g, u, is_u, |e| !reads_u(e)), Some(1));
        assert_eq!(explicit_sign(&g, square, is_u, |e| !reads_u(e)), None);
        // `u = g(u)`: the other side reads `u` (through the variables it depends on).
        assert_eq!(explicit_sign(&g, u_minus_f, is_u, |_| false), None);
    }
}
