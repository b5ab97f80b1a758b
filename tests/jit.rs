//! The two backends (`--backend tape|jit`) give the same run, bit for bit: every shipped
//! experiment (cut short) and every test model of tests/simulate/, tests/faults/ and tests/events/ is
//! simulated with each, and the CSV (shortest round-trip floats: equal text is equal
//! bits), the statistics and the failure, if any, must be identical. Bit equality (not a
//! tolerance) is the claim because the native code performs the interpreter's IEEE
//! operations in its order, without fused multiply-adds or reassociation, and calls the
//! interpreter's own functions for everything else (src/jit/). The JIT's own notes (a tape
//! left to the interpreter) must be absent: every tape of these models compiles.

use hydrosim::diagnostics::Report;
use hydrosim::jit::Backend;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;

/// What a run produced, as text, for comparing two of them.
#[derive(Debug, PartialEq)]
struct Run {
    csv: String,
    stats: String,
    failure: String,
    messages: Vec<String>,
}

/// Simulates `source` (a file or class) to `stop` (capped by its annotation) with `backend`.
fn run(source: &str, stop: f64, method: Method, backend: Backend) -> Option<Run> {
    let mut report = Report::new();
    let flat = report.flatten(source, None, &LibraryOptions::default())?;
    let stop = flat.experiment.stop_time.map_or(stop, |s| s.min(stop));
    let opts = SimulateOptions {
        stop: Some(stop),
        method,
        backend,
        ..SimulateOptions::default()
    };
    let mut csv = Vec::new();
    let outcome = report.simulate(flat, &opts, &mut csv)?;
    let mut stats = outcome.stats.clone();
    stats.wall = Default::default();
    Some(Run {
        csv: String::from_utf8(csv).unwrap(),
        stats: format!("{stats:?}"),
        failure: format!("{:?}", outcome.failure),
        messages: outcome.messages.clone(),
    })
}

/// Both backends on `source`; returns whether it simulated at all.
fn same_with_both(source: &str, stop: f64, method: Method) -> bool {
    let tape = run(source, stop, method, Backend::Tape);
    let jit = run(source, stop, method, Backend::JitSync);
    if let Some(jit) = &jit {
        let notes: Vec<_> = jit
            .messages
            .iter()
            .filter(|m| m.contains("--backend"))
            .collect();
        assert!(notes.is_empty(), "{source}: {notes:?}");
    }
    assert!(tape == jit, "{source} with {method:?}: the backends differ");
    tape.is_some()
}

/// The experiments of models/, from their packages' order (partial classes skipped).
fn experiments() -> Vec<String> {
    let mut out = Vec::new();
    for rig in ["HBC030", "HPD"] {
        let order = std::fs::read_to_string(format!("models/{rig}/Experiments/package.order"))
            .expect("package.order");
        let names = order.lines().map(str::trim).filter(|n| !n.is_empty());
        let names = names.filter(|n| !n.starts_with("Partial"));
        out.extend(names.map(|n| format!("{rig}.Experiments.{n}")));
    }
    out
}

fn models_in(dir: &str) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mo"))
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    files.sort();
    files
}

#[test]
fn every_shipped_experiment_runs_the_same_on_both_backends() {
    let list = experiments();
    assert!(list.len() >= 10, "{list:?}");
    for class in &list {
        assert!(
            same_with_both(class, 0.02, Method::Bdf),
            "{class} did not simulate"
        );
    }
}

#[test]
fn the_event_models_run_the_same_on_both_backends_with_every_method() {
    let files = models_in("tests/events");
    assert!(files.len() >= 20);
    for file in &files {
        for method in [Method::Bdf, Method::Esdirk34, Method::TrBdf2] {
            same_with_both(file, 0.5, method);
        }
    }
}

#[test]
fn the_simulation_and_fault_models_run_the_same_on_both_backends() {
    let mut files = models_in("tests/simulate");
    files.extend(models_in("tests/faults"));
    assert!(files.len() >= 15);
    let simulated = files
        .iter()
        .filter(|f| same_with_both(f, 2.0, Method::Bdf))
        .count();
    assert!(
        simulated >= files.len() / 2,
        "{simulated} of {}",
        files.len()
    );
}
