//! Initialization: reads the compiled model's start values, `fixed` flags and initial
//! equations; writes consistent values of every slot at the start time. Unknowns are the
//! states and discrete variables the structural analysis matched to the initial equations
//! (`init_unknowns`; a discrete one's `pre` value is the same unknown, spec 8.6) and the outputs of
//! delays (which at the start time equal their inputs: an algebraic loop through the delay
//! lines); equations are the initial equations and `delay output = input`. Solved block by
//! block in the order the structure sorted them (`init_blocks`: `q = 1/p` after `p = 2`),
//! each by damped Newton from the values the blocks before it determined (all at once when
//! the model has delays), with a finite-difference Jacobian (a one-off, small system), its line search
//! measuring each residual in the units of its equation's sensitivity. A block `u = f(known)`
//! (`InitBlock::explicit`) is evaluated, not solved; an Integer, Boolean or enumeration
//! unknown only ever takes integer values (differences step it by 1, Newton rounds it), so
//! a function of it (`initializeImpureRandom(seed)`) is never called with a fraction. The when-clauses on
//! `initial()` are active during the initialization (spec 8.6): what they assign is part of
//! its solution, found by alternating with the initial equations (`fired_at_initialization`
//! tells the initial event not to assign it again). Initial equations beyond the unknowns
//! (`InitSystem::redundant`, the tape's last outputs) must hold at the solution.

use nalgebra::{DMatrix, DVector};

use super::compile::ActionLayout;
use super::system::{EvalFailure, System};
use crate::symbolic::Mode;

/// How often the initial equations and the when-clauses on `initial()` alternate before
/// the initialization counts as not converging.
const MAX_WHEN_ROUNDS: usize = 20;

pub fn initialize(sys: &mut System, t: f64) -> Result<(), EvalFailure> {
    let n = sys.n();
    let parameters: Vec<bool> = {
        let mut p = vec![false; n];
        sys.model
            .parameters
            .iter()
            .for_each(|(s, _)| p[*s as usize] = true);
        p
    };
    for v in (0..n).filter(|v| !parameters[*v]) {
        sys.values[v] = sys.model.start[v];
        sys.values[2 * n + v] = sys.model.start[v];
    }
    sys.initial = true;
    sys.fired_at_initialization.clear();
    let n_eq = sys.model.initial.outputs();
    let free: Vec<u32> = sys.model.init_unknowns.iter().copied().take(n_eq).collect();
    solve_with_initial_whens(sys, t, &free, n_eq)?;
    check_redundant(sys, t, free.len(), n_eq)?;
    // The discrete tape's delays (in asserts, when-conditions) read their inputs too, so
    // that their history starts at the input's start value, as the equations' do.
    sys.evaluate_discrete(t, Mode::Event, None)?;
    sys.delays.record(t);
    Ok(())
}

/// Relative to the largest magnitude of the values, how far an extra initial equation may
/// miss (rounding of the solution the others determine) and still count as holding.
const REDUNDANT_TOLERANCE: f64 = 1e-8;

/// The initial equations past the first `n_free` (as many as there are unknowns) restate
/// what those determine (`InitSystem::redundant`): each must hold at their solution (spec
/// 8.6), within [`REDUNDANT_TOLERANCE`] of the values' magnitude, else the initialization
/// is inconsistent.
fn check_redundant(
    sys: &mut System,
    t: f64,
    n_free: usize,
    n_eq: usize,
) -> Result<(), EvalFailure> {
    if n_eq <= n_free {
        return Ok(());
    }
    sys.evaluate(t, Mode::Event)?;
    let mut r = vec![0.0; n_eq];
    sys.initial_residuals(t, &mut r)?;
    let n = sys.n();
    let magnitude = (sys.values[..n].iter())
        .filter(|v| v.is_finite())
        .fold(1.0f64, |a, v| a.max(v.abs()));
    let bad: Vec<usize> = (n_free..n_eq)
        .filter(|k| r[*k].is_nan() || r[*k].abs() > REDUNDANT_TOLERANCE * magnitude)
        .collect();
    if bad.is_empty() {
        return Ok(());
    }
    Err(EvalFailure::InconsistentInit {
        residuals: bad.iter().map(|k| r[*k]).collect(),
        equations: bad,
    })
}

/// The when-clauses on `initial()` hold during the initialization (spec 8.6): their
/// equations join the initial equations', so an initial equation reads what they assign.
/// Solved by alternation: the initial equations with the assigned values held, then the
/// clauses evaluated at that solution, until the assigned values no longer change (a
/// clause reading what the initial equations determine, those reading what it assigns).
fn solve_with_initial_whens(
    sys: &mut System,
    t: f64,
    free: &[u32],
    n_eq: usize,
) -> Result<(), EvalFailure> {
    let parts = parts(sys, free);
    for _ in 0..MAX_WHEN_ROUNDS {
        let result = parts.iter().try_for_each(|p| solve(sys, t, p, n_eq));
        sys.delays.fixed_outputs = None;
        result?;
        if !fire_initial_whens(sys, t)? {
            return Ok(());
        }
    }
    Err(EvalFailure::Newton {
        segment: usize::MAX,
        equations: Vec::new(),
        residual: f64::NAN,
    })
}

/// Assigns what the when-clauses active at the initialization compute, at the values
/// last solved; records them as fired (the initial event does not assign them again, so
/// `x = pre(x) + 1` counts once). Whether any assigned value changed.
fn fire_initial_whens(sys: &mut System, t: f64) -> Result<bool, EvalFailure> {
    sys.evaluate(t, Mode::Event)?;
    sys.evaluate_discrete(t, Mode::Event, None)?;
    let whens = sys.model.whens.clone();
    let mut changed = false;
    for (c, branches) in whens.iter().enumerate() {
        let active = branches
            .iter()
            .position(|b| b.fires_at_start && sys.discrete_outputs[b.condition as usize] != 0.0);
        let Some(b) = active else { continue };
        if !sys.fired_at_initialization.contains(&(c, b)) {
            sys.fired_at_initialization.push((c, b));
        }
        let assigns: Vec<(usize, usize)> = (branches[b].actions.iter())
            .filter_map(|a| match a {
                ActionLayout::Assign { slot, output } => Some((*slot as usize, *output as usize)),
                _ => None,
            })
            .collect();
        let before: Vec<u64> = assigns.iter().map(|a| sys.values[a.0].to_bits()).collect();
        super::events::settle_assignments(sys, &branches[b].actions, t);
        for (k, &(slot, output)) in assigns.iter().enumerate() {
            sys.values[slot] = sys.discrete_outputs[output];
            changed |= sys.values[slot].to_bits() != before[k];
        }
    }
    Ok(changed)
}

/// A part of the initialization that one damped Newton iteration solves: the unknowns
/// at these slots, the initial equations at these rows (outputs of the initial tape),
/// and, when `delays`, the delays' outputs with their equations `output = input`.
struct Part {
    slots: Vec<u32>,
    rows: Vec<usize>,
    delays: bool,
    /// `Some(s)`: one equation `s*u + g = 0` for one unknown (`InitBlock::explicit`).
    explicit: Option<i8>,
    /// Per slot: whether it takes integer values only.
    integral: Vec<bool>,
}

/// The parts in the order they are solved: every block of the initialization
/// (`init_blocks`) from the values of the blocks before it, or, when the model has delays
/// (their outputs close a loop the structure does not see), all of it at once.
fn parts(sys: &System, free: &[u32]) -> Vec<Part> {
    let blocks = &sys.model.init_blocks;
    let sorted = blocks.iter().map(|b| b.unknowns.len()).sum::<usize>() == free.len();
    if !sys.delays.is_empty() || blocks.is_empty() || !sorted {
        let mut integral = vec![false; free.len()];
        for b in blocks {
            for (u, x) in b.unknowns.iter().zip(&b.integral) {
                if let Some(slot) = integral.get_mut(*u as usize) {
                    *slot = *x;
                }
            }
        }
        return vec![Part {
            slots: free.to_vec(),
            rows: (0..free.len()).collect(),
            delays: true,
            explicit: None,
            integral,
        }];
    }
    (blocks.iter())
        .map(|b| Part {
            slots: b.unknowns.iter().map(|u| free[*u as usize]).collect(),
            rows: b.equations.iter().map(|e| *e as usize).collect(),
            delays: false,
            explicit: b.explicit,
            integral: b.integral.clone(),
        })
        .collect()
}

/// Relative to its value, how far an assignment's residual may stay from zero (rounding
/// of `f`'s evaluation) and still count as done; beyond, the block is solved by Newton.
const ASSIGNMENT_TOLERANCE: f64 = 1e-12;

/// Evaluates an explicit part `s*u + g = 0` (`g` free of `u`): `u <- u - s*r(u)`, which is
/// `-s*g` to the rounding of `u`'s old magnitude, and once more from there, where the
/// subtraction is exact (Sterbenz). Whether it is done: not if the residual stays (an
/// equation that reads `u` where the structure did not see it), left to Newton.
fn assign(
    sys: &mut System,
    t: f64,
    part: &Part,
    sign: i8,
    n_eq: usize,
) -> Result<bool, EvalFailure> {
    let mut z = [sys.values[part.slots[0] as usize]];
    let mut r = [0.0];
    residuals(sys, t, part, &z, n_eq, &mut r)?;
    for _ in 0..2 {
        if r[0] == 0.0 || !r[0].is_finite() {
            break;
        }
        z[0] -= f64::from(sign) * r[0];
        if part.integral[0] {
            z[0] = z[0].round();
        }
        residuals(sys, t, part, &z, n_eq, &mut r)?;
    }
    if r[0].is_nan() {
        return Err(EvalFailure::Newton {
            segment: usize::MAX,
            equations: Vec::new(),
            residual: r[0],
        });
    }
    Ok(r[0].abs() <= ASSIGNMENT_TOLERANCE * z[0].abs().max(1.0))
}

/// Residuals of `part` for its unknowns `z` (its slots, then the delay outputs).
fn residuals(
    sys: &mut System,
    t: f64,
    part: &Part,
    z: &[f64],
    n_eq: usize,
    out: &mut [f64],
) -> Result<(), EvalFailure> {
    for (i, s) in part.slots.iter().enumerate() {
        sys.values[*s as usize] = z[i];
    }
    // An inactive when-clause reads `v = pre(v)` (spec 8.6): `pre(v)` is the same unknown.
    let n = sys.n();
    for &v in &sys.model.init_discrete {
        sys.values[2 * n + v as usize] = sys.values[v as usize];
    }
    let delays = &z[part.slots.len()..];
    if !delays.is_empty() {
        sys.delays.fixed_outputs = Some(delays.to_vec());
    }
    // Twice: the delays' inputs are read in the second pass, after everything is computed.
    sys.evaluate(t, Mode::Event)?;
    sys.evaluate(t, Mode::Event)?;
    let mut init = vec![0.0; n_eq];
    sys.initial_residuals(t, &mut init)?;
    for (k, row) in part.rows.iter().enumerate() {
        out[k] = init[*row];
    }
    for (k, y) in delays.iter().enumerate() {
        out[part.slots.len() + k] = y - sys.delays.inputs[k];
    }
    Ok(())
}

fn solve(sys: &mut System, t: f64, part: &Part, n_eq: usize) -> Result<(), EvalFailure> {
    if let Some(sign) = part.explicit
        && assign(sys, t, part, sign, n_eq)?
    {
        return Ok(());
    }
    let mut z: Vec<f64> = part.slots.iter().map(|s| sys.values[*s as usize]).collect();
    // Twice: a delay's input may be read before the variables it depends on are computed.
    sys.evaluate(t, Mode::Event)?;
    sys.evaluate(t, Mode::Event)?;
    if part.delays {
        z.extend_from_slice(&sys.delays.inputs);
    }
    let m = z.len();
    let mut r = vec![0.0; m];
    residuals(sys, t, part, &z, n_eq, &mut r)?;
    // The merit of a step is the largest residual in the units of its equation's own
    // sensitivity, fixed at the start: an equation of rates (1e5 1/s) next to one of
    // ratios (1) would otherwise steer the line search alone.
    let mut weights: Option<Vec<f64>> = None;
    for _ in 0..50 {
        if m == 0 || r.iter().all(|v| *v == 0.0) {
            return Ok(());
        }
        let j = jacobian(sys, t, part, &z, n_eq, &r)?;
        let w = weights.get_or_insert_with(|| row_weights(&j));
        let norm = weighted_norm(&r, w);
        let Some(step) = j.lu().solve(&DVector::from_column_slice(&r)) else {
            break;
        };
        let before = z.clone();
        let mut lambda = 1.0;
        loop {
            for i in 0..m {
                z[i] = before[i] - lambda * step[i];
                // An integer unknown takes its full step, rounded: halved, it would stall.
                if part.integral.get(i) == Some(&true) {
                    z[i] = (before[i] - step[i]).round();
                }
            }
            residuals(sys, t, part, &z, n_eq, &mut r)?;
            let new_norm = weighted_norm(&r, w);
            if new_norm <= (1.0 - 0.1 * lambda) * norm || lambda < 1e-4 {
                break;
            }
            lambda *= 0.5;
        }
        if (0..m).all(|i| (z[i] - before[i]).abs() <= 1e-12 * before[i].abs().max(1e-300) + 1e-300)
        {
            return Ok(());
        }
    }
    let residual = r.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    if residual <= 1e-9 {
        return Ok(());
    }
    Err(EvalFailure::Newton {
        segment: usize::MAX,
        equations: Vec::new(),
        residual,
    })
}

/// Per equation, one over its largest sensitivity to an unknown (1 for an equation that
/// depends on none, or whose sensitivity is not finite): the residual in units of a step.
fn row_weights(j: &DMatrix<f64>) -> Vec<f64> {
    (0..j.nrows())
        .map(|row| {
            let most = j.row(row).iter().fold(0.0f64, |a, v| a.max(v.abs()));
            if most > 0.0 && most.is_finite() {
                1.0 / most
            } else {
                1.0
            }
        })
        .collect()
}

/// The largest weighted residual (NaN counts as infinite: a step into it is refused).
fn weighted_norm(r: &[f64], w: &[f64]) -> f64 {
    r.iter().zip(w).fold(0.0f64, |a, (v, w)| {
        if v.is_nan() {
            f64::INFINITY
        } else {
            a.max((v * w).abs())
        }
    })
}

fn jacobian(
    sys: &mut System,
    t: f64,
    part: &Part,
    z: &[f64],
    n_eq: usize,
    r: &[f64],
) -> Result<DMatrix<f64>, EvalFailure> {
    let m = z.len();
    let mut j = DMatrix::zeros(m, m);
    let mut zp = z.to_vec();
    let mut rp = vec![0.0; m];
    // The step is relative to the unknowns' own scale: a delay output that starts at 0 next
    // to pressures of 1e7 Pa needs a step far above 1e-13.
    let scale = z.iter().fold(1e-6f64, |a, v| a.max(1e-3 * v.abs()));
    for c in 0..m {
        // An integer unknown is stepped by 1: a function of it takes no fraction.
        let h = if part.integral.get(c) == Some(&true) {
            1.0
        } else {
            1e-7 * z[c].abs().max(scale)
        };
        zp[c] = z[c] + h;
        residuals(sys, t, part, &zp, n_eq, &mut rp)?;
        for row in 0..m {
            j[(row, c)] = (rp[row] - r[row]) / h;
        }
        zp[c] = z[c];
    }
    residuals(sys, t, part, z, n_eq, &mut rp)?;
    Ok(j)
}
