//! Simulation speed: `cargo bench --bench simulate` (`RUNS=n` timed runs, best taken,
//! default 3).
//!
//! (a) The cost of one right-hand-side evaluation (and one Jacobian-vector product) of the
//! compiled orifice/volume chain of `flatten.rs` at 10, 100, 1,000 and 10,000 volumes, in
//! ns per call, with each backend (the tape interpreter, the Cranelift JIT, whose compile
//! time is shown), next to a reference measured in the same run: the same right-hand side
//! written by hand in Rust. Both backends' derivatives are checked equal bit for bit.
//! (b) Full runs through `Report::simulate` (default backend) with each method (BDF, ESDIRK34, TR-BDF2): a
//! 100 Hz PWM-fed volume for 1 s (200 switching instants), and the 100-volume chain filling
//! from the supply for 20 ms. Prints steps, evaluations, events, wall time and the error
//! against the exact solution (the PWM volume's piecewise exponential; the chain's steady
//! state), so the default method can be chosen on cost at equal accuracy. `solve ms` is
//! `Stats::wall` (integration, including formatting the CSV rows); `total ms` the whole
//! `Report::simulate` call (analysis and compilation too). The chain's runs write 11 rows of
//! its pressures; a last line shows the cost of writing 1001 rows, and every column.

use std::hint::black_box;
use std::io::Write;
use std::time::Duration;
mod common;

use common::{TempModel, best_of, chain, ms};
use hydrosim::diagnostics::Report;
use hydrosim::jit::Backend;
use hydrosim::pipeline::SimulateOptions;
use hydrosim::runtime::{SimModel, compile};
use hydrosim::solve::{Method, OdeModel, Stats};

const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

fn runs() -> usize {
    std::env::var("RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3)
}

fn main() {
    println!(
        "(a) right-hand side of the orifice/volume chain, best of {} runs",
        runs()
    );
    println!(
        "  {:>7} {:>10} {:>10} {:>10} {:>10} {:>10} {:>8} {:>8} {:>9}",
        "volumes",
        "rhs tape",
        "rhs jit",
        "jvp tape",
        "jvp jit",
        "by hand",
        "tape/hand",
        "jit/hand",
        "jit ms"
    );
    for pairs in [10, 100, 1_000, 10_000] {
        rhs_row(pairs);
    }
    println!(
        "\n(b) full simulations through Report::simulate, best of {} runs",
        runs()
    );
    pwm_table();
    chain_table(100);
}

/// The compiled chain as the integrator sees it, with the time `backend` took to compile.
fn sim_model(pairs: usize, backend: Backend) -> (SimModel, Duration) {
    let file = TempModel::new("Gen.mo", &chain(pairs, 1));
    let flat = file.flatten(Some("Gen.Circuit"));
    let a = hydrosim::structure::analyse(&flat).unwrap();
    let mut compiled = compile(&flat, &a).unwrap();
    let started = std::time::Instant::now();
    let notes = hydrosim::jit::select(&mut compiled, backend);
    assert!(notes.is_empty(), "{notes:?}");
    (SimModel::new(compiled, 0.0), started.elapsed())
}

/// Per call of `rhs` and `jvp` in ns, and the derivatives, of the chain on `backend`.
fn rhs_cost(pairs: usize, backend: Backend) -> (f64, f64, Vec<f64>, Vec<f64>, Duration) {
    let (model, jit) = sim_model(pairs, backend);
    let n = model.n_states();
    let x = start(&model);
    let (mut dx, v) = (vec![0.0; n], vec![1.0; n]);
    let rhs = per_call(n, || model.rhs(0.0, black_box(&x), black_box(&mut dx)));
    model.rhs(0.0, &x, &mut dx);
    let jvp = per_call(n, || {
        model.jvp(0.0, black_box(&x), black_box(&v), black_box(&mut dx))
    });
    let mut jv = vec![0.0; n];
    model.jvp(0.0, &x, &v, &mut jv);
    model.rhs(0.0, &x, &mut dx);
    (rhs, jvp, dx, jv, jit)
}

/// The chain's initial state, each pressure raised by 1e3 Pa times its index.
fn start(model: &SimModel) -> Vec<f64> {
    let mut x = vec![0.0; model.n_states()];
    model.initial_state(0.0, &mut x);
    x.iter_mut()
        .enumerate()
        .for_each(|(i, p)| *p += 1e3 * i as f64);
    x
}

/// Nanoseconds per call of `f`, over enough calls for about 10^7 state updates.
fn per_call(n: usize, mut f: impl FnMut()) -> f64 {
    let calls = (10_000_000 / n).max(1_000);
    let best = best_of(runs(), || (0..calls).for_each(|_| f()));
    best.as_secs_f64() * 1e9 / calls as f64
}

fn rhs_row(pairs: usize) {
    let (tape, tape_jvp, by_model, jv_tape, _) = rhs_cost(pairs, Backend::Tape);
    let (jit, jit_jvp, by_jit, jv_jit, compile) = rhs_cost(pairs, Backend::JitSync);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&by_model), bits(&by_jit), "the backends' rhs differ");
    assert_eq!(bits(&jv_tape), bits(&jv_jit), "the backends' jvp differ");
    let n = by_model.len();
    let x = start(&sim_model(pairs, Backend::Tape).0);
    let mut dx = vec![0.0; n];
    let by_hand = per_call(n, || chain_rhs(black_box(&x), black_box(&mut dx)));
    chain_rhs(&x, &mut dx);
    let worst = dx
        .iter()
        .zip(&by_model)
        .map(|(a, b)| (a - b).abs() / a.abs().max(1.0))
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-9,
        "hand-written rhs disagrees with the model by {worst:e}"
    );
    println!(
        "  {n:>7} {tape:>10.0} {jit:>10.0} {tape_jvp:>10.0} {jit_jvp:>10.0} {by_hand:>10.0} {:>8.1} {:>8.2} {:>9.1}",
        tape / by_hand,
        jit / by_hand,
        ms(compile)
    );
}

/// The chain's right-hand side written by hand: `der(p_i) = E/V (q_i - q_{i+1})` with
/// `q_i = G_i (p_{i-1} - p_i)`, `G_i = (1 + i mod 7) 1e-9`.
fn chain_rhs(p: &[f64], dx: &mut [f64]) {
    let (supply, tank, c) = (1e7, 8e5, 1.4e9 / 1e-6);
    let n = p.len();
    let g = |i: usize| (1 + i % 7) as f64 * 1e-9;
    let at = |i: usize| if i < n { p[i] } else { tank };
    let mut q_in = g(0) * (supply - p[0]);
    for i in 0..n {
        let q_out = g(i + 1) * (p[i] - at(i + 1));
        dx[i] = c * (q_in - q_out);
        q_in = q_out;
    }
}

const PWM: &str =
    "model PwmVolume \"100 Hz PWM valve into a volume drained by a laminar resistance\"
  parameter Real period = 0.01;
  parameter Real duty = 0.3;
  parameter Real E = 1.4e9;
  parameter Real V = 1e-4;
  parameter Real q_in = 1e-4;
  parameter Real R = 2.8e10;
  discrete Real tOn(start = 0, fixed = true);
  Real u;
  Real p(start = 0, fixed = true);
equation
  when sample(0, period) then
    tOn = time;
  end when;
  u = if time - tOn < duty * period then 1 else 0;
  der(p) = E / V * (u * q_in - p / R);
  annotation(experiment(StopTime = 1, Interval = 0.001, Tolerance = 1e-6));
end PwmVolume;
";

/// The PWM volume's exact pressure: `p' = b u - a p`, exponential between the switchings.
fn pwm_exact(t: f64) -> f64 {
    let (period, duty) = (0.01, 0.3);
    let (a, b) = (1.4e9 / (1e-4 * 2.8e10), 1.4e9 * 1e-4 / 1e-4);
    let (mut p, mut t0) = (0.0, 0.0);
    while t0 < t {
        let k = (t0 / period + 1e-9).floor();
        let on = t0 - k * period < duty * period - 1e-12;
        let end = if on {
            k * period + duty * period
        } else {
            (k + 1.0) * period
        };
        let target = if on { b / a } else { 0.0 };
        let until = end.min(t);
        p = target + (p - target) * (-a * (until - t0)).exp();
        t0 = until;
    }
    p
}

/// Results of one run: statistics, the wall time of the whole `Report::simulate` call,
/// and the CSV written.
struct Run {
    stats: Stats,
    total: Duration,
    csv: String,
}

fn simulate(file: &TempModel, model: Option<&str>, opts: &SimulateOptions) -> Run {
    let flat = file.flatten(model);
    let mut best: Option<Run> = None;
    for _ in 0..runs() {
        let mut csv = Vec::new();
        let started = std::time::Instant::now();
        let outcome = Report::new()
            .simulate(flat.clone(), opts, &mut csv)
            .expect("simulates");
        let total = started.elapsed();
        assert!(outcome.failure.is_none(), "{:?}", outcome.failure);
        if best.as_ref().is_none_or(|b| total < b.total) {
            best = Some(Run {
                stats: outcome.stats,
                total,
                csv: String::from_utf8(csv).unwrap(),
            });
        }
    }
    best.unwrap()
}

/// The CSV as a header and rows of numbers.
fn table(csv: &str) -> (Vec<&str>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let names = lines.next().unwrap().split(',').collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (names, rows)
}

fn print_header(what: &str) {
    println!("\n  {what}");
    println!(
        "  {:<9} {:>6} {:>5} {:>7} {:>6} {:>6} {:>6} {:>6} {:>5} {:>9} {:>9} {:>11}",
        "method",
        "steps",
        "rej",
        "rhs",
        "jvp",
        "jac",
        "LU",
        "t-ev",
        "s-ev",
        "solve ms",
        "total ms",
        "max error"
    );
}

fn print_run(method: Method, r: &Run, error: f64, unit: &str) {
    let s = &r.stats;
    println!(
        "  {:<9} {:>6} {:>5} {:>7} {:>6} {:>6} {:>6} {:>6} {:>5} {:>9.1} {:>9.1} {:>8.2e} {unit}",
        format!("{method:?}"),
        s.steps,
        s.rejected_steps,
        s.rhs_evals,
        s.jvp_evals,
        s.jac_evals,
        s.linear_setups,
        s.time_events,
        s.state_events,
        ms(s.wall),
        ms(r.total),
        error
    );
}

fn pwm_table() {
    let file = TempModel::new("PwmVolume.mo", PWM);
    print_header(
        "PWM volume, 100 Hz, 1 s, tolerance 1e-6 (exact p up to 2.8e6 Pa); error = max |p - exact| / 2.8e6 over the grid",
    );
    for method in METHODS {
        let opts = SimulateOptions {
            method,
            ..SimulateOptions::default()
        };
        let r = simulate(&file, None, &opts);
        let (names, rows) = table(&r.csv);
        let (it, ip) = (column(&names, "time"), column(&names, "p"));
        let error = rows
            .iter()
            .map(|row| (row[ip] - pwm_exact(row[it])).abs())
            .fold(0.0, f64::max)
            / 2.8e6;
        print_run(method, &r, error, "");
    }
    std::io::stdout().flush().ok();
}

fn column(names: &[&str], name: &str) -> usize {
    names
        .iter()
        .position(|n| *n == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

/// The chain's steady pressures: one flow through every orifice in series.
fn chain_steady(pairs: usize) -> Vec<f64> {
    let g = |i: usize| (1 + i % 7) as f64 * 1e-9;
    let resistance: f64 = (0..=pairs).map(|i| 1.0 / g(i)).sum();
    let q = (1e7 - 8e5) / resistance;
    let mut p = 1e7;
    (0..pairs)
        .map(|i| {
            p -= q / g(i);
            p
        })
        .collect()
}

fn chain_table(pairs: usize) {
    let file = TempModel::new("Gen.mo", &chain(pairs, 1));
    print_header(&format!(
        "{pairs}-volume chain, 20 ms, tolerance 1e-6, from 1e5 Pa, 11 rows of the {pairs} pressures; error = max |p - steady| at the end"
    ));
    let steady = chain_steady(pairs);
    let vars = vec!["v*.port.p".to_string()];
    let opts = SimulateOptions {
        stop: Some(0.02),
        interval: Some(2e-3),
        ..SimulateOptions::default()
    };
    for method in METHODS {
        let opts = SimulateOptions {
            method,
            vars: vars.clone(),
            ..opts.clone()
        };
        let r = simulate(&file, Some("Gen.Circuit"), &opts);
        let (names, rows) = table(&r.csv);
        let last = rows.last().unwrap();
        let error = (0..pairs)
            .map(|i| (last[column(&names, &format!("v{i}.port.p"))] - steady[i]).abs())
            .fold(0.0, f64::max);
        print_run(method, &r, error, "Pa");
    }
    output_cost(&file, &opts);
}

/// Bdf on the chain again, writing 1001 rows instead of 11: the pressures, then every column.
fn output_cost(file: &TempModel, opts: &SimulateOptions) {
    let fine = SimulateOptions {
        interval: Some(2e-5),
        ..opts.clone()
    };
    let some = simulate(
        file,
        Some("Gen.Circuit"),
        &SimulateOptions {
            vars: vec!["v*.port.p".into()],
            ..fine.clone()
        },
    );
    let all = simulate(file, Some("Gen.Circuit"), &fine);
    let columns = |r: &Run| table(&r.csv).0.len() - 1;
    println!(
        "  output cost, Bdf, 1001 rows: {} columns solve {:.1} ms; all {} columns solve {:.1} ms",
        columns(&some),
        ms(some.stats.wall),
        columns(&all),
        ms(all.stats.wall)
    );
}
