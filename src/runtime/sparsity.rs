//! The structural Jacobian pattern of the state derivatives: reads the tapes' slot
//! dependencies and follows them through the segments in order. Conservative (a superset
//! of the true nonzeros): piecewise-constant and delayed dependencies count.

use std::collections::BTreeSet;

use super::compile::CompiledModel;
use crate::symbolic::Step;

pub fn pattern(model: &CompiledModel) -> Vec<(usize, usize)> {
    let n = model.n_vars;
    let mut state_of = vec![usize::MAX; n];
    for (i, &v) in model.states.iter().enumerate() {
        state_of[v as usize] = i;
    }
    // For every slot: the states it depends on.
    let mut depends: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); 3 * n];
    for (i, &v) in model.states.iter().enumerate() {
        depends[v as usize].insert(i);
    }
    for seg in &model.segments {
        let deps = seg.tape.dependencies();
        let reads = |inputs: &[u32], depends: &[BTreeSet<usize>]| -> BTreeSet<usize> {
            inputs
                .iter()
                .flat_map(|s| depends[*s as usize].iter().copied())
                .collect()
        };
        if seg.tear_slots.is_empty() {
            for (step, inputs) in seg.steps.iter().zip(deps) {
                if let Step::Assign { slot, .. } = step {
                    depends[*slot as usize] = reads(inputs, &depends);
                }
            }
            continue;
        }
        // A loop: everything it computes depends on everything it reads from outside.
        let mut inside: BTreeSet<u32> = seg.tear_slots.iter().copied().collect();
        inside.extend(seg.steps.iter().filter_map(|s| match s {
            Step::Assign { slot, .. } => Some(*slot),
            Step::Output { .. } => None,
        }));
        let outside: Vec<u32> = deps
            .iter()
            .flatten()
            .copied()
            .filter(|s| !inside.contains(s))
            .collect();
        let block = reads(&outside, &depends);
        for s in inside {
            depends[s as usize] = block.clone();
        }
    }
    let mut out = Vec::new();
    for (row, &v) in model.states.iter().enumerate() {
        for &col in &depends[n + v as usize] {
            out.push((row, col));
        }
    }
    out
}
