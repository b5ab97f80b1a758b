//! `--backend jit` compiles the native code on a background thread and attaches it to
//! the tapes while the solver runs: the run's results must not depend on when it arrives.
//! Each model is run with the native code attached before the first step, after step k
//! for several k, and never (the interpreter throughout), and every run's CSV (shortest
//! round-trip floats: equal text is equal bits), statistics and failure must be
//! identical. The attachment is forced through the progress hook, which the solver calls
//! after every step, so the moment is exact and the test deterministic. Also: the
//! background compile attaches every tape of a model, stops without attaching when the
//! model is gone, and a run on the default backend gives the interpreter's results.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use hydrosim::diagnostics::Report;
use hydrosim::flat::FlatModel;
use hydrosim::jit::{self, Attachment, Backend, Finished};
use hydrosim::pipeline::{self, LibraryOptions, SimulateOptions};
use hydrosim::runtime::CompiledModel;
use hydrosim::solve::Progress;
use hydrosim::structure::Analysis;

/// What a run produced, as text.
#[derive(Debug, PartialEq)]
struct Run {
    csv: String,
    stats: String,
    failure: String,
}

/// Attaches `attachment` after step `at` (counting from 1), once.
struct AttachAt {
    at: usize,
    steps: AtomicUsize,
    filled: AtomicUsize,
    attachment: Attachment,
}

impl Progress for AttachAt {
    fn update(&self, _start: f64, _t: f64, _stop: f64) {
        if self.steps.fetch_add(1, Ordering::Relaxed) + 1 == self.at {
            let filled = self.attachment.attach();
            self.filled.store(filled, Ordering::Relaxed);
        }
    }
}

fn flatten(class: &str) -> FlatModel {
    let mut report = Report::new();
    let flat = report.flatten(class, None, &LibraryOptions::default());
    assert!(!report.has_errors(), "{}", report.render());
    flat.unwrap()
}

/// `class` flattened (stop at most `stop`), analysed and compiled, no native code.
fn compiled(class: &str, stop: f64) -> (FlatModel, Analysis, CompiledModel, SimulateOptions) {
    let mut flat = flatten(class);
    let stop = flat.experiment.stop_time.map_or(stop, |s| s.min(stop));
    let analysis = pipeline::analyse(&flat).unwrap();
    flat.variables
        .extend(analysis.sorted.auxiliary.iter().cloned());
    let compiled = pipeline::compile(&flat, &analysis).unwrap();
    let opts = SimulateOptions {
        stop: Some(stop),
        backend: Backend::Tape,
        ..SimulateOptions::default()
    };
    (flat, analysis, compiled, opts)
}

fn tapes(model: &CompiledModel) -> usize {
    model.segments.len() + 2
}

/// A run of `class` with the native code attached before the first step (`Some(0)`),
/// after step k (`Some(k)`), or never; the run, and how many tapes the attachment filled.
fn run(class: &str, stop: f64, at: Option<usize>) -> (Run, usize) {
    let (flat, analysis, compiled, opts) = compiled(class, stop);
    let attachment = jit::compile_detached(&compiled).unwrap();
    let mut filled = 0;
    if at == Some(0) {
        filled = attachment.attach();
    }
    let hook = Arc::new(AttachAt {
        at: at.unwrap_or(0),
        steps: AtomicUsize::new(0),
        filled: AtomicUsize::new(0),
        attachment,
    });
    let mut solver = pipeline::solver_options(&flat, &opts).unwrap();
    solver.progress = Some(hook.clone());
    let mut csv = Vec::new();
    let outcome = pipeline::solve(&flat, &analysis, compiled, solver, &[], &mut csv).unwrap();
    let mut stats = outcome.stats.clone();
    stats.wall = Default::default();
    let run = Run {
        csv: String::from_utf8(csv).unwrap(),
        stats: format!("{stats:?}"),
        failure: format!("{:?}", outcome.failure),
    };
    (run, filled + hook.filled.load(Ordering::Relaxed))
}

/// The runs of `class` with the code attached at step 0, after each of `steps` (every
/// tape filled: the run reached that step) and never are one run.
fn same_whenever_attached(class: &str, stop: f64, steps: &[usize]) {
    let (never, none) = run(class, stop, None);
    assert_eq!(none, 0);
    let n = tapes(&compiled(class, stop).2);
    let (first, filled) = run(class, stop, Some(0));
    assert_eq!(filled, n, "{class}: attached before the first step");
    assert!(first == never, "{class}: native from the start differs");
    for &k in steps {
        let (late, filled) = run(class, stop, Some(k));
        assert_eq!(filled, n, "{class}: attached after step {k}");
        assert!(late == never, "{class}: attached after step {k} differs");
    }
}

#[test]
fn the_hbc_sine_runs_the_same_whenever_the_native_code_attaches() {
    // delays, a torn loop, time events (the PWM) and state events (the check valves)
    same_whenever_attached("HBC030.Experiments.SineTracking", 0.02, &[1, 2, 17, 150]);
}

#[test]
fn the_hpd_step_runs_the_same_whenever_the_native_code_attaches() {
    same_whenever_attached("HPD.Experiments.GainStep", 0.05, &[1, 5, 40]);
}

#[test]
fn an_event_model_runs_the_same_whenever_the_native_code_attaches() {
    for file in ["tests/events/HBCSine.mo", "tests/events/LoopCV.mo"] {
        same_whenever_attached(file, 0.5, &[1, 3, 30]);
    }
}

#[test]
fn the_background_compile_attaches_every_tape_once() {
    let (_, _, model, _) = compiled("HPD.Experiments.SineTracking", 0.01);
    let copy = model.clone();
    let background = jit::background(&model);
    // the copy shares the tapes' slots: no second compile for it
    assert_eq!(jit::background(&copy).join(), Finished::Nothing);
    let finished = background.join();
    let n = tapes(&model);
    assert_eq!(
        finished,
        Finished::Attached {
            tapes: n,
            notes: Vec::new()
        }
    );
    let native = model.segments.iter().map(|s| &s.tape);
    assert!(
        native
            .chain([&model.discrete, &model.initial])
            .all(|t| t.is_native())
    );
    assert!(copy.segments.iter().all(|s| s.tape.is_native()));
}

#[test]
fn the_background_compile_attaches_nothing_once_the_model_is_gone() {
    let (_, _, model, _) = compiled("HBC030.Experiments.SineTracking", 0.01);
    let background = jit::background(&model);
    drop(model);
    // stopped before its next function, or finished with no tape left to fill
    let finished = background.join();
    assert!(
        matches!(
            finished,
            Finished::Cancelled | Finished::Attached { tapes: 0, .. }
        ),
        "{finished:?}"
    );
}

#[test]
fn a_run_on_the_default_backend_gives_the_interpreters_results() {
    let class = "HBC030.Experiments.GainStep";
    let text = |backend| {
        let mut flat = flatten(class);
        flat.experiment.stop_time = Some(0.05);
        let opts = SimulateOptions {
            backend,
            ..SimulateOptions::default()
        };
        let mut csv = Vec::new();
        let outcome = pipeline::simulate(flat, &opts, &mut csv).unwrap();
        assert!(outcome.failure.is_none(), "{:?}", outcome.failure);
        let mut stats = outcome.stats;
        stats.wall = Default::default();
        (String::from_utf8(csv).unwrap(), format!("{stats:?}"))
    };
    assert_eq!(Backend::default(), Backend::Jit);
    assert!(text(Backend::Jit) == text(Backend::Tape));
}
