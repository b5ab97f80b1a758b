//! The sweeps behind docs/rigs.md, run by the ignored tests of tests/rigs.rs: the gain grid
//! of each drive, the steady-state efficiency characteristics of the HBC, and the table of
//! energies, velocity reversals, minimum node pressures and wall times of the experiments.
//! Points run on two threads (the machine's cores); each prints one line.

#![allow(dead_code)]

use std::sync::Mutex;
use std::thread;

use hydrosim::solve::Method;

use super::rig::*;

/// Runs `f` on every point, two at a time; results in the order of `points`.
pub fn par_map<P: Sync, R: Send>(points: &[P], f: impl Fn(&P) -> R + Sync) -> Vec<R> {
    let next = Mutex::new(0usize);
    let out: Mutex<Vec<(usize, R)>> = Mutex::new(Vec::new());
    thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = {
                        let mut n = next.lock().unwrap();
                        *n += 1;
                        *n - 1
                    };
                    let Some(p) = points.get(i) else { break };
                    let r = f(p);
                    out.lock().unwrap().push((i, r));
                }
            });
        }
    });
    let mut out = out.into_inner().unwrap();
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, r)| r).collect()
}

/// One gain of the grid: whether the gain test oscillates.
pub fn gain_point(class: &str, k: f64) -> bool {
    let run = simulate(class, &[("K_P", k)], Method::Bdf, None);
    let osc = oscillates(&run.r);
    println!(
        "{class} K_P = {k}: oscillates {osc} (wall {:.1} s)",
        run.wall
    );
    osc
}

/// A steady-state point of the converter on its resistive load: the averages over the last
/// `periods` switching periods after a run from `p_start` and a second run from the mean
/// pressure the first one ended with.
pub struct SteadyPoint {
    pub duty: f64,
    pub q_load_nominal: f64,
    pub p_a: f64,
    pub q_a: f64,
    pub eta: f64,
    pub eta_r: f64,
    pub drift: f64,
    pub p_min: f64,
}

const T_P: f64 = 0.01;

pub fn forward_point(class: &str, duty: f64, q_load: f64) -> SteadyPoint {
    let guess = P_T + 0.9 * duty * (P_S - P_T);
    let sets = |p: f64| vec![("duty", duty), ("Q_load", q_load), ("p_start", p)];
    let first = simulate_to(class, 0.3, &sets(guess), Method::Bdf, None);
    let p1 = mean_over(&first.r, "p_A", 0.29, 0.3);
    let run = simulate_to(class, 0.2, &sets(p1), Method::Bdf, None);
    let (t0, t1) = (0.2 - 10.0 * T_P, 0.2);
    let r = &run.r;
    let d = |name: &str| r.interpolate(name, t1) - r.interpolate(name, t0);
    let point = SteadyPoint {
        duty,
        q_load_nominal: q_load,
        p_a: mean_over(r, "p_A", t0, t1),
        q_a: d("V_A") / (t1 - t0),
        eta: d("W_A") / d("W_S"),
        eta_r: d("W_A") / d("W_R"),
        drift: mean_over(r, "p_A", t1 - 5.0 * T_P, t1) - mean_over(r, "p_A", t0, t0 + 5.0 * T_P),
        p_min: min_node_pressure(r),
    };
    println!(
        "{class} duty {duty} Q_load {:.2} l/min: p_A {:.2} bar, q_A {:.3} l/min, eta {:.4}, eta_R {:.4}, drift {:.3} bar, p_min {:.2} bar",
        q_load * 60000.0,
        point.p_a / 1e5,
        point.q_a * 60000.0,
        point.eta,
        point.eta_r,
        point.drift / 1e5,
        point.p_min / 1e5
    );
    point
}

pub fn recuperation_point(duty: f64, q_load: f64) -> (f64, f64, f64, f64) {
    let class = "HBC030.Experiments.SteadyStateRecuperation";
    let sets = |p: f64| vec![("duty", duty), ("Q_load", q_load), ("p_start", p)];
    let first = simulate_to(class, 0.3, &sets(50e5), Method::Bdf, None);
    let p1 = mean_over(&first.r, "p_A", 0.29, 0.3);
    let run = simulate_to(class, 0.2, &sets(p1), Method::Bdf, None);
    let (t0, t1) = (0.1, 0.2);
    let r = &run.r;
    let d = |name: &str| r.interpolate(name, t1) - r.interpolate(name, t0);
    let (p_a, q_a, eta) = (
        mean_over(r, "p_A", t0, t1),
        d("V_A") / (t1 - t0),
        d("W_S") / d("W_L"),
    );
    let p_min = min_node_pressure(r);
    println!(
        "recuperation duty {duty} Q_load {:.2} l/min: p_A {:.2} bar, q_A {:.3} l/min, eta {:.4}, p_min {:.2} bar",
        q_load * 60000.0,
        p_a / 1e5,
        q_a * 60000.0,
        eta,
        p_min / 1e5
    );
    (p_a, q_a, eta, p_min)
}

/// The lowest pressure of node A and node 0 over the run.
fn min_node_pressure(r: &super::results::Results) -> f64 {
    let (a, o) = (r.column("p_A"), r.column("p_0"));
    a.iter()
        .zip(&o)
        .map(|(a, o)| a.min(*o))
        .fold(f64::INFINITY, f64::min)
}

/// One experiment's row of the energy table.
pub fn experiment_row(class: &str) {
    let run = simulate(class, &[], Method::Bdf, None);
    let r = &run.r;
    let w = r.last("energy.W");
    let p_min = r
        .column("p_min_nodes")
        .iter()
        .cloned()
        .fold(f64::INFINITY, f64::min);
    let (t_min, _) =
        r.time()
            .iter()
            .zip(r.column("p_min_nodes"))
            .fold(
                (0.0, f64::INFINITY),
                |a, (t, p)| if p < a.1 { (*t, p) } else { a },
            );
    let period = 1.0 / 0.33;
    let (t0, t1) = if class.ends_with("SineTracking") {
        (period, 2.0 * period)
    } else {
        (0.0, run.stop)
    };
    let rev = reversals_above(r, t0, t1, 1e-3);
    let rms = (r
        .column("x")
        .iter()
        .zip(r.column("x_ref"))
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        / r.rows.len() as f64)
        .sqrt();
    println!(
        "| {class} | {:.2} | {w:.1} | {:.2} | {rev} | {:.2} | {p_min_b:.2} at {t_min:.3} s | {:.1} | {:.1} |",
        run.stop,
        w / run.stop,
        rms * 1e3,
        run.wall,
        run.wall / run.stop,
        p_min_b = p_min / 1e5
    );
}
