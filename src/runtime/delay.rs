//! Histories of `delay(expr, T)`: reads the inputs the tapes pass while evaluating, keeps
//! one (time, value) list per delay, recorded at accepted steps, and answers `expr(t - T)`
//! by monotone cubic (PCHIP) interpolation: once continuously differentiable between the
//! records, never overshooting them, exact for straight lines. Linear interpolation would
//! put a kink at every past step into the delayed signal, which a higher-order integrator
//! sees as an error and answers with smaller steps, which put more kinks into the history
//! (a wave line ran 10x more steps than the same circuit without it). A jump recorded at an
//! event (two records at one time) stays a jump: no slope reaches across it. Before the start time plus T the answer is the input at the
//! start time (Modelica spec 3.7.4.1). During initialization the outputs can be fixed from
//! outside, so the initial algebraic loop through delays can be solved by Newton.

use crate::symbolic::Tape;

pub struct Delays {
    /// Global index of the first delay of each tape.
    offsets: Vec<usize>,
    history: Vec<Vec<(f64, f64)>>,
    /// The input each delay saw in the last evaluation.
    pub inputs: Vec<f64>,
    /// During initialization: the outputs to return.
    pub fixed_outputs: Option<Vec<f64>>,
    /// At a jump recorded in the history (two entries at one time), answer the value after
    /// it: set while an event computes its right limit, so a jump comes out of the line at
    /// exactly one delay time later.
    pub right_limit: bool,
    /// The last event instant: evaluations at it (the restart after the event) take the
    /// right limit of a jump arriving there, evaluations before it (the step that ends on
    /// it) the left limit, whatever rounding did to `t - T`.
    pub event_time: f64,
}

impl Delays {
    pub fn new(tapes: &[&Tape]) -> Delays {
        let mut offsets = Vec::new();
        let mut total = 0;
        for t in tapes {
            offsets.push(total);
            total += t.delays().len();
        }
        Delays {
            offsets,
            history: vec![Vec::new(); total],
            inputs: vec![0.0; total],
            fixed_outputs: None,
            right_limit: false,
            event_time: f64::NEG_INFINITY,
        }
    }

    pub fn len(&self) -> usize {
        self.inputs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.inputs.is_empty()
    }

    /// The delayed value for delay `k` of tape `tape` at time `t`.
    pub fn value(&mut self, tape: usize, k: u32, input: f64, t: f64, delay_time: f64) -> f64 {
        let g = self.offsets[tape] + k as usize;
        self.inputs[g] = input;
        if let Some(fixed) = &self.fixed_outputs {
            return fixed[g];
        }
        if delay_time <= 0.0 {
            return input; // delay(x, 0) = x
        }
        let h = &self.history[g];
        let Some(&(t0, v0)) = h.first() else {
            return input;
        };
        let tq = t - delay_time.max(0.0);
        if tq <= t0 {
            return v0;
        }
        // A jump recorded at tj arrives at tj + T, an instant the solver lands on; t - T
        // there is tj only up to rounding, so records within `tol` of tq count as at tq.
        let tol = 1e-12 * (t.abs() + delay_time);
        let right = self.right_limit || (t - self.event_time).abs() <= tol;
        let i = h.partition_point(|(ti, _)| {
            if right {
                *ti <= tq + tol
            } else {
                *ti < tq - tol
            }
        });
        if i >= h.len() {
            return h[h.len() - 1].1;
        }
        if i == 0 {
            return v0;
        }
        let ((ta, va), (tb, vb)) = (h[i - 1], h[i]);
        if tb <= ta {
            return if right { vb } else { va };
        }
        hermite(h, i - 1, tq)
    }

    /// Appends the current inputs at time `t` (non-decreasing).
    pub fn record(&mut self, t: f64) {
        for (h, &x) in self.history.iter_mut().zip(&self.inputs) {
            if h.last().is_some_and(|(tl, _)| *tl > t) {
                continue;
            }
            h.push((t, x));
        }
    }
}

/// The cubic Hermite interpolant of the records `h[a]` and `h[a + 1]` (a gap of positive
/// length) at `tq`, with the slopes of [`slope`].
fn hermite(h: &[(f64, f64)], a: usize, tq: f64) -> f64 {
    let ((ta, va), (tb, vb)) = (h[a], h[a + 1]);
    let length = tb - ta;
    let s = ((tq - ta) / length).clamp(0.0, 1.0);
    let (ma, mb) = (slope(h, a), slope(h, a + 1));
    let (s2, s3) = (s * s, s * s * s);
    // Written as va + ... so that a constant history gives back exactly its value.
    va + (3.0 * s2 - 2.0 * s3) * (vb - va) + length * ((s3 - 2.0 * s2 + s) * ma + (s3 - s2) * mb)
}

/// The slope at record `k` (Fritsch-Butland, as in PCHIP): the weighted harmonic mean of the
/// secants on either side, 0 where they differ in sign (an extremum stays at the record),
/// the one secant where the other side is a jump or the end of the history.
fn slope(h: &[(f64, f64)], k: usize) -> f64 {
    let (tk, vk) = h[k];
    let left = k
        .checked_sub(1)
        .map(|j| h[j])
        .filter(|(t, _)| *t < tk)
        .map(|(t, v)| (tk - t, (vk - v) / (tk - t)));
    let right = h
        .get(k + 1)
        .filter(|(t, _)| *t > tk)
        .map(|(t, v)| (t - tk, (v - vk) / (t - tk)));
    match (left, right) {
        (Some((h0, d0)), Some((h1, d1))) => {
            if d0 * d1 <= 0.0 {
                return 0.0;
            }
            let (w0, w1) = (2.0 * h1 + h0, h1 + 2.0 * h0);
            (w0 + w1) / (w0 / d0 + w1 / d1)
        }
        (Some((_, d)), None) | (None, Some((_, d))) => d,
        (None, None) => 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_between_records_and_holds_the_start_value() {
        let mut d = Delays {
            offsets: vec![0],
            history: vec![Vec::new()],
            inputs: vec![0.0],
            fixed_outputs: None,
            right_limit: false,
            event_time: f64::NEG_INFINITY,
        };
        // Empty history: the current input (the initial loop).
        assert_eq!(d.value(0, 0, 5.0, 0.0, 1.0), 5.0);
        d.record(0.0);
        d.inputs[0] = 10.0;
        d.record(2.0);
        assert_eq!(d.value(0, 0, 0.0, 0.5, 1.0), 5.0); // before start + T
        assert!((d.value(0, 0, 0.0, 2.0, 1.0) - 7.5).abs() < 1e-12);
        assert_eq!(d.value(0, 0, 0.0, 9.0, 1.0), 10.0); // past the last record: held
    }

    #[test]
    fn a_recorded_jump_has_a_left_and_a_right_value() {
        let mut d = Delays {
            offsets: vec![0],
            history: vec![Vec::new()],
            inputs: vec![1.0],
            fixed_outputs: None,
            right_limit: false,
            event_time: f64::NEG_INFINITY,
        };
        d.record(0.0);
        d.record(1.0);
        d.inputs[0] = 2.0;
        d.record(1.0);
        d.record(3.0);
        assert_eq!(d.value(0, 0, 0.0, 1.5, 0.5), 1.0);
        d.right_limit = true;
        assert_eq!(d.value(0, 0, 0.0, 1.5, 0.5), 2.0);
        assert_eq!(d.value(0, 0, 0.0, 1.5 + 1e-9, 0.5), 2.0);
    }

    fn history(points: &[(f64, f64)]) -> Delays {
        Delays {
            offsets: vec![0],
            history: vec![points.to_vec()],
            inputs: vec![0.0],
            fixed_outputs: None,
            right_limit: false,
            event_time: f64::NEG_INFINITY,
        }
    }

    #[test]
    fn a_smooth_history_is_interpolated_to_third_order_without_overshoot() {
        // sin on an uneven grid (steps 0.03 to 0.07), away from its extremum (PCHIP is
        // second order there by design, keeping the curve between the records): the
        // cubic's error is several times below the chord's, measured on the same points.
        let points: Vec<(f64, f64)> = (0..40)
            .map(|i| {
                let t = 0.05 * i as f64 + 0.01 * ((i * 7) % 3) as f64;
                (t, t.sin())
            })
            .collect();
        let mut d = history(&points);
        let (mut cubic, mut chord) = (0.0_f64, 0.0_f64);
        for j in 0..300 {
            let tq = 0.1 + 0.004 * j as f64;
            cubic = cubic.max((d.value(0, 0, 0.0, tq + 1.0, 1.0) - tq.sin()).abs());
            let b = points.partition_point(|(t, _)| *t <= tq);
            let ((ta, va), (tb, vb)) = (points[b - 1], points[b]);
            let line = va + (vb - va) * (tq - ta) / (tb - ta);
            chord = chord.max((line - tq.sin()).abs());
        }
        assert!(cubic < chord / 5.0, "cubic {cubic} vs chord {chord}");
        // A step: the values stay between the records around it.
        let mut d = history(&[(0.0, 0.0), (1.0, 0.0), (1.1, 1.0), (2.0, 1.0), (3.0, 1.0)]);
        for j in 0..=300 {
            let v = d.value(0, 0, 0.0, 1.0 + 0.01 * j as f64, 1.0);
            assert!(
                (0.0..=1.0).contains(&v),
                "overshoot {v} at {}",
                0.01 * j as f64
            );
        }
    }

    #[test]
    fn no_slope_reaches_across_a_recorded_jump() {
        // Records 0 -> 1 linear, jump to 5 at t = 1, then constant: left of the jump the
        // line, right of it the constant, exactly.
        let mut d = history(&[
            (0.0, 0.0),
            (0.5, 0.5),
            (1.0, 1.0),
            (1.0, 5.0),
            (1.5, 5.0),
            (2.0, 5.0),
        ]);
        for j in 1..10 {
            let tq = 0.5 + 0.05 * j as f64;
            let v = d.value(0, 0, 0.0, tq + 1.0, 1.0);
            assert!((v - tq).abs() < 1e-12, "left of the jump: {v} at {tq}");
            let v = d.value(0, 0, 0.0, tq + 1.5, 1.0);
            assert_eq!(v, 5.0, "right of the jump at {}", tq + 0.5);
        }
    }
}
