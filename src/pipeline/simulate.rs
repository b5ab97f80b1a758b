//! `hydrosim simulate` as a library call: parameter overrides, structural analysis,
//! compilation, integration with results streamed to a writer, and a failure report that
//! names the time, the equations and the variables involved. Reads the flat model;
//! writes only to the writer it is given.

use std::cell::RefCell;
use std::io::Write;
use std::rc::Rc;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use codespan_reporting::diagnostic::Diagnostic;

use super::Report;
use super::failure::{self, RunFailure};
use crate::diagnostics;
use crate::flat::{FlatExpr, FlatModel, Variability};
use crate::output::{CsvSink, select_columns};
use crate::runtime::{SimModel, compile};
use crate::solve::{self, Method, Progress, SolverOptions, Stats};
use crate::structure::{Analysis, analyse};

/// What the command line may override; `None` takes the model's `experiment` annotation.
#[derive(Clone, Debug)]
pub struct SimulateOptions {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub interval: Option<f64>,
    pub tolerance: Option<f64>,
    pub method: Method,
    /// `--set name=value` for parameters.
    pub sets: Vec<(String, f64)>,
    /// `--vars` glob patterns; empty = every variable.
    pub vars: Vec<String>,
    /// Passed on to [`SolverOptions::deadline`]: the run stops there (a failure, rows kept).
    pub deadline: Option<Instant>,
    /// Passed on to [`SolverOptions::interrupt`].
    pub interrupt: Option<Arc<AtomicBool>>,
    /// Passed on to [`SolverOptions::progress`].
    pub progress: Option<Arc<dyn Progress>>,
}

impl Default for SimulateOptions {
    fn default() -> SimulateOptions {
        SimulateOptions {
            start: None,
            stop: None,
            interval: None,
            tolerance: None,
            method: Method::Bdf,
            sets: Vec::new(),
            vars: Vec::new(),
            deadline: None,
            interrupt: None,
            progress: None,
        }
    }
}

/// How a run ended. `failure` is set when it stopped early; the rows written until then
/// stay in the output.
#[derive(Debug)]
pub struct SimulationOutcome {
    pub stats: Stats,
    /// Wall time of the structural analysis and of compiling to tapes.
    pub analyse_wall: std::time::Duration,
    pub compile_wall: std::time::Duration,
    pub failure: Option<RunFailure>,
    pub messages: Vec<String>,
    pub columns: usize,
    pub options: SolverOptions,
}

impl Report {
    /// Runs the structural analysis; its error becomes a diagnostic.
    pub fn analyse(&mut self, flat: &FlatModel) -> Option<Analysis> {
        match analyse(flat) {
            Ok(a) => Some(a),
            Err(e) => {
                self.diagnostics.push(diagnostics::structure_diagnostic(&e));
                None
            }
        }
    }

    /// Simulates `flat`, writing CSV to `out`. Model errors become diagnostics (and
    /// `None`); a run that fails part-way is an outcome with `failure` set.
    pub fn simulate(
        &mut self,
        mut flat: FlatModel,
        opts: &SimulateOptions,
        out: &mut dyn Write,
    ) -> Option<SimulationOutcome> {
        self.apply_sets(&mut flat, &opts.sets)?;
        let clock = std::time::Instant::now();
        let mut analysis = self.analyse(&flat)?;
        let analyse_wall = clock.elapsed();
        let clock = std::time::Instant::now();
        let compiled = match compile(
            &flat,
            &mut analysis.dae,
            &analysis.sorted,
            &analysis.aliases,
            &analysis.init,
        ) {
            Ok(c) => c,
            Err(e) => {
                return self.fail_plain("E0520", format!("the model could not be compiled: {e}"));
            }
        };
        let compile_wall = clock.elapsed();
        let mut solver = solver_options(&flat, opts);
        let rows = (solver.stop - solver.start) / solver.interval;
        if rows > MAX_GRID_ROWS {
            let message = format!(
                "the output interval {:e} s over {} .. {} s gives {rows:.3e} result rows; the limit is {MAX_GRID_ROWS:e}",
                solver.interval, solver.start, solver.stop
            );
            return self.fail_plain("E0524", message);
        }
        // The model stops the run through the same flag as Ctrl-C (a failed assert).
        let stop = solver
            .interrupt
            .get_or_insert_with(Default::default)
            .clone();
        let mut model = SimModel::new(compiled, solver.start);
        model.stop_flag = Some(stop);
        let names = model.column_names();
        let (columns, unmatched) = select_columns(&names, &opts.vars);
        if !unmatched.is_empty() {
            let message = format!("--vars: no variable matches {}", unmatched.join(", "));
            return self.fail_plain("E0521", message);
        }
        let ncolumns = columns.len();
        let mut sink = match CsvSink::new(out, &names, columns) {
            Ok(s) => s,
            Err(e) => return self.fail_plain("E0522", format!("cannot write results: {e}")),
        };
        let model = Rc::new(RefCell::new(model));
        let result = solve::integrate_shared(model.clone(), &solver, &mut sink);
        let _ = sink.flush();
        let model = model.borrow();
        let (stats, mut failure) = match result {
            Ok(stats) => (stats, None),
            Err(f) => {
                let cx = failure::Context {
                    model: &model,
                    analysis: &analysis,
                    flat: &flat,
                    method: Some(method_name(solver.method)),
                };
                (f.stats, Some(failure::describe(&f.error, &cx)))
            }
        };
        if failure.is_none() && model.assert_failed {
            let message = stats.terminated.clone().unwrap_or_default();
            failure = Some(failure::assertion(stats.end_time, &message));
        }
        if let Some(f) = &failure {
            self.diagnostics
                .push(diagnostics::run_failure_diagnostic(f, stats.end_time));
        }
        Some(SimulationOutcome {
            stats,
            analyse_wall,
            compile_wall,
            failure,
            messages: model.messages.clone(),
            columns: ncolumns,
            options: solver,
        })
    }

    fn fail_plain<T>(&mut self, code: &str, message: String) -> Option<T> {
        self.diagnostics
            .push(Diagnostic::error().with_code(code).with_message(message));
        None
    }

    /// `--set name=value`: the parameter's binding becomes the value; parameters computed
    /// from it follow (structural parameters were fixed during instantiation).
    fn apply_sets(&mut self, flat: &mut FlatModel, sets: &[(String, f64)]) -> Option<()> {
        for (name, value) in sets {
            let Some(id) = flat.find(name) else {
                let names = flat
                    .variables
                    .iter()
                    .filter(|v| v.variability == Variability::Parameter)
                    .map(|v| v.name.as_str());
                let hint = crate::instantiate::suggestions(name, names);
                let hint = if hint.is_empty() {
                    String::new()
                } else {
                    format!(" (did you mean {}?)", hint.join(", "))
                };
                return self.fail_plain(
                    "E0523",
                    format!("--set: the model has no parameter `{name}`{hint}"),
                );
            };
            let var = &mut flat.variables[id.0 as usize];
            if var.variability != Variability::Parameter {
                return self.fail_plain("E0523", format!("--set: `{name}` is not a parameter"));
            }
            var.binding = Some(FlatExpr::real(*value));
        }
        Some(())
    }
}

/// The `--method` spelling of a method.
pub fn method_name(method: Method) -> &'static str {
    match method {
        Method::Bdf => "bdf",
        Method::Esdirk34 => "esdirk34",
        Method::TrBdf2 => "tr-bdf2",
    }
}

/// Result rows on the output grid a run may ask for (events add their own rows): ten
/// million rows of one column is 250 MB of CSV.
const MAX_GRID_ROWS: f64 = 1e7;

/// Command line first, then the `experiment` annotation, then defaults (0 to 1 s, 500
/// intervals, tolerance 1e-6).
fn solver_options(flat: &FlatModel, opts: &SimulateOptions) -> SolverOptions {
    let e = &flat.experiment;
    let start = opts.start.or(e.start_time).unwrap_or(0.0);
    let stop = opts.stop.or(e.stop_time).unwrap_or(start + 1.0);
    let interval = opts
        .interval
        .or(e.interval)
        .unwrap_or((stop - start) / 500.0);
    let mut solver = SolverOptions::new(start, stop, interval);
    let tolerance = opts.tolerance.or(e.tolerance).unwrap_or(1e-6);
    solver.rtol = tolerance;
    solver.atol = tolerance;
    solver.method = opts.method;
    // Chattering: 100 events within a millionth of the run (a 100 Hz PWM valve has two per
    // hundredth of a second; a relay that switches its own input has them picoseconds apart).
    solver.max_events_in_window = 100;
    // At least a microsecond (capped at a thousandth of the run): the hysteresis of the
    // relations spaces a relay's events by a few nanoseconds, which in a short run is more
    // than a millionth of it.
    let span = (stop - start).abs();
    solver.event_window = Some((1e-6 * span).max(1e-6f64.min(1e-3 * span)));
    solver.deadline = opts.deadline;
    solver.interrupt = opts.interrupt.clone();
    solver.progress = opts.progress.clone();
    solver
}
