//! A sweep's model analysed and compiled once: the swept parameters, and those computed
//! from them, are tunable (`structure/tunable.rs`); each point takes a copy of the compiled
//! model, sets its values ([`CompiledModel::retune`]) and runs it. The threads share the
//! flat model and the analysis read-only and clone the compiled model from one template
//! (behind a lock: its user functions remember their last failure, so it is not `Sync`).
//! When the compiled model cannot take new values, [`CompiledOnce::build`] says why
//! (`groups` then compiles once per value of the parameters it cannot tune, or per point).
//! Reads the plan; writes nothing but results.

use std::sync::Mutex;
use std::time::Duration;

use super::run::{Plan, first_error, measures};
use super::window::WindowReader;
use crate::diagnostics::{Report, run_failure_diagnostic};
use crate::flat::{FlatModel, VarId};
use crate::pipeline::{self, Error, TunableModel};
use crate::runtime::{CompiledModel, RetuneError};
use crate::structure::{Analysis, StructureError, StructureErrorKind};

/// The model compiled once, shared by the points.
pub struct CompiledOnce {
    flat: FlatModel,
    analysis: Analysis,
    /// The plan's axes that are tunable here, and their parameters.
    axes: Vec<usize>,
    swept: Vec<VarId>,
    template: Mutex<CompiledModel>,
    /// The wall time of analysing and compiling.
    pub wall: Duration,
}

impl CompiledOnce {
    /// Analyses and compiles the model with the parameters of `axes` tunable, at `values`
    /// (a point's, one per axis of the plan); `Err` says why the compiled model could not
    /// take new values of them.
    pub fn build(plan: &Plan, axes: &[usize], values: &[f64]) -> Result<CompiledOnce, String> {
        let swept: Vec<String> = axes.iter().map(|&a| plan.axes[a].name.clone()).collect();
        let model = pipeline::compile_tunable(plan.flat.clone(), &plan.sets(values), &swept)
            .map_err(|e| compile_failure(plan, e))?;
        let untunable = &model.compiled.tuning.untunable;
        if !untunable.is_empty() {
            return Err(untunable.join("; "));
        }
        let wall = model.analyse_wall + model.compile_wall;
        let TunableModel {
            flat,
            analysis,
            compiled,
            swept,
            ..
        } = model;
        Ok(CompiledOnce {
            flat,
            analysis,
            axes: axes.to_vec(),
            swept,
            template: Mutex::new(compiled),
            wall,
        })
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
            .zip(self.axes.iter().map(|&a| values[a]))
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
