//! CSV formatting speed: `cargo bench --bench output` (`RUNS=n` timed runs, best taken,
//! default 3). 200,000 rows of 20 result columns (values of the magnitudes a hydraulic run
//! writes: pressures in Pa, positions in m, flows in m^3/s, exact zeros) written through
//! `CsvSink` into memory, next to a reference measured in the same run: the same rows
//! formatted with `{:?}`, which the sink used before (the same shortest round-trip digits,
//! written by the standard library).

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::{Duration, Instant};

use hydrosim::output::CsvSink;
use hydrosim::solve::ResultSink;

const ROWS: usize = 200_000;
const COLUMNS: usize = 20;

fn runs() -> usize {
    std::env::var("RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3)
}

fn best_of(run: impl Fn() -> usize) -> (Duration, usize) {
    let mut best = Duration::MAX;
    let mut bytes = 0;
    for _ in 0..runs() {
        let clock = Instant::now();
        bytes = black_box(run());
        best = best.min(clock.elapsed());
    }
    (best, bytes)
}

fn row_values(i: usize) -> (f64, Vec<f64>) {
    let t = i as f64 * 1e-5;
    let values = (0..COLUMNS)
        .map(|c| match c % 4 {
            0 => 63.4e5 + 1e5 * (t * (c + 1) as f64).sin(),
            1 => 0.1 + 0.05 * (t * 2.07).sin(),
            2 => 1.6e-5 * (t * 31.0).cos(),
            _ => 0.0,
        })
        .collect();
    (t, values)
}

fn with_sink(rows: &[(f64, Vec<f64>)]) -> usize {
    let names: Vec<String> = (0..COLUMNS).map(|c| format!("v{c}")).collect();
    let mut out = Vec::with_capacity(ROWS * COLUMNS * 20);
    let mut sink = CsvSink::new(&mut out, &names, (0..COLUMNS).collect()).expect("header");
    for (t, values) in rows {
        sink.row(*t, values).expect("row");
    }
    drop(sink);
    out.len()
}

fn with_debug(rows: &[(f64, Vec<f64>)]) -> usize {
    let mut out = String::with_capacity(ROWS * COLUMNS * 20);
    for (t, values) in rows {
        let _ = write!(out, "{t:?}");
        for v in values {
            let _ = write!(out, ",{v:?}");
        }
        out.push('\n');
    }
    out.len()
}

fn main() {
    let rows: Vec<(f64, Vec<f64>)> = (0..ROWS).map(row_values).collect();
    let numbers = (ROWS * (COLUMNS + 1)) as f64;
    let (sink, sink_bytes) = best_of(|| with_sink(&rows));
    let (debug, debug_bytes) = best_of(|| with_debug(&rows));
    println!(
        "CSV of {ROWS} rows x {COLUMNS} columns, best of {} runs",
        runs()
    );
    for (what, d, bytes) in [
        ("CsvSink (ryu)", sink, sink_bytes),
        ("{:?} reference", debug, debug_bytes),
    ] {
        println!(
            "  {what:<16} {:>9.1} ms {:>7.1} ns/number {:>7.1} MB/s",
            d.as_secs_f64() * 1e3,
            d.as_secs_f64() * 1e9 / numbers,
            bytes as f64 / d.as_secs_f64() / 1e6
        );
    }
    println!(
        "  speed-up: {:.2}x",
        debug.as_secs_f64() / sink.as_secs_f64()
    );
}
