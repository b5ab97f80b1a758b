//! Running a model in-process as the integration tests do: flatten a class (of a file, of
//! the embedded library, or of a text written to a temporary file), simulate it, read the
//! CSV into [`Results`]. One copy for every test file that simulates (included with
//! `#[path]`, next to `common/results.rs`, which it needs as `results`).

#![allow(dead_code)]

use std::sync::atomic::{AtomicUsize, Ordering};

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

use super::results::Results;

/// A text written to `<temp>/hydrosim-<pid>-<n>/<class>.mo`, removed when dropped.
pub struct ModelFile {
    dir: std::path::PathBuf,
    pub path: String,
}

impl ModelFile {
    pub fn new(text: &str, class: &str) -> ModelFile {
        static NEXT: AtomicUsize = AtomicUsize::new(0);
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("hydrosim-{}-{n}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join(format!("{class}.mo"));
        std::fs::write(&file, text).unwrap();
        let path = file.to_str().unwrap().to_string();
        ModelFile { dir, path }
    }
}

impl Drop for ModelFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// `SimulateOptions` that stop at `stop`, the rest default.
pub fn stop_at(stop: f64) -> SimulateOptions {
    SimulateOptions {
        stop: Some(stop),
        ..SimulateOptions::default()
    }
}

/// What a successful run gives: the table and where the solver stopped.
pub struct Run {
    pub results: Results,
    pub end_time: f64,
}

/// `class` of `target` (a file; with `class` `None`, `target` is a class of the embedded
/// library or a file of one class) flattened and simulated with `opts`: the results, or the
/// rendered errors when flattening fails or the run stops with a failure.
pub fn try_run(target: &str, class: Option<&str>, opts: &SimulateOptions) -> Result<Run, String> {
    let mut report = Report::new();
    let flat = report.flatten(target, class, &LibraryOptions::default());
    let mut csv = Vec::new();
    let outcome = flat.and_then(|f| report.simulate(f, opts, &mut csv));
    match outcome {
        Some(o) if o.failure.is_none() => Ok(Run {
            results: Results::from_csv(&String::from_utf8(csv).expect("utf-8")),
            end_time: o.stats.end_time,
        }),
        Some(o) => Err(format!("{:?}\n{}", o.failure, report.render())),
        None => Err(report.render()),
    }
}

/// [`try_run`] of `class` in `text` (written to a temporary file): the results or the
/// rendered errors.
pub fn try_run_text(text: &str, class: &str, opts: &SimulateOptions) -> Result<Results, String> {
    let file = ModelFile::new(text, class);
    try_run(&file.path, Some(class), opts).map(|run| run.results)
}

/// [`try_run`], which must succeed and reach `stop`: the solver's end time and the last row
/// both at `stop` (within 1e-12 relative). Panics with the errors otherwise.
pub fn run_to(target: &str, class: Option<&str>, opts: &SimulateOptions, stop: f64) -> Results {
    let name = class.unwrap_or(target);
    let run = try_run(target, class, opts).unwrap_or_else(|e| panic!("{name}: {e}"));
    let close = |t: f64| (t - stop).abs() <= 1e-12 * stop.max(1.0);
    assert!(
        close(run.end_time),
        "{name} stopped at {} instead of {stop}",
        run.end_time
    );
    let t_last = *run.results.time().last().expect("rows");
    assert!(
        close(t_last),
        "{name}: last row at {t_last}, stop time {stop}"
    );
    run.results
}

/// The error codes `class` of `target` is refused with: flattening, else simulating to
/// the end. Fails the test when it is accepted.
pub fn refused_codes(target: &str, class: &str) -> Vec<String> {
    let mut report = Report::new();
    let flat = report.flatten(target, Some(class), &LibraryOptions::default());
    if let Some(flat) = flat.filter(|_| !report.has_errors()) {
        let mut sink = std::io::sink();
        report.simulate(flat, &SimulateOptions::default(), &mut sink);
    }
    let rendered = report.render();
    let codes: Vec<String> = rendered
        .lines()
        .filter_map(|l| l.strip_prefix("error["))
        .filter_map(|l| l.split(']').next())
        .map(String::from)
        .collect();
    assert!(!codes.is_empty(), "{class} was accepted:\n{rendered}");
    codes
}
