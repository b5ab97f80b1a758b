//! The times of the delays and samples: reads the compiled tapes and the DAE's graph, writes
//! the constant delay times and each `sample(start, interval)`'s instants. A start or an
//! interval that reads a parameter the initialization computes (`fixed = false`, spec 8.6)
//! is not constant when compiling; spec 3.7.5 makes both parameter expressions, so their
//! values are fixed once the initialization is solved: [`SampleTimes`] computes them then.
//! Without it such a sample never fires (its instants would be NaN).

use super::system::{EvalFailure, System, run_at_initialization};
use crate::structure::{Dae, SortedSystem, reads_varying, varies_between_events};
use crate::symbolic::{DelayInfo, ExprId, Step, Tape, TapeError};

/// The delays' and samples' times, where constant.
pub(super) struct Timing {
    pub min_delay: Option<f64>,
    pub delay_times: Vec<Option<f64>>,
    pub samples: Vec<Vec<(f64, f64)>>,
    pub sample_times: Option<SampleTimes>,
}

/// The samples whose start or interval is not constant when compiling.
#[derive(Clone, Debug)]
pub struct SampleTimes {
    /// Outputs `2j` and `2j + 1`: the start and the interval of `targets[j]`.
    pub tape: Tape,
    /// (tape, sample) of each.
    pub targets: Vec<(usize, usize)>,
}

/// The delays of signals that change only at events ([`varies_between_events`], computed
/// only where there are delays) are left out of `min_delay`: between events their
/// histories are constant, so a step longer than the delay time reads a value already
/// known, and each jump's arrival is a time event (`arrivals`). A Digital circuit's gate
/// delays of a few ns no longer cap every step of a 100 s run.
pub(super) fn timing(
    dae: &Dae,
    tapes: &[&Tape],
    n: usize,
    sorted: &SortedSystem,
) -> Result<Timing, TapeError> {
    let constant = |e: ExprId| dae.graph.as_const(e);
    let delays = || tapes.iter().flat_map(|t| t.delays().iter());
    let varies = match delays().next() {
        Some(_) => varies_between_events(dae, sorted),
        None => Vec::new(),
    };
    let delay_times: Vec<Option<f64>> = delays().map(|d| constant(d.delay_time)).collect();
    let bounds_step = |d: &DelayInfo| reads_varying(dae, d.expr, &varies);
    let min_delay = delays()
        .zip(&delay_times)
        .filter(|(d, _)| bounds_step(d))
        .filter_map(|(_, t)| *t)
        .filter(|t| *t > 0.0)
        .reduce(f64::min);
    let at = |e| constant(e).unwrap_or(f64::NAN);
    let samples: Vec<Vec<(f64, f64)>> = tapes
        .iter()
        .map(|t| {
            t.samples()
                .iter()
                .map(|s| (at(s.start), at(s.interval)))
                .collect()
        })
        .collect();
    Ok(Timing {
        min_delay,
        delay_times,
        sample_times: sample_times(dae, tapes, &samples, n)?,
        samples,
    })
}

/// The tape of the starts and intervals that are not constant, if there are any.
fn sample_times(
    dae: &Dae,
    tapes: &[&Tape],
    samples: &[Vec<(f64, f64)>],
    n: usize,
) -> Result<Option<SampleTimes>, TapeError> {
    let mut steps = Vec::new();
    let mut targets = Vec::new();
    for (t, tape) in tapes.iter().enumerate() {
        for (k, s) in tape.samples().iter().enumerate() {
            let (start, interval) = samples[t][k];
            if start.is_nan() || interval.is_nan() {
                let index = 2 * targets.len() as u32;
                steps.push(Step::Output {
                    index,
                    expr: s.start,
                });
                steps.push(Step::Output {
                    index: index + 1,
                    expr: s.interval,
                });
                targets.push((t, k));
            }
        }
    }
    if targets.is_empty() {
        return Ok(None);
    }
    let tape = Tape::compile(&dae.graph, &steps, &super::compile::slot_of(n))?;
    Ok(Some(SampleTimes { tape, targets }))
}

impl System {
    /// Computes the samples' starts and intervals that read values of the initialization
    /// (see the module comment), from the values it solved.
    pub fn resolve_sample_times(&mut self, t: f64) -> Result<(), EvalFailure> {
        let Some(times) = self.model.sample_times.take() else {
            return Ok(());
        };
        let mut out = vec![0.0; 2 * times.targets.len()];
        let System { model, values, .. } = &mut *self;
        let result = run_at_initialization(&times.tape, &model.functions, values, t, &mut out);
        for (j, &(tape, k)) in times.targets.iter().enumerate() {
            self.model.samples[tape][k] = (out[2 * j], out[2 * j + 1]);
        }
        self.model.sample_times = Some(times);
        result
    }
}
