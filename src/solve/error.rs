//! The integrator's errors, plain data: each carries the time it happened and what the
//! driver knew then. Reads nothing, changes nothing.

use std::fmt;
use std::io;

use super::Stats;

#[derive(Debug)]
pub enum SolveError {
    /// Options that cannot describe a run (stop before start, interval <= 0, ...).
    InvalidOptions { message: String },
    /// The model contradicts itself (sparsity out of range, a non-positive max step, ...).
    InvalidModel { message: String },
    /// The right-hand side (or an event's new state) produced NaN or infinity.
    /// `index` is the state whose derivative (or value) was not finite; `x` the state then.
    NonFinite {
        t: f64,
        index: usize,
        x: Vec<f64>,
        in_rhs: bool,
    },
    /// diffsol could not take a step. diffsol does not expose the error estimate, so the
    /// last accepted state is given instead.
    StepFailed {
        t: f64,
        h: f64,
        message: String,
        x: Vec<f64>,
    },
    /// Result column `column` was NaN or infinite at `t` (state `x`); the row was not
    /// written.
    OutputNotFinite { t: f64, column: usize, x: Vec<f64> },
    /// `max_steps` reached.
    TooManySteps { t: f64, steps: usize },
    /// More than `max` events within `window` seconds up to `t`; `roots` are the zero-crossing
    /// functions involved (empty for time events only).
    Chattering {
        t: f64,
        events: usize,
        window: f64,
        roots: Vec<usize>,
    },
    /// The model could not complete the event at `t` ([`EventAction::Fail`](super::EventAction)).
    EventFailed { t: f64 },
    /// A dependency (the diffsol solver) panicked at `t`; `message` is the panic's text.
    SolverPanicked { t: f64, message: String },
    /// Result column `column` left its `min`/`max` range: `value` at `t` (the row was
    /// written). Usually a diverging run.
    OutOfRange {
        t: f64,
        column: usize,
        value: f64,
        min: f64,
        max: f64,
    },
    /// The result sink failed.
    Output { t: f64, error: io::Error },
    /// [`SolverOptions::deadline`](super::SolverOptions::deadline) passed; `t` is the time
    /// reached.
    Timeout { t: f64 },
    /// [`SolverOptions::interrupt`](super::SolverOptions::interrupt) was set; `t` is the time
    /// reached.
    Interrupted { t: f64 },
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidOptions { message } => write!(f, "invalid solver options: {message}"),
            Self::InvalidModel { message } => write!(f, "invalid model: {message}"),
            Self::NonFinite {
                t,
                index,
                in_rhs: true,
                ..
            } => {
                write!(f, "derivative of state {index} is not finite at t = {t}")
            }
            Self::NonFinite { t, index, .. } => {
                write!(f, "state {index} is not finite at t = {t}")
            }
            Self::StepFailed { t, h, message, .. } => {
                write!(f, "step failed at t = {t} (h = {h:e}): {message}")
            }
            Self::OutputNotFinite { t, column, .. } => {
                write!(f, "result column {column} is not finite at t = {t}")
            }
            Self::TooManySteps { t, steps } => {
                write!(f, "maximum number of steps ({steps}) reached at t = {t}")
            }
            Self::Chattering {
                t,
                events,
                window,
                roots,
            } => write!(
                f,
                "chattering: {events} events within {window:e} s before t = {t} \
                 (zero-crossing functions {roots:?})"
            ),
            Self::EventFailed { t } => write!(f, "the event at t = {t} could not be completed"),
            Self::OutOfRange {
                t,
                column,
                value,
                min,
                max,
            } => write!(
                f,
                "result column {column} = {value:e} left its range [{min:e}, {max:e}] at t = {t}"
            ),
            Self::SolverPanicked { t, message } => {
                write!(f, "the solver panicked at t = {t}: {message}")
            }
            Self::Output { t, error } => write!(f, "writing results at t = {t}: {error}"),
            Self::Timeout { t } => write!(f, "at t = {t}: the wall-clock time limit was reached"),
            Self::Interrupted { t } => write!(f, "at t = {t}: interrupted"),
        }
    }
}

impl std::error::Error for SolveError {}

/// A failed run: the error and what the run cost up to it.
#[derive(Debug)]
pub struct SolveFailure {
    pub error: SolveError,
    pub stats: Stats,
}

impl fmt::Display for SolveFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.error.fmt(f)
    }
}

impl std::error::Error for SolveFailure {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.error)
    }
}
