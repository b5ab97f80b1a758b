//! The compiled model as the integrator sees it ([`OdeModel`]): reads and writes the
//! evaluation state in [`System`]; the event logic is in `events`, the initialization in
//! `init`. A failure inside a callback that cannot return an error (rhs, roots) makes the
//! derivatives NaN so the driver stops, and is kept in [`SimModel::failure`] with the
//! time, for the report. The point of the last evaluation is remembered, so that the
//! accepted step, which the driver's root check has just evaluated at the same point, is
//! not evaluated again.

use std::cell::RefCell;

use super::compile::{Column, CompiledModel};
use super::system::{EvalFailure, System};
use crate::solve::{EventAction, EventCause, OdeModel, OutputRange};
use crate::symbolic::Mode;

/// Why an event could not be completed.
#[derive(Clone, Debug, PartialEq)]
pub enum EventFailure {
    /// Event iteration went on changing discrete variables (flat variable ids, the ones
    /// that changed in the last iteration) or reinitialising states.
    NotSettled {
        iterations: usize,
        changing: Vec<u32>,
        reinit: bool,
    },
}

pub struct SimModel {
    pub sys: RefCell<System>,
    pub failure: RefCell<Option<(f64, EvalFailure)>>,
    /// Where `sys` was last evaluated, if nothing has changed it since.
    evaluated: RefCell<Evaluated>,
    /// An event that could not be completed (the run ends with `SolveError::EventFailed`).
    pub event_failure: Option<(f64, EventFailure)>,
    /// Per tape and sample: the index `k` of the last instant that fired (-1: none yet).
    pub samples_fired: Vec<Vec<i64>>,
    /// Per when-clause branch: the condition's value after the last event.
    pub when_before: Vec<Vec<bool>>,
    /// Times at which relations on `time` switch, found after each event.
    /// (time, tape, relation) of relations on `time` that switch at a known time.
    pub scheduled: Vec<(f64, usize, usize)>,
    /// Times at which a jump that entered a delay line comes out of it (time events, so the
    /// jump is resolved exactly however large the steps are).
    pub arrivals: Vec<f64>,
    /// Messages of asserts that failed (the run ends at the first failed error-level one)
    /// and warnings.
    pub messages: Vec<String>,
    pub assert_failed: bool,
    /// A user function call that failed at an accepted step (time, call): the run stops.
    pub call_failure: Option<(f64, crate::flat::CallFailure)>,
    /// An assertion that failed at an accepted step: the run stops at the next event.
    pub pending_stop: Option<String>,
    /// Set to stop the integrator between steps (a failed assertion).
    pub stop_flag: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
    pub start: f64,
}

/// The point of the last successful [`SimModel::evaluate_at`] whose values `sys` still
/// holds (`valid`), and whether a user function call failed in it.
#[derive(Default)]
struct Evaluated {
    valid: bool,
    t: f64,
    x: Vec<f64>,
    call_failed: bool,
}

impl Evaluated {
    /// Whether `sys` holds the evaluation at `(t, x)` (bit for bit), without a failed call.
    fn holds(&self, t: f64, x: &[f64]) -> bool {
        let same = |a: &f64, b: &f64| a.to_bits() == b.to_bits();
        self.valid
            && !self.call_failed
            && same(&self.t, &t)
            && self.x.len() == x.len()
            && self.x.iter().zip(x).all(|(a, b)| same(a, b))
    }
}

impl SimModel {
    pub fn new(model: CompiledModel, start: f64) -> SimModel {
        let when_before = model.whens.iter().map(|c| vec![false; c.len()]).collect();
        let samples_fired = model.samples.iter().map(|s| vec![-1; s.len()]).collect();
        SimModel {
            samples_fired,
            sys: RefCell::new(System::new(model)),
            failure: RefCell::new(None),
            evaluated: RefCell::default(),
            event_failure: None,
            when_before,
            scheduled: Vec::new(),
            arrivals: Vec::new(),
            messages: Vec::new(),
            assert_failed: false,
            call_failure: None,
            pending_stop: None,
            stop_flag: None,
            start,
        }
    }

    pub fn column_names(&self) -> Vec<String> {
        self.sys.borrow().model.names.clone()
    }

    /// Sets the states and evaluates the continuous system; a failure is remembered.
    pub(super) fn evaluate_at(&self, t: f64, x: &[f64]) -> bool {
        self.evaluate_by(t, x, |sys| sys.evaluate(t, Mode::Continuous))
    }

    /// Sets the states and evaluates the continuous system by `evaluate` (which computes
    /// what [`System::evaluate`] does, and may do more); a failure is remembered.
    fn evaluate_by(
        &self,
        t: f64,
        x: &[f64],
        evaluate: impl FnOnce(&mut System) -> Result<(), EvalFailure>,
    ) -> bool {
        let mut sys = self.sys.borrow_mut();
        let mut evaluated = self.evaluated.borrow_mut();
        evaluated.valid = false;
        // A call that failed before this evaluation hides whether one fails in it.
        let calls_clean = sys.model.functions.failure().is_none();
        sys.set_states(x);
        match evaluate(&mut sys) {
            Ok(()) => {
                evaluated.valid = calls_clean;
                evaluated.t = t;
                evaluated.x.clear();
                evaluated.x.extend_from_slice(x);
                evaluated.call_failed = sys.model.functions.failure().is_some();
                true
            }
            Err(e) => {
                self.failure.borrow_mut().get_or_insert((t, e));
                false
            }
        }
    }

    /// Forgets the last evaluation (the system's state changed other than by evaluating).
    fn forget_evaluation(&self) {
        self.evaluated.borrow_mut().valid = false;
    }
}

/// Evaluates every segment at `t` (states in their slots) and writes the zero-crossing
/// values of every tape (segments, then discrete) into `g`, the values and roots of
/// [`System::evaluate`] then [`System::crossings`] in one pass: a segment without a loop
/// computes its values and its crossings in one run of its tape, a torn one is solved and
/// then run once more for its crossings.
fn evaluate_crossings(sys: &mut System, t: f64, g: &mut [f64]) -> Result<(), EvalFailure> {
    let mut offset = 0;
    for i in 0..sys.model.segments.len() {
        let m = sys.relations[i].len();
        if !sys.model.segments[i].tear_slots.is_empty() {
            sys.newton(i, t, Mode::Continuous)?;
        }
        sys.run_segment(i, t, Mode::Continuous, Some(&mut g[offset..offset + m]))?;
        offset += m;
    }
    let m = sys.relations[sys.model.segments.len()].len();
    sys.evaluate_discrete(t, Mode::Continuous, Some(&mut g[offset..offset + m]))
}

impl SimModel {
    /// The relation (as an expression of the DAE's graph) behind zero-crossing `root`.
    pub fn relation_of_root(&self, root: usize) -> Option<crate::symbolic::ExprId> {
        let sys = self.sys.borrow();
        let tapes = sys
            .model
            .segments
            .iter()
            .map(|s| &s.tape)
            .chain([&sys.model.discrete]);
        let mut offset = 0;
        for tape in tapes {
            let relations = tape.relations();
            if root < offset + relations.len() {
                return Some(relations[root - offset].node);
            }
            offset += relations.len();
        }
        None
    }

    /// Checks the asserts outside when-clauses at the values last evaluated: a failed
    /// warning is remembered, a failed error stops the run.
    pub(super) fn check_asserts(&mut self, t: f64) {
        let mut sys = self.sys.borrow_mut();
        if sys.model.asserts.is_empty() || sys.evaluate_discrete(t, Mode::Continuous, None).is_err()
        {
            return;
        }
        let sys = &*sys;
        for (output, message, warning) in &sys.model.asserts {
            if sys.discrete_outputs[*output as usize] != 0.0 {
                continue;
            }
            let text = format!("assertion failed at t = {t}: {message}");
            if *warning {
                if !self.messages.contains(&text) && self.messages.len() < 100 {
                    self.messages.push(text);
                }
            } else if self.pending_stop.is_none() {
                self.assert_failed = true;
                self.pending_stop = Some(text);
                if let Some(flag) = &self.stop_flag {
                    flag.store(true, std::sync::atomic::Ordering::Relaxed);
                }
            }
        }
    }
}

impl OdeModel for SimModel {
    fn n_states(&self) -> usize {
        self.sys.borrow().model.states.len()
    }

    fn n_roots(&self) -> usize {
        self.sys.borrow().n_relations()
    }

    fn initial_state(&self, t: f64, x: &mut [f64]) {
        self.forget_evaluation();
        let mut sys = self.sys.borrow_mut();
        let initialized = super::initialize::initialize(&mut sys, t);
        if let Err(e) = initialized.and_then(|()| sys.resolve_sample_times(t)) {
            self.failure.borrow_mut().get_or_insert((t, e));
        }
        for (i, &v) in sys.model.states.iter().enumerate() {
            x[i] = sys.values[v as usize];
        }
    }

    fn initialization_failed(&self) -> bool {
        self.failure.borrow().is_some()
    }

    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        if self.evaluate_at(t, x) {
            self.sys.borrow().derivatives(dx);
        } else {
            dx.iter_mut().for_each(|d| *d = f64::NAN);
        }
    }

    fn jvp(&self, t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
        let ok = self.evaluate_at(t, x) && {
            let result = self.sys.borrow_mut().jvp(t, v, jv);
            result
                .map_err(|e| self.failure.borrow_mut().get_or_insert((t, e)).clone())
                .is_ok()
        };
        // The tangent passes write the values again: leave nothing to reuse.
        self.forget_evaluation();
        if !ok {
            jv.iter_mut().for_each(|d| *d = f64::NAN);
        }
    }

    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        super::sparsity::pattern(&self.sys.borrow().model)
    }

    fn roots(&self, t: f64, x: &[f64], g: &mut [f64]) {
        self.sys.borrow_mut().restore_branch();
        if !self.evaluate_by(t, x, |sys| evaluate_crossings(sys, t, g)) {
            g.iter_mut().for_each(|v| *v = 1.0);
            return;
        }
        let sys = self.sys.borrow();
        // Relations on time switch at scheduled time events, not by root finding.
        let mut k = 0;
        for tape in &sys.model.time_relations {
            for orientation in tape {
                if orientation.is_some() {
                    g[k] = 1.0;
                }
                k += 1;
            }
        }
    }

    fn next_time_event(&self, after: f64) -> Option<f64> {
        let sys = self.sys.borrow();
        let samples = sys.model.samples.iter().flatten();
        let next_sample = samples.filter_map(|&(s, i)| super::events::next_instant(s, i, after));
        let next_scheduled = self.scheduled.iter().map(|s| s.0).filter(|t| *t > after);
        let next_arrival = self.arrivals.iter().copied().filter(|t| *t > after);
        next_sample
            .chain(next_scheduled)
            .chain(next_arrival)
            .reduce(f64::min)
    }

    fn event(&mut self, t: f64, x: &mut [f64], cause: EventCause) -> EventAction {
        self.forget_evaluation();
        if let Some(message) = self.pending_stop.clone() {
            return EventAction::Terminate { message };
        }
        let action = super::events::handle(self, t, x, cause);
        self.forget_evaluation();
        action
    }

    fn acts_at_terminal(&self) -> bool {
        self.sys
            .borrow()
            .model
            .whens
            .iter()
            .flatten()
            .any(|b| b.uses_terminal)
    }

    fn max_step(&self) -> Option<f64> {
        self.sys.borrow().model.min_delay
    }

    fn accepted_step(&mut self, t: f64, x: &[f64]) {
        // Calls of trial states may fail and be recovered from; a call that fails at an
        // accepted state is an error of the model. The delays' inputs of this state are
        // complete after one evaluation ([`System::record_delays`]). So may the blocks of a
        // trial state: a failure the integrator recovered from is not what stops it later.
        // The driver has usually just evaluated this point for its roots: that evaluation
        // stands (unless a call failed in it, which must be seen again here).
        let held = self.evaluated.borrow().holds(t, x);
        self.sys.borrow().model.functions.clear_failure();
        self.failure.borrow_mut().take();
        // The roots' evaluation started from the branch of the last accepted point too.
        if !held {
            self.sys.borrow_mut().restore_branch();
        }
        if held || self.evaluate_at(t, x) {
            self.sys.borrow_mut().keep_branch();
            self.sys.borrow_mut().record_delays(t);
            self.check_asserts(t);
        }
        // The history grew and the tangents were written: the next evaluation is fresh.
        self.forget_evaluation();
        let failed = self.sys.borrow().model.functions.failure();
        if let (Some(call), None) = (failed, &self.call_failure) {
            self.pending_stop = Some(format!("the call of `{}` failed", call.function));
            self.call_failure = Some((t, call));
            if let Some(flag) = &self.stop_flag {
                flag.store(true, std::sync::atomic::Ordering::Relaxed);
            }
        }
    }

    fn state_nominal(&self, i: usize) -> f64 {
        let sys = self.sys.borrow();
        sys.model.nominal[sys.model.states[i] as usize]
    }

    fn n_outputs(&self) -> usize {
        self.sys.borrow().model.columns.len()
    }

    fn output_ranges(&self) -> Vec<OutputRange> {
        let sys = self.sys.borrow();
        let range = |r: &super::compile::ColumnRange| OutputRange {
            column: r.column as usize,
            min: r.min,
            max: r.max,
            slack: r.slack,
        };
        sys.model.ranges.iter().map(range).collect()
    }

    fn outputs(&self, t: f64, x: &[f64], out: &mut [f64]) {
        self.evaluate_at(t, x);
        let sys = self.sys.borrow();
        for (o, c) in out.iter_mut().zip(&sys.model.columns) {
            *o = match *c {
                Column::Slot(s) => sys.values[s as usize],
                Column::NegatedSlot(s) => -sys.values[s as usize],
                Column::Const(c) => c,
            };
        }
    }
}
