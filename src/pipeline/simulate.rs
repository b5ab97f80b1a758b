//! The stages after instantiation, as `hydrosim simulate` runs them: parameter overrides,
//! structural analysis, compilation, the solver options, integration with results streamed
//! to a CSV writer, and the failure of a run that stopped early (plain data, see
//! `failure`). Reads the flat model; writes only to the writer it is given.

use std::cell::RefCell;
use std::io::Write;
use std::rc::Rc;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use super::Error;
use super::failure::{self, RunFailure};
use crate::flat::{FlatExpr, FlatModel, Variability};
use crate::output::{CsvSink, select_columns};
use crate::runtime::{CompiledModel, SimModel};
use crate::solve::{self, Method, Progress, SolverOptions, Stats};
use crate::structure::Analysis;

/// What the command line may override; `None` takes the model's `experiment` annotation.
#[derive(Clone, Debug)]
pub struct SimulateOptions {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub interval: Option<f64>,
    pub tolerance: Option<f64>,
    pub method: Method,
    /// `--backend`: how the tapes are evaluated.
    pub backend: crate::jit::Backend,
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
            backend: crate::jit::Backend::default(),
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

/// A warning naming each redundant initial equation (spec 8.6: an over-determined
/// initialization, accepted because it held), none when the run refused them.
fn redundant_notes(
    analysis: &Analysis,
    flat: &FlatModel,
    outcome: &SimulationOutcome,
) -> Vec<String> {
    let refused = (outcome.failure.as_ref())
        .is_some_and(|f| matches!(f.kind, failure::RunFailureKind::InconsistentInit { .. }));
    let init = &analysis.init;
    if refused || init.redundant == 0 {
        return Vec::new();
    }
    let extra = &init.equations[init.equations.len() - init.redundant..];
    let texts: Vec<String> = (extra.iter())
        .map(|eq| {
            format!(
                "`{}`",
                crate::structure::equation_text(&analysis.dae, flat, eq.expr)
            )
        })
        .collect();
    vec![format!(
        "the initialization has {} equations for {} unknowns: {} {} what the others determine and {} at their solution (redundant, spec 8.6)",
        init.equations.len(),
        init.equations.len() - init.redundant,
        texts.join(", "),
        if init.redundant == 1 {
            "restates"
        } else {
            "restate"
        },
        if init.redundant == 1 { "holds" } else { "hold" },
    )]
}

/// Simulates `flat`, writing CSV to `out`: set parameters -> analyse -> compile -> solve
/// (-> write). A model error stops it; a run that fails part-way is an outcome with
/// `failure` set.
pub fn simulate(
    mut flat: FlatModel,
    opts: &SimulateOptions,
    out: &mut dyn Write,
) -> Result<SimulationOutcome, Error> {
    set_parameters(&mut flat, &opts.sets)?;
    let clock = Instant::now();
    let analysis = analyse(&flat)?;
    // Index reduction may add derivative variables (`der(x)`): they are results too.
    flat.variables
        .extend(analysis.sorted.auxiliary.iter().cloned());
    let analyse_wall = clock.elapsed();
    let clock = Instant::now();
    let mut compiled = compile(&flat, &analysis)?;
    let notes = crate::jit::select(&mut compiled, opts.backend);
    let compile_wall = clock.elapsed();
    let solver = solver_options(&flat, opts)?;
    let mut outcome = solve(&flat, &analysis, compiled, solver, &opts.vars, out)?;
    outcome.messages.splice(0..0, notes);
    outcome
        .messages
        .splice(0..0, redundant_notes(&analysis, &flat, &outcome));
    outcome.analyse_wall = analyse_wall;
    outcome.compile_wall = compile_wall;
    Ok(outcome)
}

/// Stage 4: the structural analysis.
pub fn analyse(flat: &FlatModel) -> Result<Analysis, Error> {
    crate::structure::analyse(flat).map_err(Error::Structure)
}

/// Stage 5: the sorted system compiled to tapes.
pub fn compile(flat: &FlatModel, analysis: &Analysis) -> Result<CompiledModel, Error> {
    crate::runtime::compile(flat, analysis).map_err(Error::Compile)
}

/// Stage 6: integrates `compiled` with `solver`, the columns `vars` selects streamed to
/// `out` (stage 7, [`write`]). What stopped a run early is described from the model as it
/// was then.
pub fn solve(
    flat: &FlatModel,
    analysis: &Analysis,
    compiled: CompiledModel,
    mut solver: SolverOptions,
    vars: &[String],
    out: &mut dyn Write,
) -> Result<SimulationOutcome, Error> {
    // The model stops the run through the same flag as Ctrl-C (a failed assert).
    let stop = solver
        .interrupt
        .get_or_insert_with(Default::default)
        .clone();
    let mut model = SimModel::new(compiled, solver.start);
    model.stop_flag = Some(stop);
    let (mut sink, columns) = write(out, &model.column_names(), vars)?;
    let model = Rc::new(RefCell::new(model));
    let result = solve::integrate_shared(model.clone(), &solver, &mut sink);
    let _ = sink.flush();
    let model = model.borrow();
    let (stats, mut failure) = match result {
        Ok(stats) => (stats, None),
        Err(f) => {
            let cx = failure::Context {
                model: &model,
                analysis,
                flat,
                method: Some(method_name(solver.method)),
            };
            (f.stats, Some(failure::describe(&f.error, &cx)))
        }
    };
    if failure.is_none() && model.assert_failed {
        let message = stats.terminated.clone().unwrap_or_default();
        failure = Some(failure::assertion(stats.end_time, &message));
    }
    Ok(SimulationOutcome {
        stats,
        analyse_wall: Default::default(),
        compile_wall: Default::default(),
        failure,
        messages: model.messages.clone(),
        columns,
        options: solver,
    })
}

/// Stage 7: the CSV sink for the columns `vars` selects among `names`, and how many.
pub fn write<'w>(
    out: &'w mut dyn Write,
    names: &[String],
    vars: &[String],
) -> Result<(CsvSink<&'w mut dyn Write>, usize), Error> {
    let (columns, unmatched) = select_columns(names, vars);
    if !unmatched.is_empty() {
        return Err(Error::UnmatchedVars {
            patterns: unmatched,
        });
    }
    let ncolumns = columns.len();
    let sink = CsvSink::new(out, names, columns).map_err(|e| Error::CannotWrite {
        error: e.to_string(),
    })?;
    Ok((sink, ncolumns))
}

/// `--set name=value`: the parameter's binding becomes the value; parameters computed
/// from it follow. A structural parameter (its value fixed an array size, a condition, ...
/// during instantiation) is an error: the value would change nothing it fixed.
pub fn set_parameters(flat: &mut FlatModel, sets: &[(String, f64)]) -> Result<(), Error> {
    for (name, value) in sets {
        let Some(id) = flat.find(name) else {
            let names = flat
                .variables
                .iter()
                .filter(|v| v.variability == Variability::Parameter)
                .map(|v| v.name.as_str());
            let suggestions = crate::instantiate::suggestions(name, names);
            let name = name.clone();
            return Err(Error::UnknownParameter { name, suggestions });
        };
        let var = &mut flat.variables[id.0 as usize];
        if var.variability != Variability::Parameter {
            return Err(Error::NotParameter { name: name.clone() });
        }
        if let Some(fixed) = flat.structural.get(&id) {
            let (name, fixed) = (name.clone(), fixed.clone());
            return Err(Error::StructuralParameter { name, fixed });
        }
        var.binding = Some(FlatExpr::real(*value));
    }
    Ok(())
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
/// intervals, tolerance 1e-6); an output grid of more than [`MAX_GRID_ROWS`] is an error.
pub fn solver_options(flat: &FlatModel, opts: &SimulateOptions) -> Result<SolverOptions, Error> {
    let e = &flat.experiment;
    let start = opts.start.or(e.start_time).unwrap_or(0.0);
    let stop = opts.stop.or(e.stop_time).unwrap_or(start + 1.0);
    let interval = opts
        .interval
        .or(e.interval)
        .unwrap_or((stop - start) / 500.0);
    let rows = (stop - start) / interval;
    if rows > MAX_GRID_ROWS {
        let limit = MAX_GRID_ROWS;
        return Err(Error::TooManyRows {
            interval,
            start,
            stop,
            rows,
            limit,
        });
    }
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
    Ok(solver)
}
