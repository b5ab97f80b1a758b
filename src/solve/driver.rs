//! The integration loop: reads the options and the model, steps a diffsol solver, stops
//! exactly at time events (diffsol's stop time), restarts after state events (roots), writes
//! rows to the sink. Changes the model only through `event` and `accepted_step`, and the
//! solver state only at event instants (a restart). Models without states go to
//! `algebraic` instead of diffsol. Between steps both loops check the deadline and the
//! interrupt flag and tell the progress hook.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::atomic::Ordering;
use std::time::Instant;

use diffsol::error::OdeSolverError;
use diffsol::{
    DiffsolError, FaerSparseLU, FaerSparseMat, Matrix, NalgebraLU, NalgebraMat, OdeBuilder,
    OdeSolverMethod, OdeSolverProblem, OdeSolverStopReason, Vector,
};

use super::equations::{Counters, ModelEqn};
use super::grid::{ChatterGuard, OutputGrid};
use super::{
    EventAction, EventCause, LinearAlgebra, Method, OdeModel, OutputRange, ResultSink, SolveError,
    SolveFailure, SolverOptions, Stats,
};

pub(crate) fn run<Mo: OdeModel>(
    model: Rc<RefCell<Mo>>,
    opts: &SolverOptions,
    linear: LinearAlgebra,
    sink: &mut dyn ResultSink,
) -> Result<Stats, Box<SolveFailure>> {
    let started = Instant::now();
    let mut stats = Stats {
        linear: Some(linear),
        end_time: opts.start,
        ..Stats::default()
    };
    let counters = Rc::new(Counters::default());
    let result = match linear {
        LinearAlgebra::Sparse => run_with::<Mo, Sparse>(&model, &counters, opts, sink, &mut stats),
        _ => run_with::<Mo, Dense>(&model, &counters, opts, sink, &mut stats),
    };
    if let Err(SolveError::OutOfRange { t, .. }) = &result {
        // The solver may have stepped past the row that left the range; the results end there.
        stats.end_time = *t;
    }
    stats.rhs_evals = counters.rhs.get();
    stats.jvp_evals = counters.jvp.get();
    stats.jac_evals = counters.jac.get();
    stats.root_evals = counters.roots.get();
    stats.wall = started.elapsed();
    if let Some(p) = &opts.progress {
        p.finish(stats.end_time);
    }
    match result {
        Ok(()) => Ok(stats),
        Err(error) => Err(Box::new(SolveFailure { error, stats })),
    }
}

fn validate(opts: &SolverOptions) -> Result<(), SolveError> {
    let bad = |message: &str| {
        Err(SolveError::InvalidOptions {
            message: message.into(),
        })
    };
    if !(opts.start.is_finite() && opts.stop.is_finite() && opts.stop > opts.start) {
        return bad("start and stop must be finite, stop after start");
    }
    if !(opts.interval.is_finite() && opts.interval > 0.0) {
        return bad("the output interval must be positive");
    }
    if !(opts.rtol > 0.0 && opts.atol > 0.0) {
        return bad("tolerances must be positive");
    }
    if opts.max_steps == 0 {
        return bad("max_steps must be at least 1");
    }
    Ok(())
}

/// The model's Jacobian pattern, sorted, deduplicated and checked against `n`.
fn pattern<Mo: OdeModel>(model: &Mo, n: usize) -> Result<Vec<(usize, usize)>, SolveError> {
    let mut p = model.jacobian_sparsity();
    if let Some(&(r, c)) = p.iter().find(|&&(r, c)| r >= n || c >= n) {
        let message = format!("Jacobian sparsity entry ({r}, {c}) outside {n} states");
        return Err(SolveError::InvalidModel { message });
    }
    p.sort_unstable_by_key(|&(r, c)| (c, r));
    p.dedup();
    Ok(p)
}

/// Absolute tolerance per state: `atol * nominal`.
fn atol<Mo: OdeModel>(model: &Mo, n: usize, atol: f64) -> Result<Vec<f64>, SolveError> {
    (0..n)
        .map(|i| match model.state_nominal(i) {
            v if v.is_finite() && v > 0.0 => Ok(atol * v),
            v => Err(SolveError::InvalidModel {
                message: format!("nominal value {v} of state {i} is not positive"),
            }),
        })
        .collect()
}

/// A matrix type and its LU. The method constructors need the concrete types (their bounds
/// are too many to spell out generically), so each backend dispatches on the method itself.
trait Backend {
    type M: Matrix<T = f64>;
    fn solve<Mo: OdeModel>(
        run: &mut Run<'_, Mo>,
        problem: &OdeSolverProblem<ModelEqn<Mo, Self::M>>,
    ) -> Result<(), SolveError>;
}

macro_rules! dispatch {
    ($run:expr, $problem:expr, $ls:ty) => {
        match $run.opts.method {
            Method::Bdf => match $problem.bdf::<$ls>() {
                Ok(solver) => $run.drive_counted(solver),
                Err(e) => Err($run.setup_error(e)),
            },
            Method::Esdirk34 => match $problem.esdirk34::<$ls>() {
                Ok(solver) => $run.drive_counted(solver),
                Err(e) => Err($run.setup_error(e)),
            },
            Method::TrBdf2 => match $problem.tr_bdf2::<$ls>() {
                Ok(solver) => $run.drive_counted(solver),
                Err(e) => Err($run.setup_error(e)),
            },
        }
    };
}

struct Dense;
struct Sparse;

impl Backend for Dense {
    type M = NalgebraMat<f64>;
    fn solve<Mo: OdeModel>(
        run: &mut Run<'_, Mo>,
        problem: &OdeSolverProblem<ModelEqn<Mo, Self::M>>,
    ) -> Result<(), SolveError> {
        dispatch!(run, problem, NalgebraLU<f64>)
    }
}

impl Backend for Sparse {
    type M = FaerSparseMat<f64>;
    fn solve<Mo: OdeModel>(
        run: &mut Run<'_, Mo>,
        problem: &OdeSolverProblem<ModelEqn<Mo, Self::M>>,
    ) -> Result<(), SolveError> {
        dispatch!(run, problem, FaerSparseLU<f64>)
    }
}

fn run_with<Mo: OdeModel, B: Backend>(
    model: &Rc<RefCell<Mo>>,
    counters: &Rc<Counters>,
    opts: &SolverOptions,
    sink: &mut dyn ResultSink,
    stats: &mut Stats,
) -> Result<(), SolveError> {
    validate(opts)?;
    let mut run = Run::new(model.clone(), counters.clone(), opts, sink, stats)?;
    let (pattern, atol) = {
        let m = model.borrow();
        (pattern(&*m, run.n)?, atol(&*m, run.n, opts.atol)?)
    };
    let Some(x0) = run.initial()? else {
        return Ok(());
    };
    if run.n == 0 {
        return run.drive_algebraic();
    }
    let eqn = ModelEqn::<Mo, B::M>::new(model.clone(), counters.clone(), x0, &pattern)
        .map_err(|message| SolveError::InvalidModel { message })?;
    let mut problem = OdeBuilder::<B::M>::new()
        .rtol(opts.rtol)
        .atol(atol)
        .t0(opts.start)
        .build_from_eqn(eqn)
        .map_err(|e| run.setup_error(e))?;
    problem.ode_options.max_number_timesteps = opts.max_steps;
    B::solve(&mut run, &problem)
}

/// The loop's state between solver calls.
struct Run<'s, Mo: OdeModel> {
    model: Rc<RefCell<Mo>>,
    counters: Rc<Counters>,
    opts: &'s SolverOptions,
    sink: &'s mut dyn ResultSink,
    stats: &'s mut Stats,
    grid: OutputGrid,
    chatter: ChatterGuard,
    n: usize,
    h_max: Option<f64>,
    next_te: Option<f64>,
    /// Root values at the last accepted point: the reference for sign changes.
    g_prev: Vec<f64>,
    /// The time of `g_prev`.
    t_prev: f64,
    /// Root values at the end of the step just taken (no change found), for `g_prev`.
    g_end: Option<(f64, Vec<f64>)>,
    out: Vec<f64>,
    /// The `min`/`max` ranges every row is checked against.
    ranges: Vec<OutputRange>,
    /// The stop time diffsol currently holds (it forgets it once reached).
    target: Option<f64>,
    done: bool,
}

impl<'s, Mo: OdeModel> Run<'s, Mo> {
    fn new(
        model: Rc<RefCell<Mo>>,
        counters: Rc<Counters>,
        opts: &'s SolverOptions,
        sink: &'s mut dyn ResultSink,
        stats: &'s mut Stats,
    ) -> Result<Self, SolveError> {
        let (n, n_roots, n_out, h_max, ranges) = {
            let m = model.borrow();
            let ranges = m.output_ranges();
            (
                m.n_states(),
                m.n_roots(),
                m.n_outputs(),
                m.max_step(),
                ranges,
            )
        };
        if let Some(h) = h_max.filter(|h| h.is_nan() || *h <= 0.0) {
            let message = format!("max_step {h} is not positive");
            return Err(SolveError::InvalidModel { message });
        }
        let window = opts.event_window.unwrap_or(1e-9 * (opts.stop - opts.start));
        Ok(Self {
            model,
            counters,
            opts,
            sink,
            stats,
            grid: OutputGrid::new(opts.start, opts.stop, opts.interval),
            chatter: ChatterGuard::new(opts.max_events_in_window, window),
            n,
            h_max,
            next_te: None,
            g_prev: vec![0.0; n_roots],
            t_prev: opts.start,
            g_end: None,
            out: vec![0.0; n_out],
            ranges,
            target: None,
            done: false,
        })
    }

    fn setup_error(&self, e: DiffsolError) -> SolveError {
        if let Some(rec) = self.counters.non_finite.borrow().clone() {
            return SolveError::NonFinite {
                t: rec.t,
                index: rec.index,
                x: rec.x,
                in_rhs: true,
            };
        }
        SolveError::StepFailed {
            t: self.opts.start,
            h: 0.0,
            message: e.to_string(),
            x: vec![],
        }
    }

    /// The initial event at `start` and the first row; `None` if the model terminated.
    fn initial(&mut self) -> Result<Option<Vec<f64>>, SolveError> {
        let t = self.opts.start;
        let mut x = vec![0.0; self.n];
        self.model.borrow().initial_state(t, &mut x);
        if self.model.borrow().initialization_failed() {
            return Err(SolveError::EventFailed { t });
        }
        let action = self
            .model
            .borrow_mut()
            .event(t, &mut x, EventCause::Initial);
        check_state(t, &x)?;
        self.check_rhs(t, &x)?;
        self.g_prev = self.roots(t, &x);
        self.t_prev = t;
        self.next_te = self.next_time_event_after(t);
        self.grid.advance();
        self.row(t, &x)?;
        self.model.borrow_mut().accepted_step(t, &x);
        Ok(self.finish_event(t, action)?.then_some(x))
    }

    /// The deadline and the interrupt flag, checked between steps; then the progress hook.
    fn between_steps(&self, t: f64) -> Result<(), SolveError> {
        self.counters.reached.set(t);
        let o = self.opts;
        if o.interrupt
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
        {
            return Err(SolveError::Interrupted { t });
        }
        if o.deadline.is_some_and(|d| Instant::now() >= d) {
            return Err(SolveError::Timeout { t });
        }
        if let Some(p) = &o.progress {
            p.update(o.start, t, o.stop);
        }
        Ok(())
    }

    /// The solver-free part of an event instant: chattering check, left-limit row, the
    /// model's event, right-limit row, the next time event. Returns whether to go on.
    fn event_rows(&mut self, t: f64, x: &mut [f64], cause: EventCause) -> Result<bool, SolveError> {
        let roots = match &cause {
            EventCause::State { roots } => {
                self.stats.state_events += 1;
                roots.clone()
            }
            _ => {
                self.stats.time_events += 1;
                vec![]
            }
        };
        if let Some((events, roots)) = self.chatter.record(t, &roots) {
            let window = self.chatter.window;
            return Err(SolveError::Chattering {
                t,
                events,
                window,
                roots,
            });
        }
        self.grid.skip_at(t);
        self.row(t, x)?;
        let action = self.model.borrow_mut().event(t, x, cause);
        check_state(t, x)?;
        self.row(t, x)?;
        self.next_te = self.next_time_event_after(t);
        self.finish_event(t, action)
    }

    /// The model's next time event after the instant `t` just handled: one that rounding
    /// puts within the grid tolerance of `t` (a delay arrival computed as `t0 + 4T`) is the
    /// same instant, already handled, and would be handled again forever.
    /// One that rounding puts within the tolerance of the stop time (`t0 + 10*T` for a stop
    /// of `t0 + 10*T`) is at the stop time: the run ends exactly there, not a rounding before.
    fn next_time_event_after(&self, t: f64) -> Option<f64> {
        let next = self.model.borrow().next_time_event(t + self.grid.tol)?;
        let stop = self.opts.stop;
        Some(if (next - stop).abs() <= self.grid.tol {
            stop
        } else {
            next
        })
    }

    /// At the stop time, after the last row: the model's terminal event, if it has one,
    /// and a row with what it changed.
    fn terminal(&mut self, t: f64, mut x: Vec<f64>) -> Result<(), SolveError> {
        if self.done || !self.model.borrow().acts_at_terminal() {
            return Ok(());
        }
        let action = self
            .model
            .borrow_mut()
            .event(t, &mut x, EventCause::Terminal);
        self.row(t, &x)?;
        self.finish_event(t, action)?;
        self.done = true;
        Ok(())
    }

    /// Roots that changed sign (or reached zero) from `g_prev` to `g`; roots that only
    /// left exactly zero are not among them (their relations are re-evaluated, not flipped).
    fn fired(&self, g: &[f64]) -> Vec<usize> {
        let changed = |i: &usize| self.g_prev[*i] * g[*i] < 0.0;
        let on_zero = |i: &usize| g[*i] == 0.0 && self.g_prev[*i] != 0.0;
        (0..g.len()).filter(|i| changed(i) || on_zero(i)).collect()
    }

    /// Records a Terminate; returns whether to go on. A failed event ends the run.
    fn finish_event(&mut self, t: f64, action: EventAction) -> Result<bool, SolveError> {
        self.stats.end_time = t;
        match action {
            EventAction::Continue => {}
            EventAction::Terminate { message } => {
                self.stats.terminated = Some(message);
                self.done = true;
            }
            EventAction::Fail => return Err(SolveError::EventFailed { t }),
        }
        Ok(!self.done)
    }

    fn row(&mut self, t: f64, x: &[f64]) -> Result<(), SolveError> {
        self.model.borrow().outputs(t, x, &mut self.out);
        // A NaN or infinity in any result ends the run before its row is written.
        if let Some(column) = self.out.iter().position(|v| !v.is_finite()) {
            let x = x.to_vec();
            return Err(SolveError::OutputNotFinite { t, column, x });
        }
        self.sink
            .row(t, &self.out)
            .map_err(|error| SolveError::Output { t, error })?;
        self.stats.rows += 1;
        self.check_ranges(t)
    }

    /// The row just written stays inside every `min`/`max` range (beyond its slack, the run
    /// has left the model's domain: usually it diverged).
    fn check_ranges(&self, t: f64) -> Result<(), SolveError> {
        let outside = self
            .ranges
            .iter()
            .find(|r| r.violated_by(self.out[r.column]));
        match outside {
            None => Ok(()),
            Some(r) => Err(SolveError::OutOfRange {
                t,
                column: r.column,
                value: self.out[r.column],
                min: r.min,
                max: r.max,
            }),
        }
    }

    fn roots(&self, t: f64, x: &[f64]) -> Vec<f64> {
        let mut g = vec![0.0; self.g_prev.len()];
        if !g.is_empty() {
            self.counters.roots.set(self.counters.roots.get() + 1);
            self.model.borrow().roots(t, x, &mut g);
        }
        g
    }

    /// Evaluates the right-hand side outside the solver (at restarts), NaN-checked.
    fn check_rhs(&self, t: f64, x: &[f64]) -> Result<Vec<f64>, SolveError> {
        let mut dx = vec![0.0; self.n];
        self.counters.rhs.set(self.counters.rhs.get() + 1);
        self.model.borrow().rhs(t, x, &mut dx);
        match dx.iter().position(|v| !v.is_finite()) {
            None => Ok(dx),
            Some(index) => Err(SolveError::NonFinite {
                t,
                index,
                x: x.to_vec(),
                in_rhs: true,
            }),
        }
    }
}

/// A state from an event or a step must be finite.
fn check_state(t: f64, x: &[f64]) -> Result<(), SolveError> {
    match x.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(index) => Err(SolveError::NonFinite {
            t,
            index,
            x: x.to_vec(),
            in_rhs: false,
        }),
    }
}

mod algebraic;
mod crossing;
mod stepping;
