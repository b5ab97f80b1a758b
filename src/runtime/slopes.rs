//! Which segments must be evaluated once more after a pass over all of them, so that their
//! delays see final inputs: reads the compiled segments (the slots each assigns, by its steps
//! or by Newton on its tearing variables, and the input slots each step depends on) and
//! returns, per segment, whether it holds a delay whose input may read a slot that a later
//! segment assigns. Within one tape the delays read their inputs at its end
//! (`Op::DelayInput`), so a model of one segment (the HBC rig) needs no second pass.
//! Changes nothing.

use std::collections::BTreeMap;

use super::compile::Segment;
use crate::symbolic::Step;

pub fn reads_later_segments(segments: &[Segment]) -> Vec<bool> {
    let mut assigner: BTreeMap<u32, usize> = BTreeMap::new();
    for (i, segment) in segments.iter().enumerate() {
        let steps = segment.steps.iter().filter_map(|s| match s {
            Step::Assign { slot, .. } => Some(*slot),
            Step::Output { .. } => None,
        });
        for slot in steps.chain(segment.tear_slots.iter().copied()) {
            assigner.insert(slot, i);
        }
    }
    let later = |i: usize, slot: &u32| assigner.get(slot).is_some_and(|&j| j > i);
    (segments.iter().enumerate())
        .map(|(i, s)| {
            !s.tape.delays().is_empty()
                && s.tape
                    .dependencies()
                    .iter()
                    .flatten()
                    .any(|slot| later(i, slot))
        })
        .collect()
}
