//! Running the points of a sweep: the model is flattened once; each point applies its
//! parameter values to a copy of the flat model (as `--set` does), and is analysed, compiled
//! and simulated once, in parallel on a rayon pool. The analysis folds parameter values into
//! the equations (structure/expr.rs), so a compiled model cannot take new values: every
//! point compiles its own. Parameters that fix the structure were decided during
//! instantiation and are no longer read by any equation: sweeping one is refused
//! ([`check_axes`]). Reads the flat model; writes nothing but the results it returns.

use std::time::{Duration, Instant};

use rayon::prelude::*;

use super::grid::Axis;
use super::measure::Measure;
use super::window::WindowReader;
use crate::diagnostics::Report;
use crate::diagnostics::{SourceMap, ToolError};
use crate::flat::{Equation, EquationKind, FlatExpr, FlatModel, VarId, Variability};
use crate::pipeline::SimulateOptions;
use crate::solve::Method;

/// Everything the points share.
pub struct Plan {
    pub flat: FlatModel,
    /// The sources the flat model was read from: the points' errors point into them.
    pub sources: SourceMap,
    pub axes: Vec<Axis>,
    pub measures: Vec<Measure>,
    pub run: RunOptions,
    /// Statistics are taken from this time on (`NEG_INFINITY`: the whole run).
    pub window_from: f64,
}

/// The simulation options every point runs with.
#[derive(Clone, Debug)]
pub struct RunOptions {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub interval: Option<f64>,
    pub tolerance: Option<f64>,
    pub method: Method,
    /// `--set` values common to all points (a swept value overrides one).
    pub sets: Vec<(String, f64)>,
    /// Wall-clock limit of one point.
    pub timeout: Option<Duration>,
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
}

/// Every point, on `jobs` threads; the results come back in the order of `points`, whatever
/// the number of threads. `done` is called after each point (the progress bar). If the
/// threads cannot be started, the points run one after the other.
pub fn run_points(
    plan: &Plan,
    points: &[Vec<f64>],
    jobs: usize,
    done: &(dyn Fn() + Sync),
) -> Vec<PointResult> {
    let one = |p: &Vec<f64>| {
        let result = run_point(plan, p);
        done();
        result
    };
    match rayon::ThreadPoolBuilder::new().num_threads(jobs).build() {
        Ok(pool) => pool.install(|| points.par_iter().map(one).collect()),
        Err(_) => points.iter().map(one).collect(),
    }
}

/// One point; a panic inside hydrosim becomes the point's error, so the sweep goes on.
pub fn run_point(plan: &Plan, values: &[f64]) -> PointResult {
    let clock = Instant::now();
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| simulate(plan, values)));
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

fn simulate(plan: &Plan, values: &[f64]) -> Result<Vec<f64>, String> {
    let run = &plan.run;
    let mut sets = run.sets.clone();
    sets.extend(
        plan.axes
            .iter()
            .map(|a| a.name.clone())
            .zip(values.iter().copied()),
    );
    let needed = plan.needed_variables();
    let options = SimulateOptions {
        start: run.start,
        stop: run.stop,
        interval: run.interval,
        tolerance: run.tolerance,
        method: run.method,
        sets,
        vars: needed.clone(),
        deadline: run.timeout.and_then(|d| Instant::now().checked_add(d)),
        ..SimulateOptions::default()
    };
    let mut reader = WindowReader::new(plan.window_from, needed.clone());
    let mut report = Report::new();
    let outcome = report.simulate(plan.flat.clone(), &options, &mut reader);
    if outcome.is_none_or(|o| o.failure.is_some()) {
        let rendered = crate::diagnostics::render(&plan.sources, &report.diagnostics);
        return Err(first_line(&rendered));
    }
    if let Some(row) = reader.bad_row() {
        return Err(format!("a result row could not be read (a bug): {row}"));
    }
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

/// Refuses a swept name that is not a parameter, or a parameter no equation, binding or
/// attribute reads: one that fixed the structure (an array size, a conditional component,
/// an if-equation's condition) was decided during instantiation, so every point would
/// silently be the same model.
pub fn check_axes(flat: &FlatModel, axes: &[Axis]) -> Result<(), ToolError> {
    let read = variables_read(flat);
    for axis in axes {
        let Some(id) = flat.find(&axis.name) else {
            let names = (flat.variables.iter())
                .filter(|v| v.variability == Variability::Parameter)
                .map(|v| v.name.as_str());
            let hint = crate::instantiate::suggestions(&axis.name, names);
            return Err(ToolError::new(
                "E0602",
                format!("--param: the model has no parameter `{}`", axis.name),
            )
            .with_suggestions(&hint));
        };
        if flat.variable(id).variability != Variability::Parameter {
            let message = format!("--param: `{}` is not a parameter", axis.name);
            return Err(ToolError::new("E0602", message));
        }
        if !read[id.0 as usize] {
            let message = format!(
                "--param: no equation reads `{}`: it fixes the structure of the model (or is unused), so sweeping it would repeat one model",
                axis.name
            );
            return Err(ToolError::new("E0602", message).with_note(
                "a parameter used for an array size, a conditional component or an if-equation's condition is decided when the model is instantiated; give it as a modifier of a model that extends this one",
            ));
        }
    }
    Ok(())
}

/// Per flat variable: whether an equation, a binding or an attribute reads it.
fn variables_read(flat: &FlatModel) -> Vec<bool> {
    let mut ids = Vec::new();
    for e in flat.equations.iter().chain(&flat.initial_equations) {
        equation_reads(e, &mut ids);
    }
    for v in &flat.variables {
        let a = &v.attributes;
        let exprs = [&v.binding, &a.start, &a.min, &a.max, &a.nominal];
        exprs
            .into_iter()
            .flatten()
            .for_each(|e| e.variables(&mut ids));
    }
    let mut read = vec![false; flat.variables.len()];
    for VarId(i) in ids {
        read[i as usize] = true;
    }
    read
}

fn equation_reads(e: &Equation, out: &mut Vec<VarId>) {
    let branches = |bs: &[(FlatExpr, Vec<Equation>)], out: &mut Vec<VarId>| {
        for (c, eqs) in bs {
            c.variables(out);
            eqs.iter().for_each(|e| equation_reads(e, out));
        }
    };
    match &e.kind {
        EquationKind::Equal(a, b) => {
            a.variables(out);
            b.variables(out);
        }
        EquationKind::FlowSum(terms) => out.extend(terms.iter().map(|(_, v)| *v)),
        EquationKind::If {
            branches: bs,
            otherwise,
        } => {
            branches(bs, out);
            otherwise.iter().for_each(|e| equation_reads(e, out));
        }
        EquationKind::When { branches: bs } => branches(bs, out),
        EquationKind::Reinit(v, x) => {
            out.push(*v);
            x.variables(out);
        }
        EquationKind::Assert {
            condition, message, ..
        } => {
            condition.variables(out);
            message.variables(out);
        }
        EquationKind::Terminate(m) => m.variables(out),
    }
}

/// Refuses a measure of a variable that is not a result column.
pub fn check_measures(flat: &FlatModel, measures: &[Measure]) -> Result<(), ToolError> {
    for (_, name) in measures.iter().flat_map(|m| &m.calls) {
        let variable = flat.find(name).map(|id| flat.variable(id));
        let message = match variable.map(|v| v.variability) {
            Some(Variability::Continuous | Variability::Discrete) => continue,
            Some(_) => format!("--measure: `{name}` is a parameter or constant, not a result"),
            None => format!("--measure: the model has no variable `{name}`"),
        };
        let names = (flat.variables.iter())
            .filter(|v| {
                matches!(
                    v.variability,
                    Variability::Continuous | Variability::Discrete
                )
            })
            .map(|v| v.name.as_str());
        let hint = crate::instantiate::suggestions(name, names);
        return Err(ToolError::new("E0604", message).with_suggestions(&hint));
    }
    Ok(())
}
