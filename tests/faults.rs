//! Numerical faults are reported, never crashed on, and keep the results computed so far:
//! `sqrt` of a negative argument names the call and the component, an infinite value names
//! the equation and the values it read, and an accumulator driven below its pre-charge runs
//! through (with its volume balance checked against the integral of its capacity).

use hydrosim::driver::{LibraryOptions, Report, RunFailure, SimulateOptions};

/// Simulates `file`; returns the failure (if any), the CSV text and the rendered report.
fn run(file: &str) -> (Option<RunFailure>, String, String) {
    let mut report = Report::new();
    let flat = report.flatten(file, None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let mut csv = Vec::new();
    let outcome = report
        .simulate(flat, &SimulateOptions::default(), &mut csv)
        .unwrap_or_else(|| panic!("{}", report.render()));
    let csv = String::from_utf8(csv).expect("utf-8");
    (outcome.failure, csv, report.render())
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
    // The rows up to the closing are kept: p(t) = 1e5 exp(-k t) before it.
    let (time, p) = (column(&csv, "time"), column(&csv, "p"));
    let last = time.len() - 1;
    assert!(time[last] >= 0.49, "{csv}");
    let exact = 1e5 * (-1e-6 * time[last]).exp();
    assert!((p[last] - exact).abs() < 1e-6 * exact);
}

/// The model's capacity C(p) (tests/faults/AccumulatorDrain.mo).
fn capacity(p: f64) -> f64 {
    let (e, v_a, v_h, p0, kappa) = (1.4e9, 0.04e-3, 10e-6, 40e5, 1.4);
    if p > p0 {
        let v_g = v_a * (p0 / p).powf(1.0 / kappa);
        v_g / (kappa * p) + (v_a - v_g + v_h) / e
    } else {
        v_h / e
    }
}

/// The integral of C(p) dp from `a` to `b` by Simpson's rule on each side of p_0G.
fn stored_volume(a: f64, b: f64) -> f64 {
    let simpson = |lo: f64, hi: f64| {
        let n = 20_000;
        let h = (hi - lo) / n as f64;
        let sum: f64 = (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * capacity(lo + i as f64 * h)
            })
            .sum();
        sum * h / 3.0
    };
    simpson(a, 40e5) + simpson(40e5, b)
}

#[test]
fn an_accumulator_drained_below_its_pre_charge_runs_through_and_keeps_its_volume_balance() {
    let (failure, csv, rendered) = run("tests/faults/AccumulatorDrain.mo");
    assert!(failure.is_none(), "{rendered}");
    let (p, v_g, v_out) = (
        column(&csv, "p"),
        column(&csv, "V_G"),
        column(&csv, "V_out"),
    );
    let end = p.len() - 1;
    // Drained to the tank, never below it, every value finite.
    assert!((p[end] - 1e5).abs() < 1.0, "p ends at {}", p[end]);
    assert!(p.iter().all(|x| x.is_finite() && *x > 1e5 - 1.0));
    assert_eq!(
        v_g[end], 0.04e-3,
        "below the pre-charge the gas fills the accumulator"
    );
    // Everything that left is what the capacity stored between the two pressures: the gas
    // expansion V_A (1 - (p_0G/p)^(1/kappa)) plus the oil's compression.
    let expected = stored_volume(p[end], 63.4e5);
    let gas_only = 0.04e-3 * (1.0 - (40.0_f64 / 63.4).powf(1.0 / 1.4));
    assert!(expected > gas_only && expected < 1.01 * gas_only);
    let error = (v_out[end] - expected).abs() / expected;
    assert!(
        error < 1e-4,
        "drained {} vs {expected}: {error:e}",
        v_out[end]
    );
}
