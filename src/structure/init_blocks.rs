//! The order of the initialization: reads the incidence of the initial equations on the
//! unknowns of the initialization (as `init` builds it) and its maximum matching; writes
//! the [`InitBlock`]s, the strongly connected components of the matched part sorted by
//! the structure stage's BLT (`graph::blt`, Tarjan), so the runtime solves each from the
//! values the blocks before it determined (`q = 1/p` after `p = 2`, not at p's start).
//! Unmatched equations (restating others, kept last) and unmatched unknowns (keeping
//! their start values) take part in no block.

use super::graph::{Incidence, Matching, blt};

/// One block of the initialization: `equations` (indices into `InitSystem::equations`)
/// solved together for `unknowns` (indices into the initialization's unknowns in the
/// runtime's order: the solved states, then the discrete variables, then the `pre`
/// values).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct InitBlock {
    pub equations: Vec<u32>,
    pub unknowns: Vec<u32>,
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
        })
        .collect()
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
}
