//! New values of a compiled model's tunable parameters, for a sweep that compiles once:
//! reads the analysis' tunable parameters, the bindings of the dependent ones and the start
//! and nominal values that read them, and compiles them to one tape; [`CompiledModel::retune`]
//! runs it over the parameter slots and writes the compiled model's parameter values, start
//! and nominal values. Also collects what makes a model untunable: a use of a tunable
//! parameter that is fixed when it is compiled (a sample's start or interval, a delay time,
//! a `min`/`max`, a relation on time whose slope reads one).

use super::compile::{CompiledModel, slot_of};
use crate::flat::{CallFailure, FlatModel, VarId};
use crate::structure::{Attribute, Dae, ParameterProblem};
use crate::symbolic::{Ctx, ExprGraph, ExprId, Mode, Step, Tape, TapeError};

/// How the tunable parameters of a compiled model are set.
#[derive(Clone, Debug)]
pub struct Tuning {
    /// The flat variables of the tunable parameters, ascending.
    pub tunable: Vec<u32>,
    /// Assigns the dependent tunable parameters (in dependency order), then outputs the
    /// values of `outputs`.
    pub tape: Tape,
    /// Per output of the tape: the variable and which of its attributes it is.
    pub outputs: Vec<(u32, Attribute)>,
    /// Why new values would not reach every use of them; empty if they would.
    pub untunable: Vec<String>,
    /// The dependent tunable parameters the tape assigns, in order.
    pub dependents: Vec<u32>,
}

/// The [`Tuning`] of `dae`; `untunable` are the reasons found so far.
pub fn tuning(
    model: &FlatModel,
    dae: &Dae,
    mut untunable: Vec<String>,
) -> Result<Tuning, TapeError> {
    let n = model.variables.len();
    let name = |v: u32| model.variables[v as usize].name.clone();
    let mut steps: Vec<Step> = (dae.tuned_bindings.iter())
        .map(|&(v, expr)| Step::Assign { slot: v.0, expr })
        .collect();
    let mut outputs = Vec::new();
    for t in &dae.tuned_attributes {
        let index = outputs.len() as u32;
        steps.push(Step::Output {
            index,
            expr: t.expr,
        });
        outputs.push((t.var.0, t.attribute));
        let bounded = dae.min[t.var.0 as usize].is_some() || dae.max[t.var.0 as usize].is_some();
        if t.attribute == Attribute::Nominal && bounded {
            untunable.push(format!(
                "the nominal value of `{}`, which scales the check of its min/max, reads a swept parameter",
                name(t.var.0)
            ));
        }
    }
    untunable.sort();
    untunable.dedup();
    Ok(Tuning {
        // the derivative variables of index reduction come after the flagged ones: never tunable
        tunable: (0..n as u32)
            .filter(|v| dae.tunable.get(*v as usize).copied().unwrap_or(false))
            .collect(),
        dependents: dae.tuned_bindings.iter().map(|(v, _)| v.0).collect(),
        tape: Tape::compile(&dae.graph, &steps, &slot_of(n))?,
        outputs,
        untunable,
    })
}

/// The reasons why the delays and samples of `tapes` keep their compiled values: their
/// times read tunable parameters.
pub fn fixed_uses(graph: &ExprGraph, tapes: &[&Tape]) -> Vec<String> {
    let mut out = Vec::new();
    let mut check = |e: ExprId, what: &str| {
        if graph.is_tunable(e) {
            out.push(format!("{what} reads a swept parameter"));
        }
    };
    for tape in tapes {
        for d in tape.delays() {
            check(d.delay_time, "the delay time of a delay()");
            check(d.max_delay, "the maximum delay time of a delay()");
        }
        for s in tape.samples() {
            check(s.start, "the start time of a sample()");
            check(s.interval, "the interval of a sample()");
        }
    }
    out
}

/// Why [`CompiledModel::retune`] could not set new values.
#[derive(Clone, Debug, PartialEq)]
pub enum RetuneError {
    /// The variable is not a tunable parameter of the compiled model.
    NotTunable(VarId),
    /// A parameter computed from the new values has no usable value, as lowering would
    /// have found it (E0503).
    Parameter(VarId, ParameterProblem),
}

impl CompiledModel {
    /// The model with the tunable parameters `values` set: the parameters computed from them
    /// follow (in dependency order), and so do the start and nominal values that read them.
    pub fn retune(&mut self, values: &[(VarId, f64)]) -> Result<(), RetuneError> {
        let mut slots = vec![0.0; self.n_vars];
        for &(slot, x) in &self.parameters {
            slots[slot as usize] = x;
        }
        for &(v, x) in values {
            if self.tuning.tunable.binary_search(&v.0).is_err() {
                return Err(RetuneError::NotTunable(v));
            }
            slots[v.0 as usize] = x;
        }
        let mut outputs = vec![0.0; self.tuning.outputs.len()];
        let failed = self.run_tuning(&mut slots, &mut outputs);
        // The first parameter without a finite value, in dependency order, is the culprit.
        for &v in &self.tuning.dependents {
            let x = slots[v as usize];
            if !x.is_finite() {
                let problem = match &failed {
                    Some(f) => ParameterProblem::CallFailed(Box::new(f.clone())),
                    None => ParameterProblem::NotFinite(x),
                };
                return Err(RetuneError::Parameter(VarId(v), problem));
            }
        }
        for (slot, x) in &mut self.parameters {
            if self.tuning.tunable.binary_search(slot).is_ok() {
                *x = slots[*slot as usize];
            }
        }
        for (&(v, attribute), x) in self.tuning.outputs.iter().zip(outputs) {
            match attribute {
                Attribute::Start => self.start[v as usize] = x,
                Attribute::Nominal => self.nominal[v as usize] = x.abs().max(1e-300),
            }
        }
        Ok(())
    }

    /// Runs the tuning tape over `slots`; the first failed call of a user function, if any.
    fn run_tuning(&self, slots: &mut [f64], outputs: &mut [f64]) -> Option<CallFailure> {
        let tape = &self.tuning.tape;
        let mut relations = vec![false; tape.relations().len()];
        let samples = vec![false; tape.samples().len()];
        let functions = &self.functions;
        functions.clear_failure();
        let (mut delay, mut call) = (|_, x, _| x, |f, args: &[f64]| functions.call(f, args));
        let mut ctx = Ctx::new(
            f64::NAN,
            Mode::Event,
            &mut relations,
            &samples,
            &mut delay,
            &mut call,
        )
        .with_phase(true, false);
        let mut scratch = tape.scratch();
        // The arrays are sized from the tape, so evaluating cannot fail.
        if tape.eval(&mut scratch, slots, outputs, &mut ctx).is_err() {
            slots.fill(f64::NAN);
        }
        functions.failure()
    }
}
