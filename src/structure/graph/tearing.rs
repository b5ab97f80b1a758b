//! Tearing of one algebraic loop: reads a [`Block`], the incidence, which (equation,
//! variable) pairs can be solved explicitly and a variable priority, and returns a
//! [`TornBlock`]: tear variables, residual equations, and an explicit assignment sequence.

use super::blt::Block;
use super::incidence::Incidence;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A torn loop. Given values for `tear_vars`, evaluating `inner` in order solves each
/// equation explicitly for its variable, using only tear variables, variables assigned
/// earlier in `inner`, and variables outside the block; `residual_eqs` then give the
/// residuals to drive to zero. `inner` plus the residuals cover every equation of the block
/// exactly once, `inner` plus the tear variables every variable exactly once, and
/// `residual_eqs.len() == tear_vars.len()`. Tear variables and residuals are ascending.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TornBlock {
    pub tear_vars: Vec<u32>,
    pub residual_eqs: Vec<u32>,
    pub inner: Vec<(u32, u32)>,
}

/// Tears `block` with a heuristic in the spirit of Cellier's: repeatedly causalise an
/// equation with exactly one unassigned block variable when that pair is `solvable`
/// (lowest such equation first); when stuck, make a tear variable of the unassigned
/// variable occurring in the most unresolved equations, ties by higher `priority`, then
/// lowest id. An equation whose variables all become assigned without being causalised is
/// a residual. Works for any square block: with nothing solvable, everything is torn.
pub fn tear(
    block: &Block,
    inc: &Incidence,
    solvable: &dyn Fn(u32, u32) -> bool,
    priority: &dyn Fn(u32) -> i32,
) -> TornBlock {
    let mut t = Tearing::new(block, inc);
    let mut torn = TornBlock {
        tear_vars: Vec::new(),
        residual_eqs: Vec::new(),
        inner: Vec::new(),
    };
    loop {
        while let Some(Reverse(i)) = t.ready.pop() {
            if t.eq_done[i] || t.unknowns[i] != 1 {
                continue;
            }
            let j = t.rows[i].iter().copied().find(|&j| !t.var_done[j]).unwrap();
            let (eq, var) = (block.eqs[i], t.vars[j]);
            if solvable(eq, var) {
                t.eq_done[i] = true;
                torn.inner.push((eq, var));
                t.assign(j);
            }
        }
        let Some(j) = t.pick_tear(priority) else {
            break;
        };
        torn.tear_vars.push(t.vars[j]);
        t.assign(j);
    }
    torn.residual_eqs = t.residuals.iter().map(|&i| block.eqs[i]).collect();
    torn.tear_vars.sort_unstable();
    torn.residual_eqs.sort_unstable();
    torn
}

/// Working state, on local indices: equations by position in `block.eqs`, variables by
/// position in `vars` (the block's variables, ascending).
struct Tearing {
    vars: Vec<u32>,
    /// Local equation -> local block variables it contains (deduplicated, row order).
    rows: Vec<Vec<usize>>,
    /// Local variable -> local equations containing it.
    cols: Vec<Vec<usize>>,
    unknowns: Vec<usize>,
    eq_done: Vec<bool>,
    var_done: Vec<bool>,
    /// Equations that had exactly one unknown when last changed, lowest first.
    ready: BinaryHeap<Reverse<usize>>,
    residuals: Vec<usize>,
}

impl Tearing {
    fn new(block: &Block, inc: &Incidence) -> Self {
        let mut vars = block.vars.clone();
        vars.sort_unstable();
        vars.dedup();
        let mut rows: Vec<Vec<usize>> = Vec::with_capacity(block.eqs.len());
        let mut cols = vec![Vec::new(); vars.len()];
        for (i, &e) in block.eqs.iter().enumerate() {
            let mut row = Vec::new();
            for &v in &inc.rows[e as usize] {
                if let Ok(j) = vars.binary_search(&v)
                    && !row.contains(&j)
                {
                    row.push(j);
                    cols[j].push(i);
                }
            }
            rows.push(row);
        }
        let unknowns: Vec<usize> = rows.iter().map(Vec::len).collect();
        let mut t = Tearing {
            ready: (0..rows.len())
                .filter(|&i| unknowns[i] == 1)
                .map(Reverse)
                .collect(),
            eq_done: vec![false; rows.len()],
            var_done: vec![false; vars.len()],
            residuals: Vec::new(),
            vars,
            rows,
            cols,
            unknowns,
        };
        // An equation without block variables can only be a residual.
        for i in 0..t.rows.len() {
            if t.unknowns[i] == 0 {
                t.eq_done[i] = true;
                t.residuals.push(i);
            }
        }
        t
    }

    /// Marks local variable `j` known and updates the equations containing it.
    fn assign(&mut self, j: usize) {
        self.var_done[j] = true;
        for &i in &self.cols[j] {
            if self.eq_done[i] {
                continue;
            }
            self.unknowns[i] -= 1;
            match self.unknowns[i] {
                0 => {
                    self.eq_done[i] = true;
                    self.residuals.push(i);
                }
                1 => self.ready.push(Reverse(i)),
                _ => {}
            }
        }
    }

    /// The unassigned variable in the most unresolved equations; ties by higher priority,
    /// then lowest id (local order is id order). None when all are assigned.
    fn pick_tear(&self, priority: &dyn Fn(u32) -> i32) -> Option<usize> {
        let mut best: Option<(usize, i32, usize)> = None;
        for j in (0..self.vars.len()).filter(|&j| !self.var_done[j]) {
            let occ = self.cols[j].iter().filter(|&&i| !self.eq_done[i]).count();
            let key = (occ, priority(self.vars[j]), j);
            if best.is_none_or(|(o, p, _)| (key.0, key.1) > (o, p)) {
                best = Some(key);
            }
        }
        best.map(|(_, _, j)| j)
    }
}

#[cfg(test)]
#[path = "tearing_tests.rs"]
mod tests;
