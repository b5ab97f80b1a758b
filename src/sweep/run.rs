//! Running the points of a sweep, in parallel on a rayon pool. The model is flattened once
//! and, where the structure allows, analysed and compiled once with the swept parameters
//! tunable (`once`): each point runs a copy of the compiled model with its own values.
//! Where it does not (a sample interval, a delay time, a min/max or a time rate that reads a
//! swept parameter, or the tunable model does not compile), the model is compiled once per
//! value of the parameters it cannot tune (`groups`), or each point applies its values to a
//! copy of the flat model (as `--set` does) and is analysed, compiled and simulated on its
//! own. Parameters that fix the structure were decided during instantiation and are
//! no longer read by any equation: sweeping one is refused (`check`). Reads the flat
//! model; writes nothing but the results it returns.

use std::time::{Duration, Instant};

use rayon::prelude::*;

use super::grid::Axis;
use super::groups::{Compilation, Groups};
use super::measure::Measure;
use super::window::WindowReader;
use crate::diagnostics::Report;
use crate::diagnostics::SourceMap;
use crate::flat::FlatModel;
use crate::pipeline::SimulateOptions;

/// Everything the points share.
pub struct Plan {
    pub flat: FlatModel,
    /// The sources the flat model was read from: the points' errors point into them.
    pub sources: SourceMap,
    pub axes: Vec<Axis>,
    pub measures: Vec<Measure>,
    /// The options every point runs with; `sets` are the values common to all points (a
    /// swept value overrides one). `vars` and `deadline` are set per point.
    pub run: SimulateOptions,
    /// Wall-clock limit of one point.
    pub timeout: Option<Duration>,
    /// Statistics are taken from this time on (`NEG_INFINITY`: the whole run).
    pub window_from: f64,
}

/// The outcome of one point.
#[derive(Clone, Debug)]
pub struct PointResult {
    /// One per axis.
    pub values: Vec<f64>,
    /// One per measure; empty when the point failed.
    pub measures: Vec<f64>,
    /// The first line of the error, for a failed point.
    pub error: Option<String>,
    pub wall: Duration,
}

impl Plan {
    /// The result variables the measures read, each once, in order of first use.
    pub fn needed_variables(&self) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for (_, name) in self.measures.iter().flat_map(|m| &m.calls) {
            if !names.contains(name) {
                names.push(name.clone());
            }
        }
        names
    }

    /// The run's start and stop time, as `simulate` chooses them.
    pub fn time_span(&self) -> (f64, f64) {
        let e = &self.flat.experiment;
        let start = self.run.start.or(e.start_time).unwrap_or(0.0);
        let stop = self.run.stop.or(e.stop_time).unwrap_or(start + 1.0);
        (start, stop)
    }

    /// The `--set` values of one point: the common ones, then the swept ones.
    pub fn sets(&self, values: &[f64]) -> Vec<(String, f64)> {
        let mut sets = self.run.sets.clone();
        let swept = self.axes.iter().map(|a| a.name.clone());
        sets.extend(swept.zip(values.iter().copied()));
        sets
    }

    /// The options of one point's run, starting now.
    pub fn point_options(&self, values: &[f64]) -> SimulateOptions {
        SimulateOptions {
            sets: self.sets(values),
            vars: self.needed_variables(),
            deadline: self.timeout.and_then(|d| Instant::now().checked_add(d)),
            ..self.run.clone()
        }
    }
}

/// Every point, on `jobs` threads; the results come back in the order of `points`, whatever
/// the number of threads, with how the model was compiled. `done` is called after each
/// point (the progress bar). If the threads cannot be started, the points run one after
/// the other.
pub fn run_points(
    plan: &Plan,
    points: &[Vec<f64>],
    jobs: usize,
    done: &(dyn Fn() + Sync),
) -> (Vec<PointResult>, Compilation) {
    let (groups, compilation) = Groups::prepare(plan, points);
    let one = |p: &Vec<f64>| {
        let result = run_point(plan, groups.as_ref(), p);
        done();
        result
    };
    let results = match rayon::ThreadPoolBuilder::new().num_threads(jobs).build() {
        Ok(pool) => pool.install(|| points.par_iter().map(one).collect()),
        Err(_) => points.iter().map(one).collect(),
    };
    (results, compilation)
}

/// One point; a panic inside hydrosim becomes the point's error, so the sweep goes on.
pub fn run_point(plan: &Plan, groups: Option<&Groups>, values: &[f64]) -> PointResult {
    let clock = Instant::now();
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let shared = groups.and_then(|g| g.simulate(plan, values));
        shared.unwrap_or_else(|| simulate(plan, values))
    }));
    let (measures, error) = match outcome {
        Ok(Ok(measures)) => (measures, None),
        Ok(Err(error)) => (Vec::new(), Some(error)),
        Err(panic) => {
            let text = (panic.downcast_ref::<String>().cloned())
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            (
                Vec::new(),
                Some(format!("hydrosim panicked (a bug): {text}")),
            )
        }
    };
    PointResult {
        values: values.to_vec(),
        measures,
        error,
        wall: clock.elapsed(),
    }
}

/// One point analysed, compiled and simulated on its own.
fn simulate(plan: &Plan, values: &[f64]) -> Result<Vec<f64>, String> {
    let options = plan.point_options(values);
    let mut reader = WindowReader::new(plan.window_from, options.vars.clone());
    let mut report = Report::new();
    let outcome = report.simulate(plan.flat.clone(), &options, &mut reader);
    if outcome.is_none_or(|o| o.failure.is_some()) {
        return Err(first_error(plan, &report));
    }
    measures(plan, &reader)
}

/// The first error of a point's report, on one line.
pub(super) fn first_error(plan: &Plan, report: &Report) -> String {
    first_line(&crate::diagnostics::render(
        &plan.sources,
        &report.diagnostics,
    ))
}

/// The measures of a run from the rows `reader` took.
pub(super) fn measures(plan: &Plan, reader: &WindowReader) -> Result<Vec<f64>, String> {
    if let Some(row) = reader.bad_row() {
        return Err(format!("a result row could not be read (a bug): {row}"));
    }
    let needed = plan.needed_variables();
    let measures = plan.measures.iter().map(|m| {
        let calls: Vec<f64> = (m.calls.iter())
            .map(|(kind, name)| {
                let index = needed.iter().position(|n| n == name).unwrap_or_default();
                reader.value(index, *kind)
            })
            .collect();
        m.evaluate(&calls)
    });
    Ok(measures.collect())
}

/// The message of the first error, and where it points (`error[E0531]: ... (at A.mo:10:3)`).
fn first_line(rendered: &str) -> String {
    let mut lines = rendered.lines();
    let message = lines.next().unwrap_or("the run failed").trim().to_string();
    match lines.next().and_then(|l| l.trim().strip_prefix("--> ")) {
        Some(place) => format!("{message} (at {place})"),
        None => message,
    }
}
