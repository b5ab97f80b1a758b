//! Fuzz target: any text as a `.mo` file through flatten and a 1 ms simulation (results to
//! memory). Writes the input to one temporary file per process; nothing else.
//! The simulation has a 2 s wall-clock deadline, so only a hang outside the integrator
//! (parsing, flattening, analysis) shows as a libFuzzer timeout.
#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use libfuzzer_sys::fuzz_target;

fn scratch() -> &'static PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("hydrosim-fuzz-{}", std::process::id()));
        let _ = std::fs::create_dir_all(&dir);
        dir.join("Fuzz.mo")
    })
}

fuzz_target!(|data: &[u8]| {
    let path = scratch();
    if std::fs::write(path, data).is_err() {
        return;
    }
    let mut report = Report::new();
    let target = path.to_string_lossy();
    if let Some(flat) = report.flatten(&target, None, &LibraryOptions::default()) {
        let opts = SimulateOptions {
            stop: Some(0.001),
            deadline: Some(std::time::Instant::now() + std::time::Duration::from_secs(2)),
            ..SimulateOptions::default()
        };
        let _ = report.simulate(flat, &opts, &mut Vec::new());
    }
    let _ = report.render();
});
