//! The numeric engine: integrates a sorted system with diffsol, handles time and state
//! events, delays, and streams results.
//!
//! This file holds the contract: the [`OdeModel`] trait a compiled model implements (a black
//! box of numbers), the options, the result sink and the statistics. [`integrate`] picks the
//! linear algebra and the method and hands over to `driver`, which owns the loop; it reads the
//! model and may change it only through [`OdeModel::event`] and [`OdeModel::accepted_step`].
//!
//! Default tolerances: `rtol = 1e-6`, `atol = 1e-8` (scaled per state by
//! [`OdeModel::state_nominal`]). Measured: a harmonic oscillator keeps its amplitude to
//! well within 1 % over 20 periods with every method at these settings.
//!
//! Event semantics: an event instant writes two rows (left limit, right limit) and stands
//! for a grid point at the same time. Time events are landed on exactly (the stop time
//! included); state events are located by the driver (`driver::crossing`), where a root
//! changes sign, arrives at zero or leaves zero, and placed where every crossed function is
//! strictly past zero (the model sees its relation flipped). diffsol's own root finder is not
//! used. The whole algorithm, with the model's side, is in docs/events.md.
//!
//! Models without states (purely algebraic circuits driven by time events or delays) run
//! without diffsol: the driver visits every grid point, time event and max-step waypoint in
//! turn, and a root that changed between two visits is located between them (the system can
//! be evaluated at any time). A panic inside the loop (a defect of diffsol) is caught and
//! becomes [`SolveError::SolverPanicked`].
//!
//! Run control: [`SolverOptions::deadline`] and [`SolverOptions::interrupt`] are checked
//! between steps (a run ends with [`SolveError::Timeout`] / [`SolveError::Interrupted`], the
//! rows so far written); [`SolverOptions::progress`] hears the time reached after each step.

mod driver;
mod equations;
mod error;
mod grid;
mod guard;
#[cfg(test)]
mod tests;

use std::cell::RefCell;
use std::fmt;
use std::io;
use std::rc::Rc;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

pub use error::{SolveError, SolveFailure};

/// Why [`OdeModel::event`] is called.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EventCause {
    /// At the start time, before the first step; the model may set up discrete state and x.
    Initial,
    /// A scheduled time reached exactly (the solver stops there, never searches for it).
    Time,
    /// Zero-crossing functions that changed sign (or reached zero) at this instant.
    State { roots: Vec<usize> },
    /// The run reached its stop time (`terminal()` becomes true); only called when
    /// [`OdeModel::acts_at_terminal`] says so. A row after it shows what it changed.
    Terminal,
}

/// What the model wants after an event.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EventAction {
    Continue,
    /// End the run cleanly here; the message lands in [`Stats::terminated`].
    Terminate {
        message: String,
    },
    /// The event could not be completed (its iteration did not settle, an evaluation
    /// failed): the run ends with [`SolveError::EventFailed`]; the model keeps the details.
    Fail,
}

/// A model as the integrator sees it: states, zero-crossing functions, time events, outputs.
///
/// All slices have the lengths the model declares. Values must not depend on anything but
/// `t`, `x` and the discrete state changed in [`event`](Self::event): the solver calls these
/// functions at trial points, out of time order, and throws results away.
pub trait OdeModel {
    fn n_states(&self) -> usize;
    /// Number of zero-crossing functions.
    fn n_roots(&self) -> usize;
    /// The state at the start time, before the initial event.
    fn initial_state(&self, t: f64, x: &mut [f64]);
    /// Whether [`initial_state`](Self::initial_state) failed (the model keeps why): the run
    /// ends at the start with [`SolveError::EventFailed`].
    fn initialization_failed(&self) -> bool {
        false
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]);
    /// `(d rhs/dx) v`, exact.
    fn jvp(&self, t: f64, x: &[f64], v: &[f64], jv: &mut [f64]);
    /// `(row, col)` structural nonzeros of `d rhs/dx`, for every discrete state.
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)>;
    fn roots(&self, t: f64, x: &[f64], g: &mut [f64]);
    /// The earliest scheduled time event strictly after `after`.
    fn next_time_event(&self, after: f64) -> Option<f64>;
    /// Handles an event: may change `x` (reinit) and the discrete state. It must do its own
    /// event iteration; the driver takes the root signs after it as the new reference.
    fn event(&mut self, t: f64, x: &mut [f64], cause: EventCause) -> EventAction;
    /// Whether the model acts when the run ends (a `when terminal()` clause).
    fn acts_at_terminal(&self) -> bool {
        false
    }
    /// A bound on the step size, e.g. the smallest delay time.
    fn max_step(&self) -> Option<f64> {
        None
    }
    /// Called once per accepted step (and at each event's left limit), in time order.
    fn accepted_step(&mut self, _t: f64, _x: &[f64]) {}
    /// Typical magnitude of state `i`; the absolute tolerance for it is `atol * nominal`.
    fn state_nominal(&self, _i: usize) -> f64 {
        1.0
    }
    fn n_outputs(&self) -> usize;
    /// Values of the result columns.
    fn outputs(&self, t: f64, x: &[f64], out: &mut [f64]);
    /// The ranges the result columns must stay in (`min`/`max` attributes). Every row is
    /// checked: a value outside ends the run with [`SolveError::OutOfRange`].
    fn output_ranges(&self) -> Vec<OutputRange> {
        Vec::new()
    }
}

/// The allowed range of one result column, with the slack rounding and the solver's
/// tolerance may use up before a value counts as outside.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputRange {
    pub column: usize,
    pub min: f64,
    pub max: f64,
    pub slack: f64,
}

impl OutputRange {
    /// Whether `value` lies outside the range by more than the slack (NaN is left to the
    /// finiteness checks).
    pub fn violated_by(&self, value: f64) -> bool {
        value < self.min - self.slack || value > self.max + self.slack
    }
}

/// Receives result rows: every grid point, and each event instant twice (left, right limit).
pub trait ResultSink {
    fn row(&mut self, t: f64, values: &[f64]) -> io::Result<()>;
}

/// Collects rows in memory (for tests and small runs).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MemorySink {
    pub rows: Vec<(f64, Vec<f64>)>,
}

impl ResultSink for MemorySink {
    fn row(&mut self, t: f64, values: &[f64]) -> io::Result<()> {
        self.rows.push((t, values.to_vec()));
        Ok(())
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    Bdf,
    Esdirk34,
    TrBdf2,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinearAlgebra {
    /// Dense below [`SPARSE_FROM_STATES`] states, sparse from there on.
    Auto,
    Dense,
    Sparse,
}

/// From this many states on, `Auto` uses sparse LU (measured: equal near 50 states, sparse
/// 2.5x faster at 100, 43x at 500).
pub const SPARSE_FROM_STATES: usize = 50;

/// Hears how far a run has come; the library calls it, a front end draws it.
pub trait Progress: Send + Sync {
    /// Simulated time `t` reached in a run from `start` to `stop` (after each step).
    fn update(&self, start: f64, t: f64, stop: f64);
    /// The run ended at `t`, whether it succeeded or not.
    fn finish(&self, _t: f64) {}
}

impl fmt::Debug for dyn Progress {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Progress")
    }
}

#[derive(Clone, Debug)]
pub struct SolverOptions {
    pub start: f64,
    pub stop: f64,
    /// Output grid spacing: rows at `start + k*interval`, the last one exactly at `stop`.
    pub interval: f64,
    pub rtol: f64,
    pub atol: f64,
    pub method: Method,
    /// Total number of steps over the whole run (diffsol's budget is shared across restarts).
    pub max_steps: usize,
    pub linear: LinearAlgebra,
    /// More than this many events within `event_window` is chattering, an error.
    pub max_events_in_window: usize,
    /// `None`: `1e-9 * (stop - start)`.
    pub event_window: Option<f64>,
    /// Wall-clock limit, checked between steps: past it the run ends with
    /// [`SolveError::Timeout`].
    pub deadline: Option<Instant>,
    /// Set (from any thread, e.g. a Ctrl-C handler) to end the run with
    /// [`SolveError::Interrupted`] at the next step.
    pub interrupt: Option<Arc<AtomicBool>>,
    /// Told the time reached after every step.
    pub progress: Option<Arc<dyn Progress>>,
}

/// Field by field; the interrupt flag and the progress hook compare by identity.
impl PartialEq for SolverOptions {
    fn eq(&self, o: &Self) -> bool {
        let same_flag = match (&self.interrupt, &o.interrupt) {
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            (a, b) => a.is_none() && b.is_none(),
        };
        let same_progress = match (&self.progress, &o.progress) {
            (Some(a), Some(b)) => std::ptr::addr_eq(Arc::as_ptr(a), Arc::as_ptr(b)),
            (a, b) => a.is_none() && b.is_none(),
        };
        let numbers = (self.start, self.stop, self.interval, self.rtol, self.atol)
            == (o.start, o.stop, o.interval, o.rtol, o.atol);
        numbers
            && (self.method, self.max_steps, self.linear) == (o.method, o.max_steps, o.linear)
            && self.max_events_in_window == o.max_events_in_window
            && self.event_window == o.event_window
            && self.deadline == o.deadline
            && same_flag
            && same_progress
    }
}

impl SolverOptions {
    pub fn new(start: f64, stop: f64, interval: f64) -> Self {
        Self {
            start,
            stop,
            interval,
            rtol: 1e-6,
            atol: 1e-8,
            method: Method::Bdf,
            max_steps: 10_000_000,
            linear: LinearAlgebra::Auto,
            max_events_in_window: 1000,
            event_window: None,
            deadline: None,
            interrupt: None,
            progress: None,
        }
    }
}

/// What a run cost; returned on success and inside [`SolveFailure`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    pub steps: usize,
    /// Local error test failures.
    pub rejected_steps: usize,
    pub nonlinear_iterations: usize,
    pub nonlinear_failures: usize,
    /// Jacobian/LU setups.
    pub linear_setups: usize,
    pub rhs_evals: usize,
    pub jvp_evals: usize,
    /// Full Jacobian evaluations (each costs one JVP per colour).
    pub jac_evals: usize,
    pub root_evals: usize,
    /// The shortest and the longest step the error control chose, in seconds: steps that
    /// end on a time event, the stop time, a max-step waypoint or a crossing (cut short by
    /// the driver) are left out; 0 when there was none. On a stiff or ringing circuit a
    /// tiny `h_min` next to a much larger typical step (`(end_time - start) / steps`)
    /// points at the fast transients the tolerance makes the solver follow.
    pub h_min: f64,
    pub h_max: f64,
    /// Solver restarts after event instants (BDF starts again at order 1, from a fresh
    /// first step, after each one).
    pub restarts: usize,
    pub time_events: usize,
    pub state_events: usize,
    pub rows: usize,
    /// Time reached (stop, the terminate instant, or where it failed).
    pub end_time: f64,
    /// The message of [`EventAction::Terminate`], if the model ended the run.
    pub terminated: Option<String>,
    /// The linear algebra actually used (never `Auto`).
    pub linear: Option<LinearAlgebra>,
    pub wall: Duration,
}

/// Integrates `model` from `opts.start` to `opts.stop`, writing rows to `sink`.
pub fn integrate<M: OdeModel>(
    model: M,
    opts: &SolverOptions,
    sink: &mut dyn ResultSink,
) -> Result<Stats, Box<SolveFailure>> {
    integrate_shared(Rc::new(RefCell::new(model)), opts, sink)
}

/// As [`integrate`], leaving the model (and its final discrete state) with the caller.
pub fn integrate_shared<M: OdeModel>(
    model: Rc<RefCell<M>>,
    opts: &SolverOptions,
    sink: &mut dyn ResultSink,
) -> Result<Stats, Box<SolveFailure>> {
    let n = model.borrow().n_states();
    let linear = match opts.linear {
        LinearAlgebra::Auto if n < SPARSE_FROM_STATES => LinearAlgebra::Dense,
        LinearAlgebra::Auto => LinearAlgebra::Sparse,
        other => other,
    };
    driver::run(model, opts, linear, sink)
}
