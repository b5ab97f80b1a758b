//! Histories of `delay(expr, T)`: reads the inputs (and, at accepted steps, their time
//! derivatives) the tapes pass while evaluating, keeps one (time, value, slope) list per
//! delay, recorded at accepted steps and events, and answers `expr(t - T)` and its slope by
//! cubic Hermite interpolation. With the exact slope at both records the interpolant is
//! fourth-order accurate, like the integrators' own steps: the error of the delayed signal is
//! not seen by the solver's error estimate (both of its solutions read the same history), so
//! a coarser interpolant made the one-step methods, whose steps are longer, drift from BDF on
//! a wave line (ESDIRK34 at 1e-6: 3.3 bar on the HBC rig, 0.03 bar with these slopes). Where
//! a record has no slope (it could not be computed), the monotone (PCHIP) estimate from the
//! neighbouring records stands in. Linear interpolation would put a kink at every past step
//! into the delayed signal, which a higher-order integrator answers with smaller steps (a
//! wave line ran 10x more steps than the same circuit without it). A jump recorded at an
//! event (two records at one time) stays a jump: no slope reaches across it. Before the
//! start time plus T the answer is the input at the start time (Modelica spec 3.7.4.1).
//! During initialization the outputs can be fixed from outside, so the initial algebraic
//! loop through delays can be solved by Newton. A read starts from where the last read of
//! the same delay fell (a cursor, the search only when time jumps back or far ahead) and a
//! read at the same time as the last one is answered from memory: the same numbers, bit for
//! bit, as a search of the whole history.

use crate::symbolic::Tape;

/// One recorded input: its time, value and time derivative (NaN where not known).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Record {
    t: f64,
    v: f64,
    slope: f64,
}

pub struct Delays {
    /// Global index of the first delay of each tape.
    offsets: Vec<usize>,
    history: Vec<Vec<Record>>,
    /// Per delay: where in its history the last read fell ([`find`] starts there).
    cursors: Vec<usize>,
    /// Per delay: the last value and slope read from its history, and for which query (a
    /// Newton iteration reads the same delay at the same time many times). Cleared when
    /// the histories grow.
    memo: Vec<Memo>,
    /// The input each delay saw in the last evaluation.
    pub inputs: Vec<f64>,
    /// The time derivative of each input, valid at `slopes_at` only (any evaluation after
    /// they were taken makes them stale).
    input_slopes: Vec<f64>,
    slopes_at: f64,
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

/// What a read of a history depends on besides the history.
#[derive(Clone, Copy, Debug)]
struct Query {
    t: f64,
    delay_time: f64,
    right_limit: bool,
    event_time: f64,
}

impl Query {
    fn same(&self, o: &Query) -> bool {
        let bits = |a: f64, b: f64| a.to_bits() == b.to_bits();
        bits(self.t, o.t)
            && bits(self.delay_time, o.delay_time)
            && self.right_limit == o.right_limit
            && bits(self.event_time, o.event_time)
    }
}

/// A delay's last answers from its history (never the current input).
#[derive(Clone, Copy, Debug, Default)]
struct Memo {
    value: Option<(Query, f64)>,
    slope: Option<(Query, f64)>,
}

/// Where `t - T` falls in a delay's history.
enum At {
    /// No history yet, or no delay: the current input.
    Input,
    /// Before the first record or after the last: a constant.
    Held(f64),
    /// On a recorded jump: the record of the side asked for.
    Record(usize),
    /// Between records `a` and `a + 1`.
    Between(usize, f64),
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
            cursors: vec![0; total],
            memo: vec![Memo::default(); total],
            inputs: vec![0.0; total],
            input_slopes: vec![f64::NAN; total],
            slopes_at: f64::NAN,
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
        self.slopes_at = f64::NAN;
        if let Some(fixed) = &self.fixed_outputs {
            return fixed[g];
        }
        let query = self.query(t, delay_time);
        if let Some((q, v)) = self.memo[g].value
            && q.same(&query)
        {
            return v;
        }
        let at = self.locate(g, t, delay_time);
        let h = &self.history[g];
        let v = match at {
            At::Input => return input,
            At::Held(v) => v,
            At::Record(r) => h[r].v,
            At::Between(a, tq) => hermite(h, a, tq),
        };
        self.memo[g].value = Some((query, v));
        v
    }

    /// The time derivative of the delayed value for delay `k` of tape `tape` at time `t`
    /// (for a constant delay time); `d_input` is the time derivative of its input now.
    pub fn slope(&mut self, tape: usize, k: u32, d_input: f64, t: f64, delay_time: f64) -> f64 {
        let g = self.offsets[tape] + k as usize;
        self.input_slopes[g] = d_input;
        if self.fixed_outputs.is_some() {
            return 0.0;
        }
        let query = self.query(t, delay_time);
        if let Some((q, v)) = self.memo[g].slope
            && q.same(&query)
        {
            return v;
        }
        let at = self.locate(g, t, delay_time);
        let h = &self.history[g];
        let v = match at {
            At::Input => return d_input,
            At::Held(_) => 0.0,
            At::Record(r) => slope(h, r),
            At::Between(a, tq) => hermite_slope(h, a, tq),
        };
        self.memo[g].slope = Some((query, v));
        v
    }

    fn query(&self, t: f64, delay_time: f64) -> Query {
        Query {
            t,
            delay_time,
            right_limit: self.right_limit,
            event_time: self.event_time,
        }
    }

    /// The input slopes just computed (by [`Delays::slope`]) belong to time `t`.
    pub fn slopes_taken_at(&mut self, t: f64) {
        self.slopes_at = t;
    }

    fn locate(&mut self, g: usize, t: f64, delay_time: f64) -> At {
        let h = &self.history[g];
        let Some(first) = h.first() else {
            return At::Input;
        };
        if delay_time <= 0.0 {
            return At::Input; // delay(x, 0) = x
        }
        let tq = t - delay_time;
        // A jump recorded at tj arrives at tj + T, an instant the solver lands on; t - T
        // there is tj only up to rounding, so records within `tol` of tq count as at tq.
        let tol = 1e-12 * (t.abs() + delay_time);
        let right = self.right_limit || (t - self.event_time).abs() <= tol;
        // The jump the initial event made (from the initialization's value) arrives at
        // the start time plus T like any other: its right limit there is the value after it.
        if tq < first.t - tol || (tq <= first.t && !right) {
            return At::Held(first.v);
        }
        let i = find(h, self.cursors[g], |r| {
            if right {
                r.t <= tq + tol
            } else {
                r.t < tq - tol
            }
        });
        self.cursors[g] = i;
        if i >= h.len() {
            return At::Held(h[h.len() - 1].v);
        }
        if i == 0 {
            return At::Held(first.v);
        }
        if h[i].t <= h[i - 1].t {
            return At::Record(if right { i } else { i - 1 });
        }
        At::Between(i - 1, tq)
    }

    /// Appends the current inputs at time `t` (non-decreasing), with their slopes if they
    /// were taken at this state.
    pub fn record(&mut self, t: f64) {
        self.memo.fill(Memo::default());
        let slopes_known = self.slopes_at == t;
        for (g, h) in self.history.iter_mut().enumerate() {
            if h.last().is_some_and(|r| r.t > t) {
                continue;
            }
            let slope = if slopes_known {
                self.input_slopes[g]
            } else {
                f64::NAN
            };
            h.push(Record {
                t,
                v: self.inputs[g],
                slope,
            });
        }
    }
}

/// How far [`find`] walks from its cursor before it searches.
const WALK: usize = 4;

/// `h.partition_point(before)` (the first record `before` is false for, `before` true on
/// a prefix of the history), looked for from `cursor`, the previous answer. Between two
/// reads the solver's time moves by a step, a record or two of the history: a short walk
/// from the cursor finds the answer. Further away (a time that jumps back, in a Newton
/// iteration or after a rejected step, or far forward) it is a binary search on the side
/// of the cursor the answer lies. The same index as the search from scratch, always.
fn find(h: &[Record], cursor: usize, before: impl Fn(&Record) -> bool) -> usize {
    let mut i = cursor.min(h.len());
    if i > 0 && !before(&h[i - 1]) {
        for _ in 0..WALK {
            i -= 1;
            if i == 0 || before(&h[i - 1]) {
                return i;
            }
        }
        return h[..i].partition_point(before);
    }
    for _ in 0..WALK {
        if i == h.len() || !before(&h[i]) {
            return i;
        }
        i += 1;
    }
    i + h[i..].partition_point(before)
}

/// The cubic Hermite interpolant of the records `h[a]` and `h[a + 1]` (a gap of positive
/// length) at `tq`, with the slopes of [`slope`].
fn hermite(h: &[Record], a: usize, tq: f64) -> f64 {
    let (ra, rb) = (h[a], h[a + 1]);
    let length = rb.t - ra.t;
    let s = ((tq - ra.t) / length).clamp(0.0, 1.0);
    let (ma, mb) = (slope(h, a), slope(h, a + 1));
    let (s2, s3) = (s * s, s * s * s);
    // Written as va + ... so that a constant history gives back exactly its value.
    ra.v + (3.0 * s2 - 2.0 * s3) * (rb.v - ra.v)
        + length * ((s3 - 2.0 * s2 + s) * ma + (s3 - s2) * mb)
}

/// The time derivative of [`hermite`] at `tq`.
fn hermite_slope(h: &[Record], a: usize, tq: f64) -> f64 {
    let (ra, rb) = (h[a], h[a + 1]);
    let length = rb.t - ra.t;
    let s = ((tq - ra.t) / length).clamp(0.0, 1.0);
    let (ma, mb) = (slope(h, a), slope(h, a + 1));
    6.0 * (s - s * s) * (rb.v - ra.v) / length
        + (3.0 * s * s - 4.0 * s + 1.0) * ma
        + (3.0 * s * s - 2.0 * s) * mb
}

/// The slope at record `k`: the recorded one, or where none was (Fritsch-Butland, as in
/// PCHIP) the weighted harmonic mean of the secants on either side, 0 where they differ in
/// sign (an extremum stays at the record), the one secant where the other side is a jump
/// or the end of the history.
fn slope(h: &[Record], k: usize) -> f64 {
    let rk = h[k];
    if rk.slope.is_finite() {
        return rk.slope;
    }
    let left = k
        .checked_sub(1)
        .map(|j| h[j])
        .filter(|r| r.t < rk.t)
        .map(|r| (rk.t - r.t, (rk.v - r.v) / (rk.t - r.t)));
    let right = h
        .get(k + 1)
        .filter(|r| r.t > rk.t)
        .map(|r| (r.t - rk.t, (r.v - rk.v) / (r.t - rk.t)));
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
        let mut d = one_delay(&[], 0.0);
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
        let mut d = one_delay(&[], 1.0);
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

    #[test]
    fn the_search_from_a_cursor_finds_what_the_search_from_scratch_finds() {
        // Uneven times with jumps (two records at one time), every cursor, queries on,
        // between and outside the records, both sides of a jump.
        let times = [
            0.0, 0.1, 0.1, 0.25, 0.3, 0.3, 0.3, 0.5, 0.9, 1.0, 1.4, 1.4, 2.0,
        ];
        let (mut walked, mut searched) = (0, 0);
        for n in 0..=times.len() {
            let h: Vec<Record> = times[..n]
                .iter()
                .map(|&t| Record {
                    t,
                    v: t,
                    slope: 0.0,
                })
                .collect();
            for q in 0..=44 {
                let tq = -0.1 + 0.05 * q as f64;
                for right in [false, true] {
                    let before = |r: &Record| if right { r.t <= tq } else { r.t < tq };
                    let expected = h.partition_point(before);
                    for cursor in 0..=n + 2 {
                        assert_eq!(
                            find(&h, cursor, before),
                            expected,
                            "n {n} tq {tq} c {cursor}"
                        );
                        if cursor.abs_diff(expected) <= WALK {
                            walked += 1;
                        } else {
                            searched += 1;
                        }
                    }
                }
            }
        }
        assert!(walked > 0 && searched > 0, "{walked} {searched}");
    }

    #[test]
    fn reads_that_move_back_and_forth_give_the_values_of_a_fresh_history() {
        // A history of 200 records (a jump in it); reads move forward like accepted steps,
        // with jumps back like rejected steps and Newton iterations: each value and slope is
        // bit for bit the one a history read for the first time (cursor at 0, nothing
        // remembered) gives, and a second read at the same time (remembered) gives it again.
        let mut d = one_delay(&[], 0.0);
        for i in 0..200 {
            let t = 0.01 * i as f64;
            d.inputs[0] = (3.0 * t).sin() + if i >= 120 { 1.0 } else { 0.0 };
            d.record(t);
            if i == 119 {
                d.inputs[0] += 1.0;
                d.record(t);
            }
        }
        let mut t = 0.3;
        for k in 0..2000 {
            t += if k % 7 == 3 {
                -0.037
            } else {
                0.0009 * (1 + k % 5) as f64
            };
            d.right_limit = k % 11 == 0;
            let carried = (d.value(0, 0, 0.0, t, 0.25), d.slope(0, 0, 0.0, t, 0.25));
            let cursor = std::mem::replace(&mut d.cursors[0], 0);
            d.memo[0] = Memo::default();
            let fresh = (d.value(0, 0, 0.0, t, 0.25), d.slope(0, 0, 0.0, t, 0.25));
            d.cursors[0] = cursor;
            assert_eq!(carried.0.to_bits(), fresh.0.to_bits(), "value at {t}");
            assert_eq!(carried.1.to_bits(), fresh.1.to_bits(), "slope at {t}");
            let again = (d.value(0, 0, 0.0, t, 0.25), d.slope(0, 0, 0.0, t, 0.25));
            assert_eq!(
                again.0.to_bits(),
                fresh.0.to_bits(),
                "remembered value at {t}"
            );
            assert_eq!(
                again.1.to_bits(),
                fresh.1.to_bits(),
                "remembered slope at {t}"
            );
        }
    }

    #[test]
    fn a_read_after_the_history_grew_sees_the_new_record() {
        // Past the last record the value is held; once a later record exists, the same
        // query interpolates towards it (nothing remembered from before survives a record).
        let mut d = one_delay(&[(0.0, 0.0), (1.0, 1.0)], 3.0);
        assert_eq!(d.value(0, 0, 3.0, 2.5, 1.0), 1.0);
        assert_eq!(d.slope(0, 0, 0.0, 2.5, 1.0), 0.0);
        d.record(2.0);
        let v = d.value(0, 0, 3.0, 2.5, 1.0);
        assert!(v > 1.0 && v < 3.0, "{v}");
        assert!(d.slope(0, 0, 0.0, 2.5, 1.0) > 0.0);
    }

    /// One delay with `points` recorded (without slopes) and `input` as its last input.
    fn one_delay(points: &[(f64, f64)], input: f64) -> Delays {
        let history = points.iter().map(|&(t, v)| Record {
            t,
            v,
            slope: f64::NAN,
        });
        Delays {
            offsets: vec![0],
            history: vec![history.collect()],
            cursors: vec![0],
            memo: vec![Memo::default()],
            inputs: vec![input],
            input_slopes: vec![f64::NAN],
            slopes_at: f64::NAN,
            fixed_outputs: None,
            right_limit: false,
            event_time: f64::NEG_INFINITY,
        }
    }

    fn history(points: &[(f64, f64)]) -> Delays {
        one_delay(points, 0.0)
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

    /// sin recorded with its exact slope every `step` (unevenly): the largest error of
    /// the delayed value and of its slope over 0.1 .. 1.3.
    fn sine_errors(step: f64) -> (f64, f64) {
        let mut d = one_delay(&[], 0.0);
        let mut t = 0.0_f64;
        let mut i = 0;
        while t < 2.0 {
            d.inputs[0] = t.sin();
            d.slope(0, 0, t.cos(), t, 1.0);
            d.slopes_taken_at(t);
            d.record(t);
            i += 1;
            t += step * (1.0 + 0.4 * ((i * 7 % 3) as f64 - 1.0));
        }
        let (mut value, mut slope) = (0.0_f64, 0.0_f64);
        for j in 0..600 {
            let tq = 0.1 + 0.002 * j as f64;
            value = value.max((d.value(0, 0, 0.0, tq + 1.0, 1.0) - tq.sin()).abs());
            slope = slope.max((d.slope(0, 0, 0.0, tq + 1.0, 1.0) - tq.cos()).abs());
        }
        (value, slope)
    }

    #[test]
    fn with_exact_slopes_the_history_is_fourth_order_through_an_extremum() {
        // Through the maximum of sin at pi/2, where PCHIP flattens to second order.
        let (coarse, coarse_slope) = sine_errors(0.04);
        let (fine, fine_slope) = sine_errors(0.02);
        assert!(coarse < 3e-7, "value error {coarse} at step 0.04");
        assert!(coarse / fine > 12.0, "order: {coarse} -> {fine}");
        assert!(
            coarse_slope / fine_slope > 6.0,
            "slope: {coarse_slope} -> {fine_slope}"
        );
        assert!(coarse_slope < 3e-5, "slope error {coarse_slope}");
    }

    #[test]
    fn a_slope_taken_before_a_later_evaluation_is_not_recorded() {
        let mut d = one_delay(&[], 1.0);
        d.slope(0, 0, 5.0, 0.0, 1.0);
        d.slopes_taken_at(0.0);
        d.value(0, 0, 2.0, 0.0, 1.0); // e.g. the right limit of an event at the same time
        d.record(0.0);
        assert!(d.history[0][0].slope.is_nan());
        d.slope(0, 0, 5.0, 0.0, 1.0);
        d.slopes_taken_at(0.0);
        d.record(0.0);
        assert_eq!(d.history[0][1].slope, 5.0);
    }
}
