//! The initialization solved block by block (issue 11): small models in
//! `tests/initialization/InitBlocks.mo` whose initial equations must be solved in order
//! (each failed as one Newton system from the start values), and the Modelica Standard
//! Library's filter examples with steady-state initial equations, simulated by the
//! `hydrosim` binary and compared with the values the equations and the physics give.
//! The library is found through `MODELICAPATH`; its tests skip with a message without it.

use std::path::Path;
use std::process::Command;

#[path = "common/binary.rs"]
mod binary;
use binary::msl_root;

#[path = "common/results.rs"]
mod results;
use results::Results;

fn run(args: &[&str], modelicapath: Option<&Path>) -> Results {
    let mut command = Command::new(env!("CARGO_BIN_EXE_hydrosim"));
    command.args(args).current_dir(env!("CARGO_MANIFEST_DIR"));
    if let Some(root) = modelicapath {
        command.env("MODELICAPATH", root);
    }
    let out = command.output().expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?} failed:\n{stderr}");
    assert!(!stderr.contains("error["), "{stderr}");
    Results::from_csv(&String::from_utf8_lossy(&out.stdout))
}

/// The results of `model` of `InitBlocks.mo` simulated from 0 to 1.
fn simulate(model: &str) -> Results {
    let file = "tests/initialization/InitBlocks.mo";
    let model = format!("InitBlocks.{model}");
    run(&["simulate", file, "--model", &model, "--stop", "1"], None)
}

fn close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{what} = {actual} is not within {tolerance} of {expected}"
    );
}

#[test]
fn a_reciprocal_is_computed_after_what_it_divides_by() {
    let r = simulate("Reciprocal");
    // p = 2 first, then q = 1/p = 0.5 (NaN when read at p's start 0); x = q t.
    close(r.column("p")[0], 2.0, 0.0, "p");
    close(r.column("q")[0], 0.5, 0.0, "q");
    for (t, x) in r.time().into_iter().zip(r.column("x")) {
        close(x, 0.5 * t, 1e-9, &format!("x({t})"));
    }
}

#[test]
fn a_steady_state_chain_is_solved_stage_by_stage() {
    let r = simulate("SteadyChain");
    // der = 0: x1 = 4, x2 = sqrt(x1) = 2, x3 = log(x2); log(0) at the start values.
    for (x1, (x2, x3)) in r
        .column("x1")
        .into_iter()
        .zip(r.column("x2").into_iter().zip(r.column("x3")))
    {
        close(x1, 4.0, 1e-9, "x1");
        close(x2, 2.0, 1e-9, "x2");
        close(x3, 2f64.ln(), 1e-9, "x3");
    }
}

#[test]
fn a_loop_of_two_unknowns_reads_the_scalar_block_before_it() {
    let r = simulate("Loop");
    // c = 3, a + b = 1/3, a - b = 1/9: a = 2/9, b = 1/9.
    close(r.column("c")[0], 3.0, 0.0, "c");
    close(r.column("a")[0], 2.0 / 9.0, 1e-12, "a");
    close(r.column("b")[0], 1.0 / 9.0, 1e-12, "b");
}

#[test]
fn an_initial_equation_sets_the_pre_value_of_what_a_when_initial_clause_computes() {
    let r = simulate("PreOfInitialClause");
    // At t = 0 the clause on initial() computes t_next = -1; u rises at 0.5, where
    // t_next = 0.5 + 2 and `rising` holds for the event instant only.
    let (time, t_next) = (r.time(), r.column("t_next"));
    close(t_next[0], -1.0, 0.0, "t_next(0)");
    for (t, v) in time.iter().zip(&t_next).filter(|(t, _)| **t > 0.5 + 1e-9) {
        close(*v, 2.5, 1e-9, &format!("t_next({t})"));
    }
    for (t, v) in time.iter().zip(r.column("falling")) {
        close(v, 0.0, 0.0, &format!("falling({t})"));
    }
}

#[test]
fn a_function_calls_another_through_its_own_imports() {
    let r = simulate("ImportedCallee");
    // imported(u) = asinh(u) + asinh(2 u), with asinh(u) = ln(u + sqrt(u^2 + 1)).
    let asinh = |u: f64| (u + (u * u + 1.0).sqrt()).ln();
    close(r.column("p")[0], asinh(1.0) + asinh(2.0), 1e-12, "p");
    for (t, y) in r.time().into_iter().zip(r.column("y")) {
        close(y, asinh(t) + asinh(2.0 * t), 1e-12, &format!("y({t})"));
    }
}

fn library(root: &Path, class: &str, vars: &str) -> Results {
    run(&["simulate", class, "--vars", vars], Some(root))
}

/// The step response of the normalized critical-damping low pass of `order` with cut-off
/// `f_cut` (poles all at -2 pi f_cut / alpha, alpha = sqrt(10^(3/(10 order)) - 1), so
/// that the gain at f_cut is exactly -3 dB as the library defines it), `tau` after the step.
fn critical_damping_step(order: i32, f_cut: f64, tau: f64) -> f64 {
    if tau <= 0.0 {
        return 0.0;
    }
    let alpha = (10f64.powf(0.3 / order as f64) - 1.0).sqrt();
    let pt = 2.0 * std::f64::consts::PI * f_cut / alpha * tau;
    let (mut term, mut sum) = (1.0, 1.0);
    for k in 1..order {
        term *= pt / k as f64;
        sum += term;
    }
    1.0 - (-pt).exp() * sum
}

#[test]
fn the_filter_examples_start_in_their_steady_state() {
    let Some(root) = msl_root() else { return };
    let names = ["CriticalDamping", "Bessel", "Butterworth", "ChebyshevI"];
    let vars: Vec<String> = names.iter().map(|n| format!("{n}.y")).collect();
    let r = library(&root, "Modelica.Blocks.Examples.Filter", &vars.join(","));
    // Low passes of gain 1 in steady state: y = u = the step's offset 0.1 until 0.1 s.
    for name in &vars {
        close(r.column(name)[0], 0.1, 1e-9, &format!("{name}(0)"));
    }
    // Order 3, f_cut = 2 Hz: the critical-damping step response, 1 from t = 0.1.
    let (time, y) = (r.time(), r.column("CriticalDamping.y"));
    for (t, y) in time.into_iter().zip(y) {
        let exact = 0.1 + critical_damping_step(3, 2.0, t - 0.1);
        close(y, exact, 2e-5, &format!("CriticalDamping.y({t})"));
    }
    let r = library(
        &root,
        "Modelica.Blocks.Examples.FilterWithDifferentiation",
        "Bessel.y,der1.y,der2.y,der3.y",
    );
    close(r.column("Bessel.y")[0], 0.1, 1e-9, "Bessel.y(0)");
    for name in ["der1.y", "der2.y", "der3.y"] {
        close(r.column(name)[0], 0.0, 1e-9, &format!("{name}(0)"));
    }
}

#[test]
fn the_filters_parameterized_by_rise_time_follow_the_critical_damping_step() {
    let Some(root) = msl_root() else { return };
    let vars = "filter_fac3.y,filter_fac4.y,filter_fac5.y";
    let r = library(&root, "Modelica.Blocks.Examples.FilterWithRiseTime", vars);
    // Order 2, f_cut = fac/(2 pi riseTime), riseTime = 2 s; the unit step at t = 1 s.
    for fac in [3.0, 4.0, 5.0] {
        let name = format!("filter_fac{fac}.y");
        let f_cut = fac / (2.0 * std::f64::consts::PI * 2.0);
        for (t, y) in r.time().into_iter().zip(r.column(&name)) {
            let exact = critical_damping_step(2, f_cut, t - 1.0);
            close(y, exact, 2e-5, &format!("{name}({t})"));
        }
    }
}
