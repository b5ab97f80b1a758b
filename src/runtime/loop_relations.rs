//! The relations inside torn blocks at an event (spec 8.6): the block solved with its
//! relations fixed, the relations judged at the solution, and a search over relation sets
//! until they agree with the solution found with them. Reads the compiled segments; writes
//! the segment's slot values and relation states in [`System`].

use super::system::{EvalFailure, System};
use crate::symbolic::{Mode, Relation, relation_holds};

/// The most solve/re-evaluate passes of a loop whose residuals contain relations.
const MAX_RELATION_PASSES: usize = 20;

impl System {
    /// Solves segment `i` for its tearing variables. Between events its relations are
    /// held; at an event (spec 8.6) the block is solved with them fixed, they are evaluated
    /// again at the solution, and the two alternate until the relations settle: a fixed
    /// point, in which every relation agrees with the solution found with it. The next set
    /// to solve with flips every relation the solution disagrees with or, when that set
    /// was tried, one of them alone; from a set whose every such neighbour was tried (or
    /// whose solve failed), the search goes back to the sets before it. A gear that stops
    /// while its driving side decelerated it: its backward-start relation disagrees when
    /// rolling forward and its forward-start relation when rolling backward, and only the
    /// set with both off, locked, agrees (LossyGearDemo3).
    pub(super) fn newton(&mut self, i: usize, t: f64, mode: Mode) -> Result<(), EvalFailure> {
        if mode == Mode::Continuous || self.relations[i].is_empty() {
            return self.newton_held(i, t, mode);
        }
        self.newton_held(i, t, Mode::Event)?;
        let mut tried: Vec<(Vec<bool>, Vec<usize>)> = Vec::new();
        let mut failure = None;
        for _ in 0..MAX_RELATION_PASSES {
            let held = self.relations[i].clone();
            let wrong = self.disagreeing_relations(i, t, &held)?;
            if wrong.is_empty() {
                return Ok(());
            }
            tried.push((held, wrong));
            let Some(next) = next_relations(&tried) else {
                break;
            };
            self.relations[i] = next;
            if let Err(e) = self.newton_from_here(i, t) {
                failure.get_or_insert(e);
                tried.push((self.relations[i].clone(), Vec::new()));
            }
        }
        Err(failure.unwrap_or(EvalFailure::RelationsCycle {
            segment: i,
            equations: self.model.segments[i].equations.clone(),
        }))
    }

    /// Newton on segment `i` with its relations held, from the tearing values it has now,
    /// which it keeps if it fails.
    fn newton_from_here(&mut self, i: usize, t: f64) -> Result<(), EvalFailure> {
        let tear = &self.model.segments[i].tear_slots;
        let start: Vec<f64> = tear.iter().map(|&s| self.values[s as usize]).collect();
        let result = self.newton_held(i, t, Mode::Continuous);
        if result.is_err() {
            let tear = &self.model.segments[i].tear_slots;
            for (&s, &x) in tear.iter().zip(&start) {
                self.values[s as usize] = x;
            }
        }
        result
    }

    /// The relations of segment `i` that disagree with the solution found with them
    /// `held`: each judged from its operands as that solution gives them (every value of
    /// the segment from the held branches). An order relation the solution violates by no
    /// more than its hysteresis band agrees: the solution lies on its switching point up to
    /// rounding (a friction law's kink, where both branches meet), so the held value is
    /// consistent with it. Leaves the segment evaluated with `held`.
    fn disagreeing_relations(
        &mut self,
        i: usize,
        t: f64,
        held: &[bool],
    ) -> Result<Vec<usize>, EvalFailure> {
        // `lhs - rhs` (crossings without bands), then the banded crossings
        let (mut d, mut banded) = (vec![0.0; held.len()], vec![0.0; held.len()]);
        self.held_crossings(i, t, &mut d, false)?;
        self.held_crossings(i, t, &mut banded, true)?;
        let infos = self.model.segments[i].tape.relations();
        let agrees = |k: usize| {
            let rel = infos[k].relation;
            let ordered = !matches!(rel, Relation::Eq | Relation::Ne);
            let band = (banded[k] - d[k]).abs();
            relation_holds(rel, d[k], 0.0) == held[k] || ordered && d[k].abs() <= band
        };
        let wrong: Vec<usize> = (0..held.len()).filter(|&k| !agrees(k)).collect();
        Ok(wrong)
    }

    /// Evaluates segment `i` with its relations held, writing their zero-crossing values
    /// (with the hysteresis bands, also at the initialization, where
    /// [`System::run_segment`] has none, if `banded`; else `lhs - rhs`).
    fn held_crossings(
        &mut self,
        i: usize,
        t: f64,
        g: &mut [f64],
        banded: bool,
    ) -> Result<(), EvalFailure> {
        self.run_segment_banded(i, t, Mode::Continuous, Some(g), banded)
    }
}

/// The relations to solve a loop with next, from the sets `tried` (each with the relations
/// its solution disagrees with, none for a failed solve), the last first: the set with
/// every disagreeing relation flipped, or with one of them alone, that was not tried;
/// `None` when there is none (the relations cycle).
fn next_relations(tried: &[(Vec<bool>, Vec<usize>)]) -> Option<Vec<bool>> {
    let is_new = |set: &Vec<bool>| !tried.iter().any(|(s, _)| s == set);
    let flipped = |held: &[bool], ks: &[usize]| {
        let mut next = held.to_vec();
        ks.iter().for_each(|&k| next[k] = !next[k]);
        next
    };
    tried.iter().rev().find_map(|(held, wrong)| {
        let all = (!wrong.is_empty()).then(|| flipped(held, wrong));
        let singles = wrong.iter().map(|&k| flipped(held, &[k]));
        all.into_iter().chain(singles).find(is_new)
    })
}
