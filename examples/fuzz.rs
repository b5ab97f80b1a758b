//! Bounded fuzzing on stable Rust, for CI and for long runs on a developer's machine:
//! mutants of every `.mo` file of the repository (tests/, models/, stdlib/) go through the
//! parser and, when they parse, through flatten and a 10 ms simulation, each caught with
//! `catch_unwind`. A mutant that reaches a stage or an error code no earlier input reached
//! joins the pool that later mutants are made from (a coarse feedback in place of coverage).
//!
//! ```sh
//! cargo build --example fuzz && target/debug/examples/fuzz --seconds 60 [--seed N]
//! ```
//!
//! Writes only under `--artifacts` (default `target/fuzz-bounded/`, also the working directory
//! of the run, for files the mutants write): `current.mo` (the
//! input being run, so a process abort leaves it behind), `crash-*.mo` and `hang-*.mo`.
//! Exit code 0: no panic and no hang; 1: some, listed; 2: bad arguments. The coverage-
//! guided libFuzzer targets are in `fuzz/` (nightly).

use std::collections::BTreeSet;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions, method_name};
use hydrosim::solve::Method;

#[path = "../tests/common/mutate.rs"]
mod mutate;
use mutate::{Rng, corpus, mutate, mutate_values};

/// An input that runs longer than this is a hang (simulations have a 2 s deadline).
const HANG: Duration = Duration::from_secs(30);
/// The pool of inputs mutants are made from is capped at this size.
const POOL: usize = 4000;

struct Args {
    seconds: u64,
    seed: u64,
    artifacts: PathBuf,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args {
        seconds: 60,
        seed: std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64 | 1),
        artifacts: PathBuf::from("target/fuzz-bounded"),
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let value = it.next().ok_or(format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--seconds" => args.seconds = value.parse().map_err(|_| "bad --seconds")?,
            "--seed" => args.seed = value.parse().map_err(|_| "bad --seed")?,
            "--artifacts" => args.artifacts = PathBuf::from(value),
            _ => return Err(format!("unknown argument {flag}")),
        }
    }
    Ok(args)
}

/// How far one input got, and the error codes it produced: the feedback signal.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Signature {
    stage: u8,
    codes: Vec<String>,
}

#[derive(Default)]
struct Counts {
    executions: u64,
    parsed: u64,
    flattened: u64,
    simulated: u64,
    /// Simulations that reached their stop time (not failed, not ended early).
    ran_through: u64,
    /// Executions per method (bdf, esdirk34, tr-bdf2).
    per_method: [u64; 3],
    crashes: Vec<PathBuf>,
}

fn main() {
    let mut args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("fuzz: {e}\nusage: fuzz [--seconds N] [--seed N] [--artifacts DIR]");
            std::process::exit(2);
        }
    };
    if let Err(e) = std::fs::create_dir_all(&args.artifacts) {
        eprintln!("fuzz: cannot create {}: {e}", args.artifacts.display());
        std::process::exit(2);
    }
    // Mutants' `print(s, fileName)` write relative to the working directory: the artifacts
    // directory is it, so nothing lands in the repository.
    let moved = std::fs::canonicalize(&args.artifacts)
        .and_then(|dir| std::env::set_current_dir(&dir).map(|()| dir));
    match moved {
        Ok(dir) => args.artifacts = dir,
        Err(e) => {
            eprintln!("fuzz: cannot enter {}: {e}", args.artifacts.display());
            std::process::exit(2);
        }
    }
    quiet_panics();
    println!(
        "fuzz: seed {} for {} s, artifacts in {}",
        args.seed,
        args.seconds,
        args.artifacts.display()
    );
    let epoch = Instant::now();
    let heartbeat = Arc::new(AtomicU64::new(0));
    watch_for_hangs(epoch, heartbeat.clone(), args.artifacts.clone());
    let counts = run(&args, epoch, &heartbeat);
    report(&counts, epoch.elapsed());
}

/// Mutates and executes until the time is up; `heartbeat` holds the start of the current
/// execution in ms since `epoch` (+1), 0 between executions.
fn run(args: &Args, epoch: Instant, heartbeat: &AtomicU64) -> Counts {
    let mut pool: Vec<String> = corpus()
        .iter()
        .filter_map(|p| std::fs::read_to_string(p).ok())
        .map(|t| t.replace("within Examples;", "within;"))
        .collect();
    let mut seen: BTreeSet<Signature> = BTreeSet::new();
    let mut rng = Rng(args.seed);
    let mut counts = Counts::default();
    let started = Instant::now();
    let scratch = args.artifacts.join("current.mo");
    while started.elapsed() < Duration::from_secs(args.seconds) && !pool.is_empty() {
        let input = next_input(&pool, &mut rng);
        // every integration method, so the one-step paths are fuzzed too
        let method = METHODS[rng.below(METHODS.len())];
        counts.per_method[rng_index(method)] += 1;
        heartbeat.store(epoch.elapsed().as_millis() as u64 + 1, Ordering::SeqCst);
        let outcome = catch_unwind(AssertUnwindSafe(|| execute(&input, &scratch, method)));
        heartbeat.store(0, Ordering::SeqCst);
        counts.executions += 1;
        match outcome {
            Ok(sig) => {
                counts.parsed += u64::from(sig.stage >= 1);
                counts.flattened += u64::from(sig.stage >= 2);
                counts.simulated += u64::from(sig.stage >= 3);
                counts.ran_through += u64::from(sig.stage >= 4);
                if seen.insert(sig) && pool.len() < POOL {
                    pool.push(input);
                }
            }
            Err(_) => {
                let input = format!("// --method {}\n{input}", method_name(method));
                counts.crashes.push(save_crash(&args.artifacts, &input))
            }
        }
    }
    println!("fuzz: {} distinct signatures", seen.len());
    counts
}

const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

fn rng_index(method: Method) -> usize {
    METHODS.iter().position(|m| *m == method).unwrap_or(0)
}

/// A mutant of a pool entry: one to four stacked edits, sometimes spliced with a piece of
/// another entry.
fn next_input(pool: &[String], rng: &mut Rng) -> String {
    let mut text = pool[rng.below(pool.len())].clone();
    if rng.below(8) == 0 {
        let other = &pool[rng.below(pool.len())];
        let a = mutate::boundary(other, rng);
        let b = mutate::boundary(other, rng);
        let at = mutate::boundary(&text, rng);
        let piece = &other[a.min(b)..a.max(b)];
        text = format!("{}{piece}{}", &text[..at], &text[at..]);
    }
    for _ in 0..1 + rng.below(4) {
        text = if rng.below(2) == 0 {
            mutate(&text, rng)
        } else {
            mutate_values(&text, rng)
        };
    }
    text
}

/// Parse; when it parses, flatten and simulate 10 ms. Stage 1 parsed, 2 flattened, 3 the run
/// started, 4 it reached its stop time (a run that failed, or ended early with no failure,
/// such as at an event that did not settle, stays at 3).
fn execute(input: &str, scratch: &Path, method: Method) -> Signature {
    let _ = std::fs::write(scratch, input);
    let mut report = Report::new();
    let mut stage = 0;
    if report.parse_source("fuzz.mo", input).is_some() {
        stage = 1;
        report = Report::new();
        let target = scratch.to_string_lossy();
        if let Some(flat) = report.flatten(&target, None, &LibraryOptions::default()) {
            stage = 2;
            let opts = SimulateOptions {
                stop: Some(0.01),
                method,
                deadline: Some(Instant::now() + Duration::from_secs(2)),
                ..SimulateOptions::default()
            };
            if let Some(outcome) = report.simulate(flat, &opts, &mut std::io::sink()) {
                stage = 3;
                let stats = &outcome.stats;
                let through = outcome.failure.is_none()
                    && stats.terminated.is_none()
                    && stats.end_time == outcome.options.stop;
                if through {
                    stage = 4;
                }
            }
        }
    }
    let rendered = report.render();
    let codes: BTreeSet<String> = rendered
        .match_indices("error[E")
        .map(|(i, _)| rendered[i + 6..(i + 11).min(rendered.len())].to_string())
        .collect();
    Signature {
        stage,
        codes: codes.into_iter().collect(),
    }
}

static LAST_PANIC: Mutex<String> = Mutex::new(String::new());

/// Panics are expected to be caught here: keep their message for the crash file instead of
/// printing a backtrace for each.
fn quiet_panics() {
    std::panic::set_hook(Box::new(|info| {
        if let Ok(mut last) = LAST_PANIC.lock() {
            *last = info.to_string();
        }
    }));
}

fn save_crash(dir: &Path, input: &str) -> PathBuf {
    let message = LAST_PANIC.lock().map(|m| m.clone()).unwrap_or_default();
    let hash = input.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    });
    let path = dir.join(format!("crash-{hash:016x}.mo"));
    let text = format!("// {}\n{input}", message.replace('\n', "\n// "));
    let _ = std::fs::write(&path, text);
    eprintln!(
        "fuzz: PANIC {message}\n      input saved to {}",
        path.display()
    );
    path
}

/// A thread that ends the process when one input runs longer than [`HANG`], keeping it.
fn watch_for_hangs(epoch: Instant, heartbeat: Arc<AtomicU64>, dir: PathBuf) {
    std::thread::spawn(move || {
        loop {
            std::thread::sleep(Duration::from_millis(500));
            let since = heartbeat.load(Ordering::SeqCst);
            let now = epoch.elapsed().as_millis() as u64;
            if since != 0 && now.saturating_sub(since) > HANG.as_millis() as u64 {
                let hang = dir.join("hang.mo");
                let _ = std::fs::copy(dir.join("current.mo"), &hang);
                eprintln!(
                    "fuzz: HANG over {HANG:?}; input saved to {}",
                    hang.display()
                );
                std::process::exit(1);
            }
        }
    });
}

fn report(c: &Counts, wall: Duration) {
    println!(
        "fuzz: {} executions in {:.1} s ({:.0}/s): {} parsed, {} flattened, {} simulated ({} to their stop time)",
        c.executions,
        wall.as_secs_f64(),
        c.executions as f64 / wall.as_secs_f64().max(1e-9),
        c.parsed,
        c.flattened,
        c.simulated,
        c.ran_through
    );
    let [bdf, esdirk, trbdf] = c.per_method;
    println!("fuzz: methods: bdf {bdf}, esdirk34 {esdirk}, tr-bdf2 {trbdf}");
    if c.crashes.is_empty() {
        println!("fuzz: no panic, no hang");
    } else {
        eprintln!("fuzz: {} panics:", c.crashes.len());
        for p in &c.crashes {
            eprintln!("  {}", p.display());
        }
        std::process::exit(1);
    }
}
