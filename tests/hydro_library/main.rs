//! The component library `HydroSim` (stdlib/HydroSim) against physics, one file a package
//! of the library (`classes.rs`: every class at once); this file holds what they share.
//!
//! Every expected number in these files is derived in the test from the component's
//! physical law or from an analytic solution of the example circuit (the derivation is
//! written next to it), never taken from an earlier run. Every run must reach its stop
//! time. `classes.rs` instantiates every class of the library, which is what `hydrosim
//! check` does, including the locally balanced check.

use std::f64::consts::PI;

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;

/// The integration methods; the event-based examples are run with each.
const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

/// Oil of the rigs (shared/rigs.md), the defaults of `HydroSim.Fluids.Oil`.
const RHO: f64 = 870.0;
const NU: f64 = 15e-6;
const E_OIL: f64 = 1.4e9;

#[path = "../common/results.rs"]
mod results;
#[path = "../common/run.rs"]
mod run;
use results::Results;

mod blocks;
mod classes;
mod cylinders;
mod fluids;
mod lines;
mod mechanics;
mod pumps_motors;
mod restrictions;
mod sensors;
mod valves;
mod volumes;

impl Results {
    fn at(&self, name: &str, t: f64) -> f64 {
        self.column(name)[self.row_at(t)]
    }

    /// The values of `name` in every row at `t` (within 1e-12 s): one at a grid point, the
    /// left and the right limit at an event.
    fn all_at(&self, name: &str, t: f64) -> Vec<f64> {
        let (time, v) = (self.time(), self.column(name));
        (0..time.len())
            .filter(|&i| (time[i] - t).abs() <= 1e-12)
            .map(|i| v[i])
            .collect()
    }

    /// The instants at which `name` changes value from one row to the next, with the value
    /// after the change.
    fn changes(&self, name: &str) -> Vec<(f64, f64)> {
        let (time, v) = (self.time(), self.column(name));
        (1..time.len())
            .filter(|&i| v[i] != v[i - 1])
            .map(|i| (time[i], v[i]))
            .collect()
    }
}

/// Runs `check` on `class` simulated to `stop` with every method.
fn each_method(class: &str, stop: f64, check: impl Fn(&Results, Method)) {
    for method in METHODS {
        let opts = SimulateOptions {
            method,
            ..SimulateOptions::default()
        };
        check(&simulate_with(class, stop, &opts), method);
    }
}

/// Flattens `class` from the embedded library, simulates it and checks that the run reached
/// `stop` (no failure, the solver's end time and the last row both at `stop`).
fn simulate_with(class: &str, stop: f64, opts: &SimulateOptions) -> Results {
    run::run_to(class, None, opts, stop)
}

fn simulate(class: &str, stop: f64) -> Results {
    simulate_with(class, stop, &SimulateOptions::default())
}

/// Simulates `class` of `text` to `stop`: the results or the rendered errors.
fn simulate_text(text: &str, class: &str, stop: f64) -> Result<Results, String> {
    run::try_run_text(text, class, &run::stop_at(stop))
}

/// The piston and annulus areas of the cylinders of the examples (bore 32 mm, rod 20 mm).
fn areas() -> (f64, f64) {
    let (d_p, d_r) = (0.032f64, 0.020f64);
    (PI / 4.0 * d_p * d_p, PI / 4.0 * (d_p * d_p - d_r * d_r))
}

/// Asserts `name` = `want` (relative 1e-9) in every row strictly inside (t0, t1), and that
/// there are rows there.
fn assert_plateau(r: &Results, name: &str, t0: f64, t1: f64, want: f64) {
    let (time, v) = (r.time(), r.column(name));
    let mut n = 0;
    for i in 0..time.len() {
        if time[i] > t0 + 1e-12 && time[i] < t1 - 1e-12 {
            assert!(
                (v[i] - want).abs() <= 1e-9 * want.abs(),
                "{name}({}) = {}, expected {want} on ({t0}, {t1})",
                time[i],
                v[i]
            );
            n += 1;
        }
    }
    assert!(n > 10, "{name}: {n} rows on ({t0}, {t1})");
}

/// Bisection for the root of `f` in [lo, hi], f(lo) > 0 > f(hi) or the reverse.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let f_lo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn rel(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}
