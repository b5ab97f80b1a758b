//! A loop with one tearing variable whose damped Newton stalls away from a root: the
//! loop's solution branch ends there (a fold: the Schmitt trigger of the library's
//! `OpAmps` examples, where a saturating OpAmp with positive feedback switches), and the
//! solution the circuit jumps to is elsewhere on the line. Found as the nearest sign
//! change of the residual, by steps doubling outward from the last iterate on both sides,
//! then located by bisection. Reads and writes the tearing variable's slot and the
//! segment's values through [`System::run_segment`]; changes nothing else.

use super::system::{EvalFailure, System};
use crate::symbolic::Mode;

/// A value of the tearing variable and the residual there.
type Point = (f64, f64);

/// How many doublings of the step the search tries on each side (2^80 times the first).
const MAX_DOUBLINGS: usize = 80;
/// How many bisections locate a sign change at most (far below rounding long before).
const MAX_BISECTIONS: usize = 200;

/// The residual of segment `i`'s one tearing variable (slot `slot`) at `x`.
fn residual(sys: &mut System, i: usize, t: f64, slot: usize, x: f64) -> Result<f64, EvalFailure> {
    sys.values[slot] = x;
    sys.run_segment(i, t, Mode::Continuous, None)?;
    Ok(sys.first_residual())
}

/// Solves segment `i` (one tearing variable, starting from its current value) by a sign
/// change of its residual; whether one was found (the segment's values are then those at
/// the root, else at the starting value).
pub(super) fn bracketed(sys: &mut System, i: usize, t: f64) -> Result<bool, EvalFailure> {
    let slot = sys.model.segments[i].tear_slots[0] as usize;
    let x0 = sys.values[slot];
    let f0 = residual(sys, i, t, slot, x0)?;
    let scale = x0.abs().max(sys.model.nominal[slot % sys.n()]);
    let found = if f0.is_finite() && f0 != 0.0 {
        sign_change(sys, i, t, slot, (x0, f0), scale)?
    } else {
        None
    };
    let Some((a, b)) = found else {
        residual(sys, i, t, slot, x0)?;
        return Ok(f0 == 0.0);
    };
    // A sign change across a jump of the residual (an if-expression) is no root.
    let size = a.1.abs().max(b.1.abs());
    let left = bisect(sys, i, t, slot, a, b, scale)?;
    if left.abs() <= 1e-9 * size {
        return Ok(true);
    }
    residual(sys, i, t, slot, x0)?;
    Ok(false)
}

/// The nearest interval (from the start's side to the other side) where the residual
/// changes sign, searching both directions with steps doubling from 1e-6 of `scale`.
fn sign_change(
    sys: &mut System,
    i: usize,
    t: f64,
    slot: usize,
    (x0, f0): Point,
    scale: f64,
) -> Result<Option<(Point, Point)>, EvalFailure> {
    let mut last = [(x0, f0), (x0, f0)];
    let mut open = [true, true];
    let mut h = 1e-6 * scale;
    for _ in 0..MAX_DOUBLINGS {
        for (side, sign) in [(0, 1.0), (1, -1.0)] {
            if !open[side] {
                continue;
            }
            let x = x0 + sign * h;
            let f = residual(sys, i, t, slot, x)?;
            if !f.is_finite() {
                open[side] = false;
            } else if f.signum() != f0.signum() || f == 0.0 {
                return Ok(Some((last[side], (x, f))));
            } else {
                last[side] = (x, f);
            }
        }
        h *= 2.0;
    }
    Ok(None)
}

/// Bisection of `[a, b]` (residuals of opposite signs) down to rounding of `scale`; the
/// residual where it stops (the segment's values are those there).
fn bisect(
    sys: &mut System,
    i: usize,
    t: f64,
    slot: usize,
    (mut a, mut fa): Point,
    (mut b, fb): Point,
    scale: f64,
) -> Result<f64, EvalFailure> {
    if fb == 0.0 {
        return residual(sys, i, t, slot, b);
    }
    let mut fm = fa;
    for _ in 0..MAX_BISECTIONS {
        let m = 0.5 * (a + b);
        fm = residual(sys, i, t, slot, m)?;
        if fm == 0.0 || (b - a).abs() <= 1e-15 * scale.max(m.abs()) {
            break;
        }
        if fm.signum() == fa.signum() {
            (a, fa) = (m, fm);
        } else {
            b = m;
        }
    }
    Ok(fm)
}
