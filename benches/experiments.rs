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
//! Compile stages, best of 3: flatten, analyse, compile to tapes (the CPU time of this
//! thread), native code compiled before the run (`--backend jit-sync`, the CPU time of the
//! process: it compiles on rayon's threads), and the total to ready-to-run that way; then
//! `--backend jit` (the default): starting the background compile ("spawn", this thread;
//! the bench then waits for the compile, untimed, before the next stage) and the total to
//! ready-to-run, the solver then starting on the interpreter, in CPU and wall time (which on
//! a shared machine also counts other processes' turns).
//! `CHAIN_MIN` (default 10) is the first chain length; `CHAIN_SIMULATE=0` skips the runs.
//! Runs: best of `RUNS` (default 1: the runs are long); in (a) one run on each backend
//! (`tape`, `jit` with the native code attached when ready, `jit-sync`), in (b) on
//! `BACKEND` (`tape`, `jit-sync`, else `jit`). The wall time (and the CPU time of this
//! thread, which leaves out the background compile and rayon's threads) of a run is
//! `pipeline::simulate` from the flat model: analysis, compilation, native code as the
//! backend does it, and the run.

use std::io;
use std::time::{Duration, Instant};
mod common;

use common::{TempModel, chain, ms};
use hydrosim::diagnostics::Report;
use hydrosim::flat::FlatModel;
use hydrosim::jit::{self, Backend};
use hydrosim::pipeline::{self, LibraryOptions, SimulateOptions};
use hydrosim::solve::Stats;

/// The backend of the chain's runs: `BACKEND=tape|jit-sync`, else the default.
fn backend() -> Backend {
    match std::env::var("BACKEND").as_deref() {
        Ok("tape") => Backend::Tape,
        Ok("jit-sync") => Backend::JitSync,
        _ => Backend::Jit,
    }
}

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

/// Wall and CPU time of one stage (the CPU time of this process: on a shared machine the
/// wall time also counts the time other processes held the cores).
#[derive(Clone, Copy, Default)]
struct Cost {
    wall: Duration,
    cpu: Duration,
}

impl std::ops::Add for Cost {
    type Output = Cost;
    fn add(self, o: Cost) -> Cost {
        Cost {
            wall: self.wall + o.wall,
            cpu: self.cpu + o.cpu,
        }
    }
}

/// The CPU time of `clock`: `CLOCK_PROCESS_CPUTIME_ID` (all threads) or
/// `CLOCK_THREAD_CPUTIME_ID` (this one).
fn cpu_time(clock: libc::clockid_t) -> Duration {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec for the call to write.
    let rc = unsafe { libc::clock_gettime(clock, &mut t) };
    assert_eq!(rc, 0, "clock_gettime");
    Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
}

/// `f` timed on the CPU clock `clock`: its result and cost.
fn timed_on<T>(clock: libc::clockid_t, f: impl FnOnce() -> T) -> (T, Cost) {
    let (wall, cpu) = (Instant::now(), cpu_time(clock));
    let value = f();
    let cost = Cost {
        wall: wall.elapsed(),
        cpu: cpu_time(clock) - cpu,
    };
    (value, cost)
}

/// `f` timed on this thread's CPU clock.
fn timed<T>(f: impl FnOnce() -> T) -> (T, Cost) {
    timed_on(libc::CLOCK_THREAD_CPUTIME_ID, f)
}

/// The least of each field over the runs.
fn least(costs: &[Cost]) -> Cost {
    Cost {
        wall: costs.iter().map(|c| c.wall).min().unwrap_or_default(),
        cpu: costs.iter().map(|c| c.cpu).min().unwrap_or_default(),
    }
}

/// The compile stages of one model, file to ready-to-run: (flatten, analyse, compile to
/// tapes, native code of the tapes before the run, starting its background compile), best
/// of 3 each.
fn stages(flatten: impl Fn() -> FlatModel) -> (FlatModel, [Cost; 5]) {
    let mut runs = Vec::new();
    let mut flat = None;
    for _ in 0..3 {
        let (f, load) = timed(&flatten);
        let (analysis, analyse) = timed(|| pipeline::analyse(&f).unwrap());
        let (mut compiled, compile) = timed(|| pipeline::compile(&f, &analysis).unwrap());
        let process = libc::CLOCK_PROCESS_CPUTIME_ID;
        let (notes, sync) = timed_on(process, || jit::select(&mut compiled, Backend::JitSync));
        assert!(notes.is_empty(), "{notes:?}");
        let fresh = pipeline::compile(&f, &analysis).unwrap();
        let (background, spawn) = timed(|| jit::background(&fresh));
        let finished = background.join();
        assert!(matches!(finished, jit::Finished::Attached { ref notes, .. } if notes.is_empty()));
        runs.push([load, analyse, compile, sync, spawn]);
        flat = Some(f);
    }
    let best = std::array::from_fn(|k| least(&runs.iter().map(|r| r[k]).collect::<Vec<_>>()));
    (flat.unwrap(), best)
}

/// The stage columns: CPU ms of each stage and the total with the native code compiled
/// first; the background compile's start and the total to ready-to-run with it, in CPU
/// and wall ms.
fn stage_columns(costs: &[Cost; 5]) -> String {
    let sum = |c: &[Cost]| c.iter().fold(Cost::default(), |a, &c| a + c);
    let (sync, ready) = (sum(&costs[..4]), sum(&costs[..3]) + costs[4]);
    let mut s = String::new();
    for c in &costs[..4] {
        s += &format!(" {:>9.2}", ms(c.cpu));
    }
    s += &format!(" {:>9.2} {:>9.3}", ms(sync.cpu), ms(costs[4].cpu));
    s + &format!(" {:>9.2} {:>9.2}", ms(ready.cpu), ms(ready.wall))
}

const STAGE_HEADER: [&str; 8] = [
    "flat", "analyse", "compile", "jit-sync", "total", "spawn", "ready", "wall",
];

fn stage_header() -> String {
    STAGE_HEADER.iter().map(|h| format!(" {h:>9}")).collect()
}

/// One run of `flat` up to `stop` (rows every `interval`, or the experiment's), every
/// column formatted and discarded: its statistics and wall time.
fn simulate(flat: &FlatModel, stop: f64, interval: Option<f64>, backend: Backend) -> (Stats, Cost) {
    let so = SimulateOptions {
        stop: Some(stop),
        interval,
        backend,
        ..SimulateOptions::default()
    };
    let mut costs = Vec::new();
    let mut stats = None;
    for _ in 0..env("RUNS", 1usize) {
        let (outcome, cost) =
            timed(|| pipeline::simulate(flat.clone(), &so, &mut io::sink()).unwrap());
        assert!(outcome.failure.is_none(), "{:?}", outcome.failure);
        costs.push(cost);
        stats = Some(outcome.stats);
    }
    (stats.unwrap(), least(&costs))
}

/// A run's wall and CPU ms (this thread's: the background compile and rayon's not).
fn run_columns(c: Cost) -> String {
    format!(" {:>7.1}/{:<7.1}", ms(c.wall), ms(c.cpu))
}

fn library_class(name: &str) -> FlatModel {
    let mut report = Report::new();
    let flat = report.flatten(name, None, &LibraryOptions::default());
    assert!(!report.has_errors(), "{}", report.render());
    flat.unwrap()
}

fn experiments_table() {
    let cap: f64 = env("STOP", 0.05);
    println!("(a) shipped experiments: compile stages (CPU ms, best of 3) and a run of <= {cap} s");
    println!(
        "  {:<38}{} | {:>7} {:>8} {:>8} {:>15} {:>15} {:>15}",
        "experiment",
        stage_header(),
        "sim s",
        "steps",
        "rhs",
        "tape wall/cpu",
        "jit wall/cpu",
        "sync wall/cpu"
    );
    for name in experiments() {
        let (flat, costs) = stages(|| library_class(&name));
        let stop = flat.experiment.stop_time.unwrap_or(1.0).min(cap);
        let (stats, tape) = simulate(&flat, stop, None, Backend::Tape);
        let (jit, background) = simulate(&flat, stop, None, Backend::Jit);
        let (sync, sync_wall) = simulate(&flat, stop, None, Backend::JitSync);
        assert_eq!((jit.steps, jit.rhs_evals), (stats.steps, stats.rhs_evals));
        assert_eq!((sync.steps, sync.rhs_evals), (stats.steps, stats.rhs_evals));
        println!(
            "  {name:<38}{} | {stop:>7.3} {:>8} {:>8} {} {} {}",
            stage_columns(&costs),
            stats.steps,
            stats.rhs_evals,
            run_columns(tape),
            run_columns(background),
            run_columns(sync_wall)
        );
    }
}

fn chain_table() {
    let max: usize = env("CHAIN_MAX", 100_000);
    println!(
        "\n(b) the orifice/volume chain: compile stages (CPU ms, best of 3) and 5 ms simulated"
    );
    println!(
        "  {:>7}{} | {:>6} {:>7} {:>10} {:>14} {:>15}",
        "volumes",
        stage_header(),
        "steps",
        "rhs",
        "us/step",
        "wall/rhs/state",
        "wall/step/state"
    );
    let mut n = env("CHAIN_MIN", 10);
    while n <= max {
        let file = TempModel::new("Gen.mo", &chain(n, 1));
        let (flat, costs) = stages(|| file.flatten(Some("Gen.Circuit")));
        if env("CHAIN_SIMULATE", 1) == 0 {
            println!("  {n:>7}{}", stage_columns(&costs));
            n *= 10;
            continue;
        }
        let (stats, cost) = simulate(&flat, 5e-3, Some(5e-3), backend());
        let wall = cost.wall;
        let per_step = wall.as_secs_f64() / stats.steps.max(1) as f64;
        let per_rhs = wall.as_secs_f64() / stats.rhs_evals.max(1) as f64;
        println!(
            "  {n:>7}{} | {:>6} {:>7} {:>10.1} {:>11.1} ns {:>12.1} ns",
            stage_columns(&costs),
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
