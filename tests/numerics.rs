//! The numerics of initialization and of the torn blocks (issue 11): small models in
//! `tests/numerics/`, each standing for an example of the Modelica Standard Library that
//! failed, simulated by the `hydrosim` binary and checked against its defining equations
//! or a value by hand. The library's own examples (when `MODELICAPATH` holds it) are run
//! too and skip with a message otherwise.

#[path = "common/binary.rs"]
mod binary;
#[path = "common/results.rs"]
mod results;
use binary::{Run, error_codes, hydrosim};
use results::Results;

fn run(file: &str, model: &str) -> Run {
    hydrosim(&[
        "simulate",
        &format!("tests/numerics/{file}"),
        "--model",
        model,
    ])
}

/// The results of a run that must reach its stop time without an error.
fn simulate(file: &str, model: &str) -> Results {
    let r = run(file, model);
    assert!(r.ok, "{model} failed:\n{}", r.stderr);
    assert!(!r.stderr.contains("error["), "{}", r.stderr);
    Results::from_csv(&r.stdout)
}

fn codes(stderr: &str) -> Vec<String> {
    error_codes(stderr)
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

#[test]
fn an_initialization_of_rates_next_to_ratios_converges_to_its_defining_equations() {
    // The double exponential impulse of the library's DemonstrateLightning: Newton on the
    // unscaled residuals stalled at 0.34 (the peak-time equation, 1e5 1/s, steered the line
    // search alone). Each of the five initial equations must hold at the solution.
    let r = simulate("Lightning.mo", "Lightning.DoubleExp");
    let [eta, t, t10, tau1, tau2] = ["eta", "T", "T10", "tau1", "tau2"].map(|n| r.column(n)[0]);
    let (t1, t2) = (10e-6, 350e-6);
    let g = |x: f64| (-x / tau1).exp() - (-x / tau2).exp();
    let rate = |x: f64, tau: f64| (-x / tau).exp() / tau;
    assert!(
        relative(rate(t, tau1), rate(t, tau2)) < 1e-9,
        "peak at T = {t}"
    );
    assert!(relative(eta, g(t)) < 1e-9, "eta = {eta}");
    assert!(relative(0.1 * eta, g(t10)) < 1e-9, "10 % at T10 = {t10}");
    assert!(
        relative(0.9 * eta, g(t10 + 0.8 * t1)) < 1e-9,
        "90 % after 0.8 T1"
    );
    assert!(
        relative(0.5 * eta, g(t10 - 0.1 * t1 + t2)) < 1e-9,
        "50 % at T2"
    );
    // The normalised impulse is 1 at its peak and below it on either side.
    let y = |x: f64| g(x) / eta;
    assert!((y(t) - 1.0).abs() < 1e-12 && y(0.9 * t) < 1.0 && y(1.1 * t) < 1.0);
}

#[test]
fn a_computed_variable_leaving_the_domain_of_log_stops_the_run_naming_it() {
    // b = log(1 - 2 time) is -inf at t = 0.5: the run stops there with the equation and
    // the variable, the rows before it kept (it ran on, writing NaN rows, and exited 0).
    let r = run("Lightning.mo", "Lightning.NanOutput");
    assert!(!r.ok, "{}", r.stderr);
    assert_eq!(codes(&r.stderr), ["E0532"], "{}", r.stderr);
    assert!(r.stderr.contains("failed at t = 0.5:"), "{}", r.stderr);
    assert!(r.stderr.contains("`b` = -inf"), "{}", r.stderr);
    assert!(r.stderr.contains("b = log(1 - 2*time)"), "{}", r.stderr);
    let kept = Results::from_csv(&r.stdout);
    let time = kept.time();
    assert_eq!(time.len(), 50, "rows at 0, 0.01, ..., 0.49");
    assert!(kept.column("b").iter().all(|b| b.is_finite()));
    for (t, b) in time.iter().zip(kept.column("b")) {
        assert!((b - (1.0 - 2.0 * t).ln()).abs() < 1e-12, "b({t}) = {b}");
    }
}

#[test]
fn an_infinite_result_without_a_domain_violation_stops_the_run_naming_it() {
    // 1/0 from t = 0.25 on: not finite, no elementary function outside its domain.
    let r = run("Lightning.mo", "Lightning.InfOutput");
    assert!(!r.ok, "{}", r.stderr);
    assert_eq!(codes(&r.stderr), ["E0531"], "{}", r.stderr);
    assert!(r.stderr.contains("failed at t = 0.25:"), "{}", r.stderr);
    assert!(r.stderr.contains("`b` = inf is not finite"), "{}", r.stderr);
    assert_eq!(Results::from_csv(&r.stdout).time().len(), 25);
}

#[test]
fn a_diode_behind_a_resistor_follows_its_implicit_operating_point() {
    let r = simulate("Transistor.mo", "Transistor.DiodeResistor");
    let (res, is, vt) = (100.0, 1e-14, 0.025);
    for ((t, i), v) in r.time().into_iter().zip(r.column("i")).zip(r.column("v")) {
        // By bisection on the diode voltage: 10 t = R Is (exp(v/Vt) - 1) + v.
        let f = |v: f64| res * is * ((v / vt).exp() - 1.0) + v - 10.0 * t;
        let (mut lo, mut hi) = (-1.0, 10.0 * t + 1.0);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if f(m) > 0.0 { hi = m } else { lo = m }
        }
        assert!((v - lo).abs() < 1e-9, "v({t}) = {v}, expected {lo}");
        assert!(
            (i - (10.0 * t - lo) / res).abs() < 1e-9 * (1.0 + i.abs()),
            "i({t})"
        );
    }
}

#[test]
fn redundant_consistent_initial_equations_are_accepted_with_a_warning() {
    // Two connected lines each set the current between them to zero at the start: one
    // condition too many, but the same one (spec 8.6).
    let r = run("Redundant.mo", "Redundant.Consistent");
    assert!(r.ok, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("warning: the initialization has 3 equations for 2 unknowns"),
        "{}",
        r.stderr
    );
    assert!(
        r.stderr.contains("`0 = i2`") || r.stderr.contains("`0 = i1`"),
        "{}",
        r.stderr
    );
    let kept = Results::from_csv(&r.stdout);
    for (t, i1) in kept.time().into_iter().zip(kept.column("i1")) {
        // L di/dt = V - R i from i(0) = 0 with L = 1, R = 2, V = 1 through both branches.
        let exact = 0.5 * (1.0 - (-2.0 * t).exp());
        assert!(
            (i1 - exact).abs() < 1e-4,
            "i1({t}) = {i1}, expected {exact}"
        );
    }
}

#[test]
fn redundant_initial_equations_that_contradict_are_refused_naming_them() {
    let r = run("Redundant.mo", "Redundant.Inconsistent");
    assert!(!r.ok);
    assert_eq!(codes(&r.stderr), ["E0552"], "{}", r.stderr);
    assert!(r.stderr.contains("misses by"), "{}", r.stderr);
    assert!(
        r.stderr.contains("i2 - 1") || r.stderr.contains("i1 - 1"),
        "{}",
        r.stderr
    );
    assert!(
        !r.stderr.contains("warning: the initialization"),
        "{}",
        r.stderr
    );
}

/// The library's `class` run to its stop time (exit 0, no error): the stop time reached.
fn library_example_runs(class: &str, vars: &str) -> Option<Results> {
    Some(Results::from_csv(&binary::msl_simulate_csv(class, vars)?))
}

#[test]
fn the_library_difference_amplifier_runs_through_its_picofarad_loop() {
    // Its loop of junction-voltage derivatives (capacitances 1e-12 F next to currents) has
    // a rounding floor above 1e-11 of the unknowns: Newton stalled there at t = 6.6e-13.
    let class = "Modelica.Electrical.Analog.Examples.DifferenceAmplifier";
    let Some(r) = library_example_runs(class, "Transistor1.Tr.B.i,I1.p.i") else {
        return;
    };
    assert!((r.last("time") - 1e-8).abs() < 1e-20);
    // The emitters' current source ramps to 0.16 A in 1 ns and holds it.
    for (t, i) in r.time().into_iter().zip(r.column("I1.p.i")) {
        let ramp = 0.16 * (t / 1e-9).min(1.0);
        assert!((i.abs() - ramp).abs() <= 1e-9, "I1.p.i({t}) = {i}");
    }
    assert!(r.column("Transistor1.Tr.B.i").iter().all(|i| i.is_finite()));
}

#[test]
fn the_library_segmented_line_runs_through_its_loop_of_inductor_derivatives() {
    // Newton stalled at t = 4.1e-3 on a linear loop of inductor derivatives: its full
    // step could not lower a residual of 1.2e-7, its rounding floor (a minute-long run).
    let class = "Modelica.Electrical.Analog.Examples.Lines.LightningSegmentedTransmissionLine";
    let Some(r) = library_example_runs(class, "line1.p2.v") else {
        return;
    };
    assert!((r.last("time") - 0.025).abs() < 1e-12);
    assert!(r.column("line1.p2.v").iter().all(|v| v.is_finite()));
}
