//! The stages after instantiation for a sweep that compiles once: the swept parameters
//! (and those computed from them) are tunable, the model is analysed and compiled with
//! them as `Param` leaves, and each point runs a copy of the compiled model with its own
//! values ([`CompiledModel::retune`]). Reads the flat model; writes only to the writer it
//! is given.

use std::io::Write;
use std::time::{Duration, Instant};

use super::Error;
use super::simulate::{SimulateOptions, SimulationOutcome, set_parameters, solve, solver_options};
use crate::flat::{FlatModel, VarId};
use crate::runtime::CompiledModel;
use crate::structure::Analysis;

/// A model analysed and compiled once with tunable parameters.
pub struct TunableModel {
    pub flat: FlatModel,
    pub analysis: Analysis,
    pub compiled: CompiledModel,
    /// The swept parameters, in the order they were given.
    pub swept: Vec<VarId>,
    pub analyse_wall: Duration,
    pub compile_wall: Duration,
}

/// `sets` applied as `--set` does (they include a value of every swept parameter), then
/// `flat` analysed and compiled with the `swept` parameters and every parameter computed
/// from them tunable.
pub fn compile_tunable(
    mut flat: FlatModel,
    sets: &[(String, f64)],
    swept: &[String],
) -> Result<TunableModel, Error> {
    set_parameters(&mut flat, sets)?;
    let ids: Vec<VarId> = swept.iter().filter_map(|name| flat.find(name)).collect();
    let tunable = crate::structure::tunable_parameters(&flat, &ids);
    let clock = Instant::now();
    let analysis = crate::structure::analyse_tunable(&flat, &tunable).map_err(Error::Structure)?;
    // Index reduction may add derivative variables (`der(x)`), as in `simulate`.
    flat.variables
        .extend(analysis.sorted.auxiliary.iter().cloned());
    let analyse_wall = clock.elapsed();
    let clock = Instant::now();
    let compiled = crate::runtime::compile(&flat, &analysis).map_err(Error::Compile)?;
    Ok(TunableModel {
        flat,
        analysis,
        compiled,
        swept: ids,
        analyse_wall,
        compile_wall: clock.elapsed(),
    })
}

/// Simulates `compiled`, a copy of a [`TunableModel`]'s compiled model given new values,
/// writing CSV to `out` as [`simulate`](super::simulate) does. `opts.sets` is not read.
pub fn simulate_compiled(
    flat: &FlatModel,
    analysis: &Analysis,
    mut compiled: CompiledModel,
    opts: &SimulateOptions,
    out: &mut dyn Write,
) -> Result<SimulationOutcome, Error> {
    // compiled once per tape: the copies of one model share their native code
    let notes = crate::jit::select(&mut compiled, opts.backend);
    let solver = solver_options(flat, opts)?;
    let mut outcome = solve(flat, analysis, compiled, solver, &opts.vars, out)?;
    outcome.messages.splice(0..0, notes);
    Ok(outcome)
}
