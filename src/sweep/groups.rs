//! Which points of a sweep share a compiled model. First the model is compiled with every
//! swept parameter tunable; if new values of some would not reach all their uses (a sample
//! interval, a delay time, ...: `runtime/tuning.rs`), each swept parameter is tried alone,
//! the ones refused are compiled per value (one model per combination of their values,
//! built when a point first needs it) and the others stay tunable in each of those models;
//! if none is tunable, every point is compiled on its own. Reads the plan; writes nothing
//! but the results of the points.

use std::collections::BTreeMap;
use std::sync::OnceLock;
use std::time::Duration;

use super::once::CompiledOnce;
use super::run::Plan;

/// How the points' models were compiled, for the sweep's summary.
#[derive(Clone, Debug, PartialEq)]
pub enum Compilation {
    /// Once, with the swept parameters tunable; the wall time of analysing and compiling.
    Once { wall: Duration },
    /// Once per combination of values of the `fixed` parameters (`models` of them), the
    /// other swept parameters tunable in each; `reason` says why those are not.
    PerValue {
        fixed: Vec<String>,
        models: usize,
        reason: String,
    },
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
            Compilation::PerValue {
                fixed,
                models,
                reason,
            } => {
                let names: Vec<String> = fixed.iter().map(|n| format!("`{n}`")).collect();
                format!(
                    "compiled once per value of {} ({models} models), the other parameters re-run with their values: {reason}",
                    names.join(", ")
                )
            }
            Compilation::PerPoint { reason } => format!("compiled per point: {reason}"),
        }
    }
}

/// The compiled models the points share.
pub struct Groups {
    /// The axes compiled per value, whose values pick a point's model.
    fixed: Vec<usize>,
    /// The axes tunable in every model.
    tunable: Vec<usize>,
    index: BTreeMap<Vec<u64>, usize>,
    models: Vec<OnceLock<Result<CompiledOnce, String>>>,
}

impl Groups {
    /// The models for `points`, and how they are compiled; `None` if each point is
    /// compiled on its own.
    pub fn prepare(plan: &Plan, points: &[Vec<f64>]) -> (Option<Groups>, Compilation) {
        let per_point = |reason: String| (None, Compilation::PerPoint { reason });
        let Some(first) = points.first() else {
            return per_point("no points".into());
        };
        let all: Vec<usize> = (0..plan.axes.len()).collect();
        let reason = match CompiledOnce::build(plan, &all, first) {
            Ok(once) => {
                let wall = once.wall;
                let groups = Groups::new(Vec::new(), all, points, Some(once));
                return (Some(groups), Compilation::Once { wall });
            }
            Err(reason) => reason,
        };
        let mut reasons = Vec::new();
        let (mut tunable, mut fixed) = (Vec::new(), Vec::new());
        for a in all {
            match CompiledOnce::build(plan, &[a], first) {
                Ok(_) => tunable.push(a),
                Err(why) => {
                    reasons.push(format!("`{}`: {why}", plan.axes[a].name));
                    fixed.push(a);
                }
            }
        }
        let once = match (
            tunable.is_empty(),
            CompiledOnce::build(plan, &tunable, first),
        ) {
            (false, Ok(once)) => once,
            _ => return per_point(reason),
        };
        let names = fixed.iter().map(|&a| plan.axes[a].name.clone()).collect();
        let groups = Groups::new(fixed, tunable, points, Some(once));
        let compilation = Compilation::PerValue {
            fixed: names,
            models: groups.models.len(),
            reason: reasons.join("; "),
        };
        (Some(groups), compilation)
    }

    /// `first`, compiled for `points[0]`, is the model of its group.
    fn new(
        fixed: Vec<usize>,
        tunable: Vec<usize>,
        points: &[Vec<f64>],
        first: Option<CompiledOnce>,
    ) -> Groups {
        let mut groups = Groups {
            fixed,
            tunable,
            index: BTreeMap::new(),
            models: Vec::new(),
        };
        for p in points {
            let next = groups.index.len();
            groups.index.entry(groups.key(p)).or_insert(next);
        }
        groups.models = (0..groups.index.len()).map(|_| OnceLock::new()).collect();
        if let (Some(once), Some(model)) = (first, groups.models.first()) {
            let _ = model.set(Ok(once));
        }
        groups
    }

    fn key(&self, values: &[f64]) -> Vec<u64> {
        self.fixed.iter().map(|&a| values[a].to_bits()).collect()
    }

    /// One point on the model of its group; `None` if that model could not be compiled
    /// (the point is then run on its own).
    pub fn simulate(&self, plan: &Plan, values: &[f64]) -> Option<Result<Vec<f64>, String>> {
        let group = *self.index.get(&self.key(values))?;
        let model = self.models[group]
            .get_or_init(|| CompiledOnce::build(plan, &self.tunable, values))
            .as_ref()
            .ok()?;
        Some(model.simulate(plan, values))
    }
}
