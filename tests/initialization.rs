//! The initialization and the first evaluations of a run (issue 11): small models in
//! `tests/initialization/`, each one that failed (or gave a wrong value) before its cause
//! was fixed, simulated by the `hydrosim` binary and compared with values by hand.

use std::process::Command;

#[path = "common/results.rs"]
mod results;
use results::Results;

/// The results of `model` of `file` simulated to its stop time (exit 0, no error).
fn simulate(file: &str, model: &str) -> Results {
    let out = Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args(["simulate", &format!("tests/initialization/{file}")])
        .args(["--model", model])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{file} {model} failed:\n{stderr}");
    assert!(!stderr.contains("error["), "{stderr}");
    Results::from_csv(&String::from_utf8_lossy(&out.stdout))
}

fn close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{what} = {actual} is not within {tolerance} of {expected}"
    );
}

#[test]
fn an_initial_equation_reads_what_a_when_initial_clause_assigns() {
    let r = simulate("WhenInitial.mo", "WhenInitial.ReadByInitialEquation");
    // a = 5 at the initialization (spec 8.6), so x(0) = 2 a = 10 (not 2 a.start = 2),
    // then x = 10 exp(-t).
    close(r.column("a")[0], 5.0, 0.0, "a(0)");
    for (t, x) in r.time().into_iter().zip(r.column("x")) {
        close(x, 10.0 * (-t).exp(), 1e-4 * 10.0, &format!("x({t})"));
    }
}

#[test]
fn a_when_initial_clause_reads_the_initial_solution_and_is_read_back() {
    let r = simulate("WhenInitial.mo", "WhenInitial.ReadsInitialSolution");
    // x(0) = x0 = 3, a = 4 x(0) = 12, y(0) = a + 1 = 13 and stays.
    close(r.column("x")[0], 3.0, 1e-12, "x(0)");
    close(r.column("a")[0], 12.0, 1e-12, "a(0)");
    for y in r.column("y") {
        close(y, 13.0, 1e-9, "y");
    }
}

#[test]
fn pre_in_a_when_initial_clause_counts_once() {
    let r = simulate("WhenInitial.mo", "WhenInitial.CountsOnce");
    // n = pre(n) + 1 with pre(n) = n.start = 10 at the initialization: n = 11, and the
    // initial event does not count again; x(0) = n = 11.
    for (n, x) in r.column("n").into_iter().zip(r.column("x")) {
        close(n, 11.0, 0.0, "n");
        close(x, 11.0, 1e-12, "x");
    }
}

#[test]
fn a_function_called_only_from_another_function_runs_at_run_time() {
    let r = simulate("TransitiveCalls.mo", "TransitiveCalls.Decay");
    // k = exlin(ln 2, 40) = 2 through exlinPlain; x = exp(-2 t).
    for (t, x) in r.time().into_iter().zip(r.column("x")) {
        close(x, (-2.0 * t).exp(), 1e-5, &format!("x({t})"));
    }
}

#[test]
fn a_loop_with_a_product_is_not_torn_by_dividing_by_a_loop_unknown() {
    let r = simulate("TornProduct.mo", "TornProduct");
    // v = E + a v^2 with a = Rg/(R Vs) = 1e-3, E = 10: the root near E.
    let a: f64 = 1e-3;
    let v = (1.0 - (1.0 - 4.0 * a * 10.0).sqrt()) / (2.0 * a);
    let i = v / 10.0;
    for (t, (vt, q)) in r
        .time()
        .into_iter()
        .zip(r.column("v").into_iter().zip(r.column("q")))
    {
        close(vt, v, 1e-9 * v, &format!("v({t})"));
        close(q, i * t, 1e-6 * i.max(i * t), &format!("q({t})"));
    }
}

#[test]
fn an_initial_equation_determines_the_pre_value_of_a_computed_boolean() {
    let r = simulate("PreInitial.mo", "PreInitial");
    // pre(y) = true, and u = 0.5 - t stays inside the band (-1, 1): y holds true, so
    // x = t. With pre(y) at y's start (false) y would stay false and x = 0.
    for (t, (y, x)) in r
        .time()
        .into_iter()
        .zip(r.column("y").into_iter().zip(r.column("x")))
    {
        close(y, 1.0, 0.0, &format!("y({t})"));
        close(x, t, 1e-9, &format!("x({t})"));
    }
}

#[test]
fn a_redeclared_source_keeps_the_start_time_its_original_declaration_passes_on() {
    let r = simulate("RedeclaredSource.mo", "RedeclaredSource.Test");
    // s.startTime = 0.5 reaches s.signalSource through `final startTime = startTime` of
    // the replaced declaration: y = 0 before 0.5 s, 1 after (it was 1 from t = 0).
    let rows = r.time().into_iter().zip(r.column("s.signalSource.y"));
    // At the event itself (t = 0.5) both limits are written.
    for (t, y) in rows.filter(|(t, _)| *t != 0.5) {
        close(y, if t < 0.5 { 0.0 } else { 1.0 }, 0.0, &format!("y({t})"));
    }
}

#[test]
fn a_schmitt_trigger_switches_where_its_branch_ends_and_its_currents_balance() {
    let r = simulate("SchmittTrigger.mo", "SchmittTrigger");
    // The output is -15 V until the rising input passes +1 V (t = 0.6 s), +15 V until the
    // falling input passes -1 V (t = 1.6 s), then -15 V; the node's currents balance at
    // every row (a Newton that stalled at the kink of the limiter left 2 mA against 1 mA).
    let rows = r.time().into_iter().zip(r.column("vOut"));
    for (t, v) in rows.filter(|(t, _)| (t - 0.6).abs() > 1e-9 && (t - 1.6).abs() > 1e-9) {
        let want = if t > 0.6 && t < 1.6 { 15.0 } else { -15.0 };
        close(v, want, 1e-9, &format!("vOut({t})"));
    }
    for (i1, i2) in r.column("i1").into_iter().zip(r.column("i2")) {
        close(i1, i2, 1e-12, "i1 - i2");
    }
}

#[test]
fn an_initial_equation_determines_the_pre_value_of_a_when_assigned_integer() {
    let r = simulate("PreOfWhenAssigned.mo", "PreOfWhenAssigned");
    // pre(y) = 7 and y = pre(y) at the initialization; the samples at 0.25 and 0.75 add 2.
    // Before, the initialization refused `pre(y) = y_start` (E0510: it read no unknown).
    let samples = [0.25, 0.75];
    for (t, y) in r.time().into_iter().zip(r.column("y")) {
        // At an event row the value is its left or its right limit.
        let left = 7.0 + 2.0 * samples.iter().filter(|s| **s < t).count() as f64;
        let right = 7.0 + 2.0 * samples.iter().filter(|s| **s <= t).count() as f64;
        assert!(
            y == left || y == right,
            "y({t}) = {y}, expected {left} or {right}"
        );
    }
    assert_eq!(r.column("y")[0], 7.0);
    assert_eq!(r.last("y"), 11.0);
}
