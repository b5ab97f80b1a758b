//! No input makes hydrosim panic: thousands of mutated versions of every `.mo` file in the
//! repository go through `check` (in-process, and a share of them through the binary, where a
//! panic would be exit code 101), plus pathological nesting and bytes that are not UTF-8.
//! Mutants of the simulatable models (`models/`, `tests/simulate/`) also go through flatten
//! and a short simulation, each on a worker thread with a wall-clock bound. Writes only
//! temporary files: a mutant's `print(s, fileName)` writes relative to the working
//! directory, which every test here first moves to a scratch directory ([`in_scratch_dir`]).

use hydrosim::diagnostics::Report;
use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::process::Command;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;

const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

/// A stable number from a path (the mutant's file name carries its index).
fn path_hash(path: &std::path::Path) -> usize {
    let name = path.to_string_lossy();
    name.bytes()
        .fold(0usize, |h, b| h.wrapping_mul(31).wrapping_add(b as usize))
}

/// Moves the process (all its tests) to a scratch directory once: models write files
/// (`print`) relative to it, and the repository must stay clean. Paths here are absolute.
fn in_scratch_dir() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let dir = std::env::temp_dir().join(format!("hydrosim-cwd-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::env::set_current_dir(&dir).unwrap();
    });
}

#[path = "common/mutate.rs"]
mod mutate;
use mutate::{Rng, corpus, mutate, mutate_values};

/// Parses, loads and instantiates a mutant as `hydrosim check` does, catching panics.
/// Returns how many models were instantiated.
fn check_file_in_process(path: &std::path::Path, text: &str) -> usize {
    std::fs::write(path, text).unwrap();
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let mut report = Report::new();
        let models = report
            .check_file(path, &hydrosim::pipeline::LibraryOptions::default())
            .map_or(0, |checked| checked.models);
        let _ = report.render();
        models
    }));
    assert!(
        outcome.is_ok(),
        "panic while checking a mutant:\n-----\n{text}\n-----"
    );
    outcome.unwrap_or(0)
}

fn check_in_process(name: &str, text: &str) {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let mut report = Report::new();
        report.parse_source(name, text);
        report.render()
    }));
    assert!(
        outcome.is_ok(),
        "panic on a mutant of {name}:\n-----\n{text}\n-----"
    );
}

#[test]
fn thousands_of_mutants_never_panic() {
    in_scratch_dir();
    let files = corpus();
    assert!(files.len() >= 20, "corpus too small: {}", files.len());
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let per_file = 4000 / files.len() + 1;
    let mut total = 0;
    let dir = std::env::temp_dir().join(format!("hydrosim-mutants-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scratch = dir.join("mutant.mo");
    let mut instantiated = 0;
    for path in &files {
        let text = std::fs::read_to_string(path).unwrap();
        let mut mutant = text.clone();
        for k in 0..per_file {
            // Every third mutant stacks another edit on the previous one.
            mutant = if k % 3 == 0 {
                mutate(&text, &mut rng)
            } else {
                mutate(&mutant, &mut rng)
            };
            check_in_process(&path.display().to_string(), &mutant);
            // Every other mutant also goes through loading and instantiation.
            if k % 2 == 0 {
                instantiated += check_file_in_process(&scratch, &mutant);
            }
            total += 1;
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    assert!(total >= 4000, "only {total} mutants");
    assert!(
        instantiated >= 200,
        "only {instantiated} mutant models reached instantiation"
    );
}

#[test]
fn pathological_nesting_is_an_error_or_parses_never_a_crash() {
    in_scratch_dir();
    let deep = 30_000;
    let cases = [
        format!(
            "model A Real x = {}1{}; end A;",
            "(".repeat(deep),
            ")".repeat(deep)
        ),
        format!("model A Real x = {}1; end A;", "(".repeat(deep)),
        format!(
            "model A Real x = {}1{}; end A;",
            "if a then ".repeat(deep),
            " else 2".repeat(deep)
        ),
        format!("{}{}", "model A ".repeat(deep), "end A; ".repeat(deep)),
        format!("model A equation {} end A;", "if a then ".repeat(deep)),
        format!("model A Real x = {{{}}}; end A;", "{".repeat(deep)),
        format!("model A Real x(a{}); end A;", "(b".repeat(deep)),
        "model A\n".repeat(deep),
        "\"".repeat(deep),
    ];
    for text in cases {
        check_in_process("deep.mo", &text);
    }
}

#[test]
fn the_binary_exits_0_or_1_on_mutants_and_on_bytes_that_are_not_utf8() {
    in_scratch_dir();
    let dir = std::env::temp_dir().join(format!("hydrosim-no-panic-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = Rng(42);
    let mut paths = Vec::new();
    for (k, path) in corpus().iter().enumerate() {
        let text = std::fs::read_to_string(path).unwrap();
        for j in 0..4 {
            let out = dir.join(format!("m{k}_{j}.mo"));
            std::fs::write(&out, mutate(&text, &mut rng)).unwrap();
            paths.push(out);
        }
    }
    let latin1 = dir.join("latin1.mo");
    std::fs::write(&latin1, b"model A \"Druck \xe4\" Real p; end A;").unwrap();
    paths.push(latin1);
    for chunk in paths.chunks(25) {
        let status = Command::new(env!("CARGO_BIN_EXE_hydrosim"))
            .arg("check")
            .args(chunk)
            .output()
            .unwrap();
        let code = status.status.code();
        assert!(
            matches!(code, Some(0 | 1)),
            "exit {code:?} for {chunk:?}\n{}",
            String::from_utf8_lossy(&status.stderr)
        );
    }
    std::fs::remove_dir_all(&dir).ok();
    assert_exit(&["check", "does/not/exist.mo"], 2);
    assert_exit(&["check"], 2);
    assert_exit(&["frobnicate"], 2);
}

fn assert_exit(args: &[&str], expected: i32) {
    let out = Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args(args)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(expected),
        "hydrosim {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The models that simulate as shipped; a package member's `within` is dropped so that the
/// file stands alone.
fn simulatable() -> Vec<(String, String)> {
    let mut files = Vec::new();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for dir in ["models/Examples", "tests/simulate", "tests/faults"] {
        let Ok(entries) = std::fs::read_dir(root.join(dir)) else {
            continue;
        };
        for path in entries.flatten().map(|e| e.path()) {
            let is_mo = path.extension().is_some_and(|e| e == "mo");
            if !is_mo || path.ends_with("package.mo") {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap_or_default();
            let name = path
                .file_name()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            files.push((name, text.replace("within Examples;", "within;")));
        }
    }
    files.sort();
    files
}

/// How far a mutant got.
#[derive(Debug, PartialEq)]
enum Reached {
    /// Did not flatten (a model error).
    Flatten,
    /// Flattened, but the run did not start (a structural or option error).
    Simulate,
    /// Started and stopped early with a run failure (an error code).
    Failed,
    /// Stopped early with no failure: terminated by the model or the event iteration ("did
    /// not settle"), or ended before its stop time. Not a simulation that ran.
    EndedEarly(String),
    /// Reached its stop time.
    Ran,
}

/// Flattens and simulates `path` for 10 ms of model time, catching panics.
fn simulate_in_process(path: &std::path::Path, method: Method) -> std::thread::Result<Reached> {
    catch_unwind(AssertUnwindSafe(|| {
        let mut report = Report::new();
        let target = path.to_string_lossy();
        let Some(flat) = report.flatten(&target, None, &LibraryOptions::default()) else {
            return Reached::Flatten;
        };
        // A deadline, as the command line's --timeout: a slow run (ESDIRK34 creeping to a
        // square-root singularity takes its 1e7 steps in about a minute) is a failure with
        // a code (E0536), not a hang; a run that does not come back at all still is one.
        let opts = SimulateOptions {
            stop: Some(0.01),
            method,
            deadline: Some(std::time::Instant::now() + std::time::Duration::from_secs(10)),
            ..SimulateOptions::default()
        };
        let mut csv = Vec::new();
        let outcome = report.simulate(flat, &opts, &mut csv);
        let _ = report.render();
        match outcome {
            None => Reached::Simulate,
            Some(o) if o.failure.is_some() => Reached::Failed,
            Some(o) if o.stats.terminated.is_some() || o.stats.end_time < o.options.stop => {
                Reached::EndedEarly(format!(
                    "ended at t = {} of {}: {}",
                    o.stats.end_time,
                    o.options.stop,
                    o.stats.terminated.unwrap_or_default()
                ))
            }
            Some(_) => Reached::Ran,
        }
    }))
}

/// Runs one mutant on its own thread; a run longer than `bound` is a failure too.
fn simulate_bounded(path: std::path::PathBuf, text: &str, bound: Duration) -> Reached {
    let (send, receive) = mpsc::channel();
    let worker = std::thread::spawn(move || {
        // every method in turn, chosen by the mutant's text, so the one-step paths run too
        let method = METHODS[path_hash(&path) % METHODS.len()];
        let _ = send.send(simulate_in_process(&path, method));
    });
    match receive.recv_timeout(bound) {
        Ok(Ok(reached)) => {
            let _ = worker.join();
            reached
        }
        Ok(Err(_)) => panic!("panic while simulating a mutant:\n-----\n{text}\n-----"),
        Err(_) => panic!("a mutant ran longer than {bound:?}:\n-----\n{text}\n-----"),
    }
}

/// Mutants of every simulatable model, `per_file` each, through flatten and a short run:
/// how many reached each stage, and the texts of those that ended early without a failure.
/// `tag` keeps the scratch directories of tests running at once apart.
fn simulate_mutants(
    tag: &str,
    per_file: usize,
) -> (BTreeMap<&'static str, usize>, Vec<(String, String)>) {
    let files = simulatable();
    assert!(files.len() >= 5, "too few models: {files:?}");
    let dir =
        std::env::temp_dir().join(format!("hydrosim-sim-mutants-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = Rng(0xD1B5_4A32_D192_ED03);
    let started = Instant::now();
    let mut counts = BTreeMap::new();
    let mut early = Vec::new();
    for (name, text) in &files {
        let mut mutant = text.clone();
        for k in 0..per_file {
            // from the original: a syntax edit, or up to three value edits; stacked otherwise
            mutant = match k % 4 {
                0 => mutate(text, &mut rng),
                1 => mutate(&mutant, &mut rng),
                _ => (0..1 + rng.below(3)).fold(text.clone(), |m, _| mutate_values(&m, &mut rng)),
            };
            let path = dir.join(name);
            std::fs::write(&path, &mutant).unwrap();
            let reached = simulate_bounded(path, &mutant, Duration::from_secs(30));
            let stage = match reached {
                Reached::Flatten => "flatten",
                Reached::Simulate => "simulate",
                Reached::Failed => "failed",
                Reached::EndedEarly(why) => {
                    early.push((format!("{name}: {why}"), mutant.clone()));
                    "ended early"
                }
                Reached::Ran => "ran",
            };
            *counts.entry(stage).or_default() += 1;
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    println!(
        "{} mutants in {:?}: {counts:?}",
        per_file * files.len(),
        started.elapsed()
    );
    (counts, early)
}

/// Mutants per simulatable model (18 models: 720 mutants).
const PER_FILE: usize = 40;

#[test]
fn hundreds_of_model_mutants_flatten_and_simulate_without_panic() {
    in_scratch_dir();
    let (counts, _) = simulate_mutants("ran", PER_FILE);
    // Only runs that reached their stop time count: a run ended at t = 0 by an event that
    // did not settle is no simulation.
    let ran = counts.get("ran").copied().unwrap_or(0);
    assert!(ran >= 200, "only {ran} mutants reached their stop time");
}

#[test]
fn no_mutant_run_ends_early_without_a_failure() {
    in_scratch_dir();
    let (_, early) = simulate_mutants("early", PER_FILE);
    if let Some((why, text)) = early.first() {
        panic!(
            "{} runs ended early with no failure; the first, {why}:\n-----\n{text}\n-----",
            early.len()
        );
    }
}
