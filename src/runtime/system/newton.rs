//! Newton's method on the torn blocks of the continuous system: reads a segment's tape,
//! its tearing slots and its exact Jacobian (forward-mode tangents); writes the tearing
//! values (and the slots the segment assigns) at the solution. A singular Jacobian (two
//! friction elements both stuck: the torque between them is not determined) gets the
//! least-squares step of least norm, computed by SVD only when LU finds a zero pivot.

use nalgebra::{DMatrix, DVector};

use super::{EvalFailure, ROUNDING_FLOOR_STEP, System};
use crate::symbolic::Mode;

/// The iterations the SVD of a singular Jacobian may take (nalgebra's default, 0, is
/// unbounded) per column.
const SVD_ITERATIONS_PER_COLUMN: usize = 100;

impl System {
    /// Whether every residual of segment `i` (as last evaluated) is within the rounding of
    /// its tearing values: `|r_i| <= 8 eps sum_j |J_ij| max(|z_j|, nominal_j)`, what moving
    /// each `z_j` by 8 units in its last place (of its magnitude, or its nominal value near
    /// zero) can change `r_i` by. Such an iterate cannot be told from the solution in
    /// floating point, whatever Newton's step says: with two friction elements both stuck
    /// the loop's Jacobian is singular (its solution is not unique) and the step is
    /// meaningless, but a residual of 4.4e-16 on torques of order 1 is a solution.
    fn residuals_at_rounding(&mut self, i: usize, t: f64) -> Result<bool, EvalFailure> {
        let tear = self.model.segments[i].tear_slots.clone();
        let r: Vec<f64> = self.outputs[..tear.len()].to_vec();
        let j = self.block_jacobian(i, t)?;
        let n = self.n();
        let size = |s: u32| {
            let v = self.values[s as usize].abs();
            v.max(self.model.nominal[s as usize % n])
        };
        let sizes: Vec<f64> = tear.iter().map(|&s| size(s)).collect();
        Ok(r.iter().enumerate().all(|(row, ri)| {
            let scale: f64 = (0..tear.len()).map(|c| j[(row, c)].abs() * sizes[c]).sum();
            ri.abs() <= 8.0 * f64::EPSILON * scale
        }))
    }

    /// Sets the Boolean, Integer and enumeration tearing values of segment `i` to their
    /// full Newton step (`before - step`), rounded to integers. Newton leaves them off by
    /// rounding (a Boolean at 4.5e-13), and a tape reads every nonzero value as true:
    /// `locked = not startForward` would be false with `startForward` at 4.5e-13. Their
    /// residuals (`b = relation`) are exact at integers, and a damped step would stop
    /// them halfway, or (rounded) never let them change.
    fn round_integral_tears(&mut self, i: usize, before: &[f64], step: &DVector<f64>) {
        let tear = &self.model.segments[i].tear_slots;
        for (c, &slot) in tear.iter().enumerate() {
            if self.integral_tears[i].contains(&slot) {
                self.values[slot as usize] = (before[c] - step[c]).round();
            }
        }
    }

    /// The first residual of the segment last run (of a loop with one tearing variable).
    pub(in crate::runtime) fn first_residual(&self) -> f64 {
        self.outputs[0]
    }

    fn residual_norm(&self, k: usize) -> f64 {
        self.outputs[..k].iter().fold(0.0, |m, r| {
            if r.is_nan() {
                f64::INFINITY
            } else {
                m.max(r.abs())
            }
        })
    }

    /// Newton's method on segment `i` with its relations as they are (after the first pass,
    /// which in event mode sets them from the starting values), from the tearing values it
    /// has; failing, once more from the branch kept at the last accepted point. A failure
    /// leaves the tearing values it started from: a failed trial (a step too long) would
    /// otherwise leave its last iterate where the shorter retry starts.
    pub(in crate::runtime) fn newton_held(
        &mut self,
        i: usize,
        t: f64,
        mode: Mode,
    ) -> Result<(), EvalFailure> {
        let tear = self.model.segments[i].tear_slots.clone();
        let start: Vec<f64> = tear.iter().map(|&s| self.values[s as usize]).collect();
        let Err(failure) = self.newton_iterate(i, t, mode) else {
            return Ok(());
        };
        if let Some(branch) = self.branch_of(i).filter(|b| *b != start) {
            self.set_tears(i, &branch);
            if self.newton_iterate(i, t, mode).is_ok() {
                return Ok(());
            }
        }
        self.set_tears(i, &start);
        Err(failure)
    }

    /// The tearing values of segment `i` in the branch kept at the last accepted point.
    fn branch_of(&self, i: usize) -> Option<Vec<f64>> {
        let segments = &self.model.segments;
        let offset: usize = segments[..i].iter().map(|s| s.tear_slots.len()).sum();
        let k = segments[i].tear_slots.len();
        self.branch.get(offset..offset + k).map(<[f64]>::to_vec)
    }

    fn set_tears(&mut self, i: usize, z: &[f64]) {
        for (&s, &x) in self.model.segments[i].tear_slots.iter().zip(z) {
            self.values[s as usize] = x;
        }
    }

    /// [`System::newton_held`] from the tearing values as they are.
    fn newton_iterate(&mut self, i: usize, t: f64, mode: Mode) -> Result<(), EvalFailure> {
        let tear = self.model.segments[i].tear_slots.clone();
        let k = tear.len();
        self.run_segment(i, t, mode, None)?;
        let mut norm = self.residual_norm(k);
        for _ in 0..60 {
            if norm == 0.0 {
                return Ok(());
            }
            let j = self.block_jacobian(i, t)?;
            let r = DVector::from_column_slice(&self.outputs[..k]);
            let Some(step) = newton_step(j, &r) else {
                break;
            };
            let before: Vec<f64> = tear.iter().map(|s| self.values[*s as usize]).collect();
            let mut lambda = 1.0;
            for _ in 0..12 {
                for (c, s) in tear.iter().enumerate() {
                    self.values[*s as usize] = before[c] - lambda * step[c];
                }
                self.round_integral_tears(i, &before, &step);
                self.run_segment(i, t, Mode::Continuous, None)?;
                let new_norm = self.residual_norm(k);
                // Sufficient decrease: a full step that only mirrors the iterate to the other
                // side of the root (a square-root law: Newton's 2-cycle) must be damped.
                if new_norm <= (1.0 - 0.1 * lambda) * norm || new_norm == 0.0 || lambda < 1e-3 {
                    norm = new_norm;
                    break;
                }
                lambda *= 0.5;
            }
            let size = self.relative_step(i, &before, step.as_slice());
            // Converged when the Newton step itself is below rounding: a damped step that
            // is tiny only because the line search stalled (at a kink of `min`/`max`,
            // where the loop's branch ends) is no solution. A full step that cannot lower
            // the residual although it moves the iterate by less than 1e-8 of its scale
            // has reached the rounding floor of an ill-conditioned block (a transistor's
            // 1e-12 F capacitances next to its currents): the solution to that accuracy.
            let floor = lambda < 1.0 && size <= ROUNDING_FLOOR_STEP;
            if (size <= 1e-11 || floor) && norm.is_finite() {
                return Ok(());
            }
        }
        if norm.is_finite() && self.residuals_at_rounding(i, t)? {
            return Ok(());
        }
        if k == 1 && crate::runtime::fold::bracketed(self, i, t)? {
            return Ok(());
        }
        Err(EvalFailure::Newton {
            segment: i,
            equations: self.model.segments[i].equations.clone(),
            residual: norm,
        })
    }

    /// The largest Newton step of segment `i`'s tearing variables relative to their scale
    /// (their value before the step, at least their nominal value).
    fn relative_step(&self, i: usize, before: &[f64], step: &[f64]) -> f64 {
        let tear = &self.model.segments[i].tear_slots;
        let n = self.n();
        (tear.iter().enumerate()).fold(0.0, |most, (c, s)| {
            let scale = before[c].abs().max(self.model.nominal[*s as usize % n]);
            most.max(step[c].abs() / scale)
        })
    }
}

/// The Newton step `j \ r`, finite, or `None`. Where LU finds `j` singular, the
/// least-squares step of least norm (singular values below 1e-12 of the largest dropped),
/// which solves a consistent singular loop with one of its solutions (spec 8.4 leaves it
/// to the tool); never for a Jacobian with a NaN or an infinity (LU's step is then not
/// finite either: the iterate is refused, not searched by an SVD that cannot converge).
pub(super) fn newton_step(j: DMatrix<f64>, r: &DVector<f64>) -> Option<DVector<f64>> {
    let finite = |s: &DVector<f64>| s.iter().all(|v| v.is_finite());
    if !j.iter().all(|v| v.is_finite()) || !finite(r) {
        return None;
    }
    let n = j.ncols();
    let lu = j.clone().lu();
    if lu.is_invertible() {
        return lu.solve(r).filter(finite);
    }
    let eps = 5.0 * f64::EPSILON;
    let svd = j.try_svd(true, true, eps, SVD_ITERATIONS_PER_COLUMN * n.max(1))?;
    let cut = 1e-12 * svd.singular_values.max();
    if cut == 0.0 {
        return None;
    }
    svd.solve(r, cut).ok().filter(finite)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_regular_step_is_lus_and_a_singular_one_has_least_norm() {
        let j = DMatrix::from_row_slice(2, 2, &[2.0, 0.0, 0.0, 4.0]);
        let r = DVector::from_column_slice(&[2.0, 2.0]);
        assert_eq!(newton_step(j, &r).unwrap().as_slice(), &[1.0, 0.5]);
        // Two unknowns in series, one equation twice: x + y = 2 has the least-norm
        // solution x = y = 1.
        let j = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0]);
        let r = DVector::from_column_slice(&[2.0, 2.0]);
        let step = newton_step(j, &r).unwrap();
        assert!(
            (step[0] - 1.0).abs() < 1e-12 && (step[1] - 1.0).abs() < 1e-12,
            "{step}"
        );
    }

    #[test]
    fn a_jacobian_with_a_nan_gives_no_step() {
        let j = DMatrix::from_row_slice(2, 2, &[f64::NAN, 0.0, 0.0, 1.0]);
        let r = DVector::from_column_slice(&[1.0, 1.0]);
        assert_eq!(newton_step(j, &r), None);
        let zero = DMatrix::zeros(2, 2);
        assert_eq!(newton_step(zero, &r), None);
    }
}
