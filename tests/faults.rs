//! Numerical faults are reported, never crashed on, and keep the results computed so far:
//! `sqrt` of a negative argument names the call and the component, an infinite value names
//! the equation and the values it read, and an accumulator driven below its pre-charge runs
//! through (with its volume balance checked against the closed-form integral of its capacity).

use hydrosim::diagnostics::{Report, run_failure_text};
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;

/// A run's failure: its time and its words.
struct Failure {
    t: f64,
    code: &'static str,
    message: String,
    notes: Vec<String>,
}

const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

/// Simulates `file`; returns the failure (if any), the CSV text and the rendered report.
fn run(file: &str) -> (Option<Failure>, String, String) {
    run_with(file, &SimulateOptions::default())
}

fn run_with(file: &str, options: &SimulateOptions) -> (Option<Failure>, String, String) {
    let mut report = Report::new();
    let flat = report.flatten(file, None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let mut csv = Vec::new();
    let outcome = report
        .simulate(flat, options, &mut csv)
        .unwrap_or_else(|| panic!("{}", report.render()));
    let csv = String::from_utf8(csv).expect("utf-8");
    let failure = outcome.failure.map(|f| {
        let text = run_failure_text(&f);
        Failure {
            t: f.t,
            code: text.code,
            message: text.message,
            notes: text.notes,
        }
    });
    (failure, csv, report.render())
}

fn column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let i = header.iter().position(|h| *h == name).expect("column");
    lines
        .map(|l| l.split(',').nth(i).unwrap().parse().unwrap())
        .collect()
}

#[test]
fn sqrt_of_a_negative_pressure_drop_names_the_call_and_the_component() {
    let (failure, csv, rendered) = run("tests/faults/DrainThroughOrifice.mo");
    let failure = failure.expect("the one-way orifice law must fail when p reaches p_T");
    assert_eq!(failure.code, "E0532", "{rendered}");
    assert!(failure.message.contains("`sqrt`"), "{rendered}");
    assert!(
        failure.message.contains("component `orifice`"),
        "{rendered}"
    );
    assert!(
        rendered.contains("DrainThroughOrifice.mo:11:"),
        "{rendered}"
    );
    // p falls as a parabola to p_T: p(t) = p_T + (sqrt(p0 - p_T) - a t)^2 with
    // a = k beta / (2 V); it reaches p_T at t* = sqrt(p0 - p_T) / a, where the one-way law
    // has no derivative, and the first step past it takes the root of a negative number.
    let a = 1e-7 * 1.5e9 / (2.0 * 1e-3);
    let t_star = (1e5_f64).sqrt() / a;
    assert!(
        failure.t > t_star * (1.0 - 1e-6),
        "failed at {} < {t_star}",
        failure.t
    );
    assert!(
        failure.t < 1.01 * t_star,
        "failed at {}, long after {t_star}",
        failure.t
    );
    let (time, p) = (column(&csv, "time"), column(&csv, "p"));
    assert!(time.len() >= 20, "rows kept: {csv}");
    for (t, p) in time.iter().zip(&p) {
        let exact = 2e5 + ((1e5_f64).sqrt() - a * t).powi(2);
        assert!((p - exact).abs() < 1e-6 * exact, "p({t}) = {p} vs {exact}");
    }
}

#[test]
fn an_infinite_flow_names_the_equation_the_variable_and_what_it_read() {
    let (failure, csv, rendered) = run("tests/faults/ClosingValve.mo");
    let failure = failure.expect("the division by a closed opening must fail");
    assert_eq!(failure.code, "E0531", "{rendered}");
    assert!((failure.t - 0.5).abs() < 1e-9, "{rendered}");
    assert!(failure.message.contains("`q` = inf"), "{rendered}");
    assert!(rendered.contains("ClosingValve.mo:11:"), "{rendered}");
    assert!(
        failure.notes.iter().any(|n| n.contains("opening = 0")),
        "{rendered}"
    );
    // The rows up to the closing are kept: p(t) = 1e5 exp(-k t) before it, with k = 2 1/s
    // (a decay to 1/e by the closing, so that a p that does not move is far outside the
    // tolerance: 1e-5 of p0 is 1 Pa of the 63 kPa drop).
    let (time, p) = (column(&csv, "time"), column(&csv, "p"));
    let last = time.len() - 1;
    assert!(time[last] >= 0.49, "{csv}");
    for (t, p) in time.iter().zip(&p) {
        let exact = 1e5 * (-2.0 * t).exp();
        assert!((p - exact).abs() < 1e-5 * 1e5, "p({t}) = {p} vs {exact}");
    }
}

/// The volume the node stores between the tank pressure and `p`, the integral of the
/// model's capacity C(p) (tests/faults/AccumulatorDrain.mo) in closed form: above the
/// pre-charge C = V_G/(kappa p) + (V_A - V_G + V_h)/E with V_G = V_A (p_0G/p)^(1/kappa), so
/// that dV_G/dp = -V_G/(kappa p) and the integral of V_G dp is V_G p/(1 - 1/kappa); below it
/// C = V_h/E.
fn stored(p: f64) -> f64 {
    let (e, v_a, v_h, p0, kappa) = (1.4e9, 0.04e-3, 10e-6, 40e5, 1.4f64);
    let below = |p: f64| v_h * p / e;
    if p <= p0 {
        return below(p);
    }
    let v_g = |p: f64| v_a * (p0 / p).powf(1.0 / kappa);
    let above = |p: f64| -v_g(p) + ((v_a + v_h) * p - v_g(p) * p / (1.0 - 1.0 / kappa)) / e;
    below(p0) + above(p) - above(p0)
}

#[test]
fn an_accumulator_drained_below_its_pre_charge_runs_through_and_keeps_its_volume_balance() {
    let (failure, csv, rendered) = run("tests/faults/AccumulatorDrain.mo");
    assert!(failure.is_none(), "{rendered}");
    let (time, p, v_g, v_out) = (
        column(&csv, "time"),
        column(&csv, "p"),
        column(&csv, "V_G"),
        column(&csv, "V_out"),
    );
    let end = p.len() - 1;
    assert_eq!(time[end], 0.2, "the run reaches its stop time");
    // Drained to the tank, never below it, every value finite.
    assert!((p[end] - 1e5).abs() < 1.0, "p ends at {}", p[end]);
    assert!(p.iter().all(|x| x.is_finite() && *x > 1e5 - 1.0));
    assert_eq!(
        v_g[end], 0.04e-3,
        "below the pre-charge the gas fills the accumulator"
    );
    // Everything that left is what the capacity stored between the start pressure and p,
    // at every row (through the pre-charge, where C jumps).
    let (p_start, total) = (63.4e5, stored(63.4e5) - stored(p[end]));
    for i in 0..=end {
        let expected = stored(p_start) - stored(p[i]);
        assert!(
            (v_out[i] - expected).abs() < 1e-4 * total,
            "t = {}: drained {} vs {expected}",
            time[i],
            v_out[i]
        );
    }
    // Most of it is the gas expansion V_A (1 - (p_0G/p)^(1/kappa)); the oil's compression
    // adds under 1 %.
    let gas_only = 0.04e-3 * (1.0 - (40.0_f64 / 63.4).powf(1.0 / 1.4));
    assert!(
        v_out[end] > gas_only && v_out[end] < 1.01 * gas_only,
        "drained {} vs the gas expansion {gas_only}",
        v_out[end]
    );
}

#[test]
fn a_run_that_leaves_the_max_of_a_variable_stops_at_the_first_row_outside() {
    // x = e^t with max = 10 and a slack of 1e-3 * 10: the first row past t = ln(10.01).
    let leaves = 10.01_f64.ln();
    for method in METHODS {
        let options = SimulateOptions {
            method,
            stop: Some(5.0),
            interval: Some(0.01),
            ..SimulateOptions::default()
        };
        let (failure, csv, rendered) = run_with("tests/faults/Runaway.mo", &options);
        let failure = failure.unwrap_or_else(|| panic!("{method:?}: the growth must stop: {csv}"));
        assert_eq!(failure.code, "E0541", "{method:?}: {rendered}");
        assert!(failure.message.contains("`x` = "), "{rendered}");
        assert!(failure.message.contains("max = 10"), "{rendered}");
        assert!(rendered.contains("Runaway.mo:2:"), "{rendered}");
        assert!(
            failure.t > leaves && failure.t < leaves + 0.01 + 1e-9,
            "{method:?}: stopped at {} (leaves at {leaves})",
            failure.t
        );
        let (time, x) = (column(&csv, "time"), column(&csv, "x"));
        let last = time.len() - 1;
        assert_eq!(
            time[last], failure.t,
            "{method:?}: the row outside is the last"
        );
        assert!(x[last] > 10.01, "{method:?}: {}", x[last]);
        assert!(x[..last].iter().all(|v| *v <= 10.01), "{method:?}");
        assert!(
            (x[last] - failure.t.exp()).abs() < 1e-4 * x[last],
            "{method:?}: x({}) = {}",
            failure.t,
            x[last]
        );
    }
}

#[test]
fn a_decay_onto_its_min_runs_through() {
    for method in METHODS {
        let options = SimulateOptions {
            method,
            ..SimulateOptions::default()
        };
        let (failure, csv, rendered) = run_with("tests/faults/DecayToBound.mo", &options);
        assert!(failure.is_none(), "{method:?}: {rendered}");
        let (time, x) = (column(&csv, "time"), column(&csv, "x"));
        assert_eq!(*time.last().unwrap(), 1.0, "{method:?}");
        // e^-50 = 2e-22: within the absolute tolerance of 0, never below -1e-3.
        assert!(x.last().unwrap().abs() < 1e-5, "{method:?}: {:?}", x.last());
        assert!(x.iter().all(|v| *v > -1e-3), "{method:?}");
    }
}
