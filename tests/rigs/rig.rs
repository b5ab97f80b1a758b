//! Helpers of the rig tests (tests/rigs.rs) and sweeps (tests/rigs_sweeps.rs): running an
//! experiment of models/ through the library API, the rig's analytic figures from
//! shared/rigs.md, the oscillation test of the gain search, and comparisons of two runs.

#![allow(dead_code)]

use std::f64::consts::PI;
use std::fmt;
use std::time::Instant;

use hydrosim::diagnostics::Report;
use hydrosim::flat::{FlatExpr, Literal};
use hydrosim::output::matches_glob;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;

use super::results::Results;

/// Every shipped experiment.
pub const EXPERIMENTS: [&str; 12] = [
    "HBC030.Experiments.SineTracking",
    "HBC030.Experiments.RampTracking",
    "HBC030.Experiments.Holding",
    "HBC030.Experiments.GainStep",
    "HBC030.Experiments.SteadyStateForward",
    "HBC030.Experiments.SteadyStateForwardPlate",
    "HBC030.Experiments.SteadyStateRecuperation",
    "HBC030.Experiments.ComplementaryHolding",
    "HPD.Experiments.SineTracking",
    "HPD.Experiments.RampTracking",
    "HPD.Experiments.Holding",
    "HPD.Experiments.GainStep",
];

/// Steps of the gain grids of docs/rigs.md (1/m).
pub const HPD_GAIN_STEP: f64 = 10.0;
pub const HBC_GAIN_STEP: f64 = 25.0;

/// Rig parameters of shared/rigs.md.
pub const P_S: f64 = 100e5;
pub const P_T: f64 = 8e5;
pub const M: f64 = 20.0;
pub const G: f64 = 9.81;
pub const R_H: f64 = 400.0;
pub const E_OIL: f64 = 1.4e9;

pub fn a1() -> f64 {
    PI / 4.0 * 0.032f64.powi(2)
}

pub fn a2() -> f64 {
    PI / 4.0 * (0.032f64.powi(2) - 0.020f64.powi(2))
}

/// (p_S A_2 + m g)/A_1: 63.4 bar.
pub fn p_hold() -> f64 {
    (P_S * a2() + M * G) / a1()
}

/// (p_S A_2 + m g -+ r_H)/A_1: 58.4 .. 68.4 bar.
pub fn stiction_band() -> (f64, f64) {
    (p_hold() - R_H / a1(), p_hold() + R_H / a1())
}

/// Gas spring and load at the holding pressure: f = sqrt(A_1^2/(m C))/(2 pi),
/// C = V_G/(kappa p) + (V_A - V_G)/E + v_oil/E, V_G = V_A (p_0G/p)^(1/kappa).
pub fn gas_spring_frequency(v_oil: f64) -> f64 {
    let (v_a, p_0g, kappa, p) = (0.04e-3, 40e5, 1.4, p_hold());
    let v_g = v_a * (p_0g / p).powf(1.0 / kappa);
    let c = v_g / (kappa * p) + (v_a - v_g) / E_OIL + v_oil / E_OIL;
    (a1() * a1() / (M * c)).sqrt() / (2.0 * PI)
}

pub fn rel(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}

/// One run and what it cost.
pub struct Run {
    pub r: Results,
    pub tolerance: f64,
    pub stop: f64,
    pub wall: f64,
    pub steps: usize,
}

/// The columns written when the experiment has them.
const OUTPUTS: [&str; 10] = [
    "x",
    "v",
    "x_ref",
    "p_A",
    "p_0",
    "p_min_nodes",
    "energy.W",
    "W_*",
    "V_A",
    "q_*",
];

/// Simulates `class` from the embedded library to its annotated stop time.
pub fn simulate(class: &str, sets: &[(&str, f64)], method: Method, tol: Option<f64>) -> Run {
    run(class, None, sets, method, tol)
}

/// Simulates `class` to `stop` (a cut of the experiment for CI).
pub fn simulate_to(
    class: &str,
    stop: f64,
    sets: &[(&str, f64)],
    method: Method,
    tol: Option<f64>,
) -> Run {
    run(class, Some(stop), sets, method, tol)
}

fn run(
    class: &str,
    stop: Option<f64>,
    sets: &[(&str, f64)],
    method: Method,
    tol: Option<f64>,
) -> Run {
    let mut report = Report::new();
    let flat = report.flatten(class, None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let tolerance = tol.or(flat.experiment.tolerance).unwrap_or(1e-6);
    let stop = stop.or(flat.experiment.stop_time).expect("a stop time");
    let opts = SimulateOptions {
        stop: Some(stop),
        tolerance: Some(tolerance),
        method,
        sets: sets.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        vars: OUTPUTS
            .iter()
            .filter(|p| flat.variables.iter().any(|v| matches_glob(p, &v.name)))
            .map(|p| p.to_string())
            .collect(),
        ..SimulateOptions::default()
    };
    let started = Instant::now();
    let mut csv = Vec::new();
    let outcome = report
        .simulate(flat, &opts, &mut csv)
        .unwrap_or_else(|| panic!("{}", report.render()));
    let wall = started.elapsed().as_secs_f64();
    assert!(outcome.failure.is_none(), "{class}: {:?}", outcome.failure);
    assert!(
        (outcome.stats.end_time - stop).abs() <= 1e-9 * stop.max(1.0),
        "{class} ended early"
    );
    eprintln!(
        "{class} {method:?} tol {tolerance:e} to {stop} s: wall {wall:.2} s, real-time factor {:.2}, {} steps",
        wall / stop,
        outcome.stats.steps
    );
    let r = Results::from_csv(&String::from_utf8(csv).expect("utf-8"));
    Run {
        r,
        tolerance,
        stop,
        wall,
        steps: outcome.stats.steps,
    }
}

/// The stop time of `class`'s experiment annotation.
pub fn parameter_stop(class: &str) -> f64 {
    let mut report = Report::new();
    let flat = report
        .flatten(class, None, &LibraryOptions::default())
        .expect("flattens");
    flat.experiment.stop_time.expect("a stop time")
}

/// A run that may fail: the rendered error instead of a panic.
pub fn try_simulate_to(class: &str, stop: f64, method: Method, tol: f64) -> Result<Run, String> {
    let (class, method) = (class.to_string(), method);
    std::panic::catch_unwind(move || simulate_to(&class, stop, &[], method, Some(tol))).map_err(
        |e| {
            e.downcast_ref::<String>()
                .cloned()
                .unwrap_or_else(|| "a panic".into())
        },
    )
}

/// The default of a parameter bound to a literal in `class`.
pub fn parameter_default(class: &str, name: &str) -> f64 {
    let mut report = Report::new();
    let flat = report
        .flatten(class, None, &LibraryOptions::default())
        .expect("flattens");
    let id = flat.find(name).expect("a parameter");
    match &flat.variables[id.0 as usize].binding {
        Some(FlatExpr::Literal(Literal::Real(v))) => *v,
        Some(FlatExpr::Literal(Literal::Integer(v))) => *v as f64,
        other => panic!("{name} is not bound to a literal: {other:?}"),
    }
}

impl Results {
    /// `name` at time `t`, linearly interpolated between rows.
    pub fn interpolate(&self, name: &str, t: f64) -> f64 {
        let (time, y) = (self.time(), self.column(name));
        let i = time.partition_point(|&s| s <= t).clamp(1, time.len() - 1);
        let (t0, t1) = (time[i - 1], time[i]);
        if t1 == t0 {
            return y[i];
        }
        y[i - 1] + (y[i] - y[i - 1]) * (t - t0) / (t1 - t0)
    }
}

/// The time average of `name` over [t0, t1] (trapezoidal over the rows).
pub fn mean_over(r: &Results, name: &str, t0: f64, t1: f64) -> f64 {
    let t = r.time();
    let mut integral = 0.0;
    for i in 1..t.len() {
        let (a, b) = (t[i - 1].max(t0), t[i].min(t1));
        if b > a {
            let (ya, yb) = (r.interpolate(name, a), r.interpolate(name, b));
            integral += 0.5 * (ya + yb) * (b - a);
        }
    }
    integral / (t1 - t0)
}

/// The frequency of `name` from its upward crossings of its mid-range after `t0` (a
/// position: a velocity has exact zeros, and -0, at every re-stick).
pub fn frequency_of(r: &Results, name: &str, t0: f64) -> f64 {
    let (t, y) = (r.time(), r.column(name));
    let after = || (0..t.len()).filter(|&i| t[i] > t0).map(|i| y[i]);
    let mid =
        0.5 * (after().fold(f64::INFINITY, f64::min) + after().fold(f64::NEG_INFINITY, f64::max));
    let mut ups = Vec::new();
    for i in 1..t.len() {
        if t[i - 1] > t0 && y[i - 1] < mid && y[i] >= mid {
            ups.push(t[i - 1] + (t[i] - t[i - 1]) * (mid - y[i - 1]) / (y[i] - y[i - 1]));
        }
    }
    assert!(ups.len() >= 3, "too few crossings of {name}: {}", ups.len());
    (ups.len() - 1) as f64 / (ups[ups.len() - 1] - ups[0])
}

/// Reversals of the sign of `v` over [t0, t1] (zero rows skipped).
pub fn reversals(r: &Results, t0: f64, t1: f64) -> usize {
    reversals_above(r, t0, t1, 0.0)
}

/// Reversals of the sign of `v` over [t0, t1], counting only rows with |v| > `v_min` (so
/// creeping near the stick does not count).
pub fn reversals_above(r: &Results, t0: f64, t1: f64, v_min: f64) -> usize {
    let (t, v) = (r.time(), r.column("v"));
    let mut last = 0.0f64;
    let mut n = 0;
    for i in 0..t.len() {
        if t[i] < t0 || t[i] > t1 || v[i].abs() <= v_min {
            continue;
        }
        if last != 0.0 && v[i].signum() != last {
            n += 1;
        }
        last = v[i].signum();
    }
    n
}

/// The oscillation test of shared/rigs.md: over the last 1 s the velocity's standard
/// deviation exceeds 1 mm/s and the velocity reverses at least twice.
pub fn oscillates(r: &Results) -> bool {
    let t_end = *r.time().last().unwrap();
    let (t, v) = (r.time(), r.column("v"));
    let last: Vec<f64> = (0..t.len())
        .filter(|&i| t[i] >= t_end - 1.0)
        .map(|i| v[i])
        .collect();
    let mean = last.iter().sum::<f64>() / last.len() as f64;
    let sd = (last.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / last.len() as f64).sqrt();
    sd > 1e-3 && reversals(r, t_end - 1.0, t_end) >= 2
}

/// Rows where the load is stuck (v = 0 in this and the neighbouring rows) have p_A in the
/// stiction band (a hundredth of a bar for the event location).
pub fn assert_stuck_in_band(r: &Results) {
    let (lo, hi) = stiction_band();
    let (v, p) = (r.column("v"), r.column("p_A"));
    let mut stuck = 0;
    for i in 1..v.len() - 1 {
        if v[i - 1] == 0.0 && v[i] == 0.0 && v[i + 1] == 0.0 {
            stuck += 1;
            assert!(
                p[i] > lo - 1e3 && p[i] < hi + 1e3,
                "stuck at p_A = {} bar",
                p[i] / 1e5
            );
        }
    }
    assert!(stuck > 0, "the load never stuck");
}

/// Differences between two runs of one experiment.
pub struct Difference {
    pub x_max: f64,
    pub p_a_max: f64,
    pub energy_rel: f64,
    /// Relative difference of the time-mean chamber pressure over the second half of the run.
    pub p_a_mean_rel: f64,
}

impl fmt::Display for Difference {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(
            f,
            "max |dx| {:.3e} m, max |dp_A| {:.3e} bar, energy {:.3e}, mean p_A {:.3e} (relative)",
            self.x_max,
            self.p_a_max / 1e5,
            self.energy_rel,
            self.p_a_mean_rel
        )
    }
}

/// Compares `b` with `a` at the rows of `a` (b interpolated).
pub fn compare(a: &Results, b: &Results) -> Difference {
    let t = a.time();
    let (xa, pa) = (a.column("x"), a.column("p_A"));
    // The mean over the second half of the run: for the sine, its second period, the one
    // docs/rigs.md reports.
    let t1 = t[t.len() - 1];
    let t0 = 0.5 * (t[0] + t1);
    let mut d = Difference {
        x_max: 0.0,
        p_a_max: 0.0,
        energy_rel: 0.0,
        p_a_mean_rel: rel(mean_over(b, "p_A", t0, t1), mean_over(a, "p_A", t0, t1)),
    };
    for i in 0..t.len() {
        d.x_max = d.x_max.max((xa[i] - b.interpolate("x", t[i])).abs());
        d.p_a_max = d.p_a_max.max((pa[i] - b.interpolate("p_A", t[i])).abs());
    }
    let (wa, wb) = (a.last("energy.W"), b.last("energy.W"));
    d.energy_rel = (wa - wb).abs() / wa.abs().max(wb.abs()).max(1.0);
    d
}
