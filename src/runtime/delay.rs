//! Histories of `delay(expr, T)`: reads the inputs the tapes pass while evaluating, keeps
//! one (time, value) list per delay, recorded at accepted steps, and answers `expr(t - T)`
//! by linear interpolation. Before the start time plus T the answer is the input at the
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
        let fraction = ((tq - ta) / (tb - ta)).clamp(0.0, 1.0);
        va + (vb - va) * fraction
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
}
