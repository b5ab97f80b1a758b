//! Compile and simulation cost of every shipped experiment, and how both grow on the
//! generated chain: `cargo bench --bench experiments`.
//!
//! (a) Every experiment of `models/HBC030/Experiments` and `models/HPD/Experiments` (their
//!     `package.order`, partial models left out), from the library built into the binary:
//!     the time of each stage from class name to ready-to-run (load + instantiate + flatten,
//!     structural analysis, compilation to tapes), then a run of `STOP` simulated seconds
//!     (default 0.05; the experiment's own stop time if shorter) with its tolerance and
//!     method BDF, rows discarded: wall time, steps, right-hand sides and the real-time
//!     factor (simulated seconds per wall second).
//! (b) The orifice/volume chain of `flatten.rs` at N = 10 ... `CHAIN_MAX` volumes (default
//!     100,000): the same stages, and 5 ms simulated from an empty chain (two rows): the
//!     run's wall time per step, and per right-hand side and state (the whole run's time
//!     divided, linear algebra included; benches/simulate.rs times the right-hand side alone).
//!
//! Best of `RUNS` (default 1: the runs are long; compile stages always best of 3).

use std::io;
use std::time::{Duration, Instant};
mod common;

use common::{TempModel, best_of, chain, ms};
use hydrosim::diagnostics::Report;
use hydrosim::flat::FlatModel;
use hydrosim::pipeline::{self, LibraryOptions, SimulateOptions};
use hydrosim::solve::Stats;

fn env<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The shipped experiments, in their packages' order.
fn experiments() -> Vec<String> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let mut names = Vec::new();
    for package in ["HBC030", "HPD"] {
        let order = root.join(package).join("Experiments/package.order");
        let text = std::fs::read_to_string(order).expect("package.order of the experiments");
        let classes = text.lines().map(str::trim).filter(|l| !l.is_empty());
        for class in classes.filter(|c| !c.starts_with("Partial")) {
            names.push(format!("{package}.Experiments.{class}"));
        }
    }
    names
}

/// The compile stages of one model: (flatten, analyse, compile) wall times, best of 3.
fn stages(flatten: impl Fn() -> FlatModel) -> (FlatModel, [Duration; 3]) {
    let mut flat = None;
    let load = best_of(3, || flat = Some(flatten()));
    let flat = flat.unwrap();
    let mut analysis = None;
    let analyse = best_of(3, || analysis = Some(pipeline::analyse(&flat).unwrap()));
    let analysis = analysis.unwrap();
    let compile = best_of(3, || {
        pipeline::compile(&flat, &analysis).unwrap();
    });
    (flat, [load, analyse, compile])
}

/// One run of `flat` up to `stop` (rows every `interval`, or the experiment's), every
/// column formatted and discarded: its statistics and wall time.
fn simulate(flat: &FlatModel, stop: f64, interval: Option<f64>) -> (Stats, Duration) {
    let so = SimulateOptions {
        stop: Some(stop),
        interval,
        ..SimulateOptions::default()
    };
    let mut best: Option<(Stats, Duration)> = None;
    for _ in 0..env("RUNS", 1usize) {
        let clock = Instant::now();
        let outcome = pipeline::simulate(flat.clone(), &so, &mut io::sink()).unwrap();
        let wall = clock.elapsed();
        assert!(outcome.failure.is_none(), "{:?}", outcome.failure);
        if best.as_ref().is_none_or(|b| wall < b.1) {
            best = Some((outcome.stats, wall));
        }
    }
    best.unwrap()
}

fn library_class(name: &str) -> FlatModel {
    let mut report = Report::new();
    let flat = report.flatten(name, None, &LibraryOptions::default());
    assert!(!report.has_errors(), "{}", report.render());
    flat.unwrap()
}

fn experiments_table() {
    let cap: f64 = env("STOP", 0.05);
    println!("(a) shipped experiments: compile stages (best of 3) and a run of <= {cap} s");
    println!(
        "  {:<38} {:>9} {:>9} {:>9} {:>9} | {:>7} {:>8} {:>8} {:>9} {:>8}",
        "experiment",
        "flat ms",
        "anal ms",
        "comp ms",
        "total ms",
        "sim s",
        "steps",
        "rhs",
        "wall ms",
        "x real"
    );
    for name in experiments() {
        let (flat, [a, b, c]) = stages(|| library_class(&name));
        let stop = flat.experiment.stop_time.unwrap_or(1.0).min(cap);
        let (stats, wall) = simulate(&flat, stop, None);
        println!(
            "  {name:<38} {:>9.2} {:>9.2} {:>9.2} {:>9.2} | {stop:>7.3} {:>8} {:>8} {:>9.1} {:>8.4}",
            ms(a),
            ms(b),
            ms(c),
            ms(a + b + c),
            stats.steps,
            stats.rhs_evals,
            ms(wall),
            stop / wall.as_secs_f64()
        );
    }
}

fn chain_table() {
    let max: usize = env("CHAIN_MAX", 100_000);
    println!("\n(b) the orifice/volume chain: compile stages and 5 ms simulated");
    println!(
        "  {:>7} {:>9} {:>9} {:>9} {:>9} | {:>6} {:>7} {:>10} {:>14} {:>15}",
        "volumes",
        "flat ms",
        "anal ms",
        "comp ms",
        "total ms",
        "steps",
        "rhs",
        "us/step",
        "wall/rhs/state",
        "wall/step/state"
    );
    let mut n = 10;
    while n <= max {
        let file = TempModel::new("Gen.mo", &chain(n, 1));
        let (flat, [a, b, c]) = stages(|| file.flatten(Some("Gen.Circuit")));
        let (stats, wall) = simulate(&flat, 5e-3, Some(5e-3));
        let per_step = wall.as_secs_f64() / stats.steps.max(1) as f64;
        let per_rhs = wall.as_secs_f64() / stats.rhs_evals.max(1) as f64;
        println!(
            "  {n:>7} {:>9.2} {:>9.2} {:>9.2} {:>9.2} | {:>6} {:>7} {:>10.1} {:>11.1} ns {:>12.1} ns",
            ms(a),
            ms(b),
            ms(c),
            ms(a + b + c),
            stats.steps,
            stats.rhs_evals,
            per_step * 1e6,
            per_rhs * 1e9 / n as f64,
            per_step * 1e9 / n as f64
        );
        n *= 10;
    }
}

fn main() {
    if std::env::var("SKIP_EXPERIMENTS").is_err() {
        experiments_table();
    }
    chain_table();
}
