//! A sweep's model analysed and compiled once: the swept parameters, and those computed
//! from them, are tunable (`structure/tunable.rs`); each point takes a copy of the compiled
//! model, sets its values ([`CompiledModel::retune`]) and runs it. The threads share the
//! flat model and the analysis read-only and clone the compiled model from one template
//! (behind a lock: its user functions remember their last failure, so it is not `Sync`).
//! When the compiled model cannot take new values, [`CompiledOnce::prepare`] says why and
//! the points are compiled one by one. Reads the plan; writes nothing but results.

use std::sync::Mutex;
use std::time::Duration;

use super::run::{Plan, first_error, measures};
use super::window::WindowReader;
use crate::diagnostics::{Report, run_failure_diagnostic};
use crate::flat::{FlatModel, VarId};
use crate::pipeline::{self, Error, TunableModel};
use crate::runtime::{CompiledModel, RetuneError};
use crate::structure::{Analysis, StructureError, StructureErrorKind};

/// How the points' models were compiled, for the sweep's summary.
#[derive(Clone, Debug, PartialEq)]
pub enum Compilation {
    /// Once, with the swept parameters tunable; the wall time of analysing and compiling.
    Once { wall: Duration },
    /// Each point on its own, and why.
    PerPoint { reason: String },
}

impl Compilation {
    /// One line for the summary.
    pub fn describe(&self) -> String {
        match self {
            Compilation::Once { wall } => format!(
                "compiled once ({:.1} ms to analyse and compile), each point re-run with its parameter values",
                wall.as_secs_f64() * 1e3
            ),
            Compilation::PerPoint { reason } => {
                format!("compiled per point: {reason}")
            }
        }
    }
}

/// The model compiled once, shared by the points.
pub struct CompiledOnce {
    flat: FlatModel,
    analysis: Analysis,
    swept: Vec<VarId>,
    template: Mutex<CompiledModel>,
}

impl CompiledOnce {
    /// Analyses and compiles the model with the swept parameters tunable, at the values of
    /// the first point; `None` (and why) if the compiled model could not take new values.
    pub fn prepare(plan: &Plan, points: &[Vec<f64>]) -> (Option<CompiledOnce>, Compilation) {
        let per_point = |reason: String| (None, Compilation::PerPoint { reason });
        let Some(first) = points.first() else {
            return per_point("no points".into());
        };
        let swept: Vec<String> = plan.axes.iter().map(|a| a.name.clone()).collect();
        let model = match pipeline::compile_tunable(plan.flat.clone(), &plan.sets(first), &swept) {
            Ok(model) => model,
            Err(e) => return per_point(compile_failure(plan, e)),
        };
        let untunable = &model.compiled.tuning.untunable;
        if !untunable.is_empty() {
            return per_point(untunable.join("; "));
        }
        let wall = model.analyse_wall + model.compile_wall;
        let TunableModel {
            flat,
            analysis,
            compiled,
            swept,
            ..
        } = model;
        let template = Mutex::new(compiled);
        let once = CompiledOnce {
            flat,
            analysis,
            swept,
            template,
        };
        (Some(once), Compilation::Once { wall })
    }

    /// One point: a copy of the compiled model with the point's values, simulated.
    pub fn simulate(&self, plan: &Plan, values: &[f64]) -> Result<Vec<f64>, String> {
        let mut compiled = match self.template.lock() {
            Ok(template) => template.clone(),
            Err(_) => return Err("another point panicked while copying the model".into()),
        };
        let options = plan.point_options(values);
        let mut report = Report::new();
        let assignments: Vec<_> = (self.swept.iter().copied())
            .zip(values.iter().copied())
            .collect();
        if let Err(e) = compiled.retune(&assignments) {
            report.add(&[self.retune_error(e)]);
            return Err(first_error(plan, &report));
        }
        let mut reader = WindowReader::new(plan.window_from, options.vars.clone());
        let (flat, analysis) = (&self.flat, &self.analysis);
        match pipeline::simulate_compiled(flat, analysis, compiled, &options, &mut reader) {
            Err(e) => report.add(&[e]),
            Ok(outcome) => {
                if let Some(f) = &outcome.failure {
                    let diagnostic = run_failure_diagnostic(f, outcome.stats.end_time);
                    report.diagnostics.push(diagnostic);
                }
            }
        }
        if report.has_errors() {
            return Err(first_error(plan, &report));
        }
        measures(plan, &reader)
    }

    /// A parameter without a value at this point: the error lowering would have given.
    fn retune_error(&self, e: RetuneError) -> Error {
        let flat = &self.flat;
        let (v, problem) = match e {
            RetuneError::Parameter(v, problem) => (v, problem),
            RetuneError::NotTunable(v) => {
                let name = flat.variable(v).name.clone();
                let kind = StructureErrorKind::Unsupported {
                    construct: format!("a new value of `{name}`, which is not tunable (a bug)"),
                };
                return Error::Structure(StructureError::new(kind, Default::default()));
            }
        };
        let var = flat.variable(v);
        let name = var.name.clone();
        let kind = StructureErrorKind::ParameterValue { name, problem };
        Error::Structure(StructureError::new(kind, var.origin.clone()))
    }
}

/// Why the tunable model did not compile: its first error, on one line.
fn compile_failure(plan: &Plan, e: Error) -> String {
    let mut report = Report::new();
    report.add(&[e]);
    format!(
        "the model with tunable parameters does not compile ({})",
        first_error(plan, &report)
    )
}
