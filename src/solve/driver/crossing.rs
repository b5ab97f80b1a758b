//! Locating zero crossings inside an accepted step: reads the root values at the step's
//! two ends and the solver's interpolant; changes nothing (the caller rewinds the solver).
//!
//! A root "changes" between two points when its sign flips, when it arrives at exactly zero,
//! or when it leaves exactly zero (a velocity held at `v = 0` while stuck that starts to move:
//! the relation `v < 0` may switch although no sign flipped). The earliest change is located
//! by the Illinois variant of regula falsi on the roots that change, with bisection whenever
//! the secant estimate stalls, to `tol`; the point returned is the upper end of the bracket,
//! where the change has happened.

use super::stepping::Eqn;
use super::*;

/// How a root differs between two points `a` and `b` (in time order).
pub(super) fn changes(a: f64, b: f64) -> bool {
    a * b < 0.0 || ((a == 0.0) != (b == 0.0))
}

/// The secant estimate of the earliest zero of the changing roots in `[lo, hi]`, kept a
/// tenth of the bracket away from its ends (so a stalled side still shrinks).
fn estimate(lo: f64, hi: f64, g_lo: &[f64], g_hi: &[f64], changing: &[usize], w: [f64; 2]) -> f64 {
    let mut t = hi;
    for &i in changing {
        let (a, b) = (w[0] * g_lo[i], w[1] * g_hi[i]);
        let guess = if a * b < 0.0 {
            hi - (hi - lo) * b / (b - a)
        } else {
            0.5 * (lo + hi)
        };
        t = t.min(guess);
    }
    let margin = 0.1 * (hi - lo);
    t.clamp(lo + margin, hi - margin)
}

impl<Mo: OdeModel> Run<'_, Mo> {
    /// The roots that change between the last accepted point and `(t1, g1)`, or `None`.
    pub(super) fn changed_roots(&self, g1: &[f64]) -> Vec<usize> {
        (0..g1.len())
            .filter(|&i| changes(self.g_prev[i], g1[i]))
            .collect()
    }

    /// The earliest time in `(t0, t1]` where a root changes, given that some do at `t1`.
    pub(super) fn bracket_crossing<'a, M, S>(
        &self,
        solver: &S,
        t0: f64,
        t1: f64,
        g1: Vec<f64>,
        changing: Vec<usize>,
    ) -> Result<f64, SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        let ends = ((t0, self.g_prev.clone()), (t1, g1));
        bracket(ends, changing, self.crossing_tol(t1), |t| {
            let x = self.interpolate(solver, t)?;
            Ok(self.roots(t, &x))
        })
    }

    pub(super) fn crossing_tol(&self, t: f64) -> f64 {
        self.grid.tol.max(8.0 * f64::EPSILON * t.abs().max(1.0))
    }
}

type End = (f64, Vec<f64>);

/// The earliest time in `(lo, hi]` where one of the roots changes (as [`changes`] says),
/// to `tol`, given that `changing` do between the two ends; `roots_at` evaluates the roots
/// at a time inside.
pub(super) fn bracket(
    ends: (End, End),
    mut changing: Vec<usize>,
    tol: f64,
    mut roots_at: impl FnMut(f64) -> Result<Vec<f64>, SolveError>,
) -> Result<f64, SolveError> {
    let ((mut lo, mut g_lo), (mut hi, mut g_hi)) = ends;
    let mut weights = [1.0, 1.0];
    let mut last_side = 0i8;
    for _ in 0..200 {
        if hi - lo <= tol {
            break;
        }
        let tm = estimate(lo, hi, &g_lo, &g_hi, &changing, weights);
        let gm = roots_at(tm)?;
        let early: Vec<usize> = (0..gm.len()).filter(|&i| changes(g_lo[i], gm[i])).collect();
        // Illinois: a side kept twice in a row has its weight halved, so the secant moves.
        if early.is_empty() {
            (lo, g_lo) = (tm, gm);
            weights = [
                1.0,
                if last_side == -1 {
                    0.5 * weights[1]
                } else {
                    1.0
                },
            ];
            last_side = -1;
        } else {
            (hi, g_hi, changing) = (tm, gm, early);
            weights = [
                if last_side == 1 {
                    0.5 * weights[0]
                } else {
                    1.0
                },
                1.0,
            ];
            last_side = 1;
        }
    }
    Ok(hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_earliest_of_two_crossings() {
        // g0 = t - 0.3 and g1 = 0.7 - t both change in (0, 1]: the first at 0.3.
        let f = |t: f64| vec![t - 0.3, 0.7 - t];
        let ends = ((0.0, f(0.0)), (1.0, vec![0.7, -0.3]));
        let t = bracket(ends, vec![0, 1], 1e-12, |t| Ok(f(t))).unwrap();
        assert!((t - 0.3).abs() < 1e-11 && t >= 0.3, "{t}");
    }

    #[test]
    fn a_root_leaving_zero_is_a_change_but_resting_at_zero_is_not() {
        assert!(changes(0.0, -1e-300));
        assert!(changes(1.0, 0.0));
        assert!(!changes(0.0, 0.0));
        assert!(!changes(2.0, 1.0));
    }

    #[test]
    fn a_crossing_next_to_a_root_resting_at_zero_is_found() {
        // root 0 rests at 0 (a stuck velocity), root 1 crosses at 0.61.
        let f = |t: f64| vec![0.0, t - 0.61];
        let ends = ((0.0, f(0.0)), (1.0, f(1.0)));
        let t = bracket(ends, vec![1], 1e-12, |t| Ok(f(t))).unwrap();
        assert!((t - 0.61).abs() < 1e-11, "{t}");
    }
}
