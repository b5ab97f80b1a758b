//! Operator records and overloaded operators (issue 11, spec 14): the Modelica Standard
//! Library's `Complex` (a top-level operator record, read from `MODELICAPATH`) in equations
//! and bindings, its values computed by hand; an RC circuit in the phasor domain against
//! its analytic current; a user's 2-vector with two constructors; and the refusals (no
//! matching operator, ambiguous constructors, extending an operator record) with their
//! rendered errors as snapshots.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim, msl_root};

fn path(file: &str) -> String {
    format!("tests/operator_records/{file}")
}

/// `hydrosim simulate` of `model`, with `MODELICAPATH` set to `root` when given.
fn run(file: &str, model: &str, root: Option<&std::path::Path>) -> binary::Run {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_hydrosim"));
    command
        .args([
            "simulate",
            &path(file),
            "--model",
            model,
            "--stop",
            "1",
            "--interval",
            "0.25",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"));
    if let Some(root) = root {
        command.env("MODELICAPATH", root);
    }
    let out = command.output().expect("hydrosim runs");
    binary::Run {
        ok: out.status.success(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn simulate(file: &str, model: &str, root: Option<&std::path::Path>) -> Results {
    let r = run(file, model, root);
    assert!(r.ok, "{file} {model} failed:\n{}", r.stderr);
    assert!(!r.stderr.contains("error["), "{}", r.stderr);
    Results::from_csv(&r.stdout)
}

/// Every row of `column` against `exact(t)`, relative to `1 + |exact|`.
fn follows(r: &Results, column: &str, exact: impl Fn(f64) -> f64, tolerance: f64) {
    for (t, x) in r.time().into_iter().zip(r.column(column)) {
        let want = exact(t);
        assert!(
            (x - want).abs() <= tolerance * (1.0 + want.abs()),
            "{column} at t = {t}: {x} is not {want}"
        );
    }
}

#[test]
fn complex_arithmetic_gives_the_hand_computed_values() {
    let Some(root) = msl_root() else { return };
    let r = simulate(
        "ComplexCircuits.mo",
        "ComplexCircuits.Arithmetic",
        Some(&root),
    );
    let exact = 1e-12;
    // (1+2j)(3-1j) = 3 - j + 6j - 2j^2 = 5 + 5j.
    follows(&r, "p.re", |_| 5.0, exact);
    follows(&r, "p.im", |_| 5.0, exact);
    // (1+2j)/(3-1j) = (1+2j)(3+1j)/10 = (1 + 7j)/10.
    follows(&r, "q.re", |_| 0.1, exact);
    follows(&r, "q.im", |_| 0.7, exact);
    follows(&r, "s.re", |_| 4.0, exact);
    follows(&r, "s.im", |_| 1.0, exact);
    follows(&r, "d.re", |_| -2.0, exact);
    follows(&r, "d.im", |_| 3.0, exact);
    follows(&r, "n.re", |_| -1.0, exact);
    follows(&r, "n.im", |_| -2.0, exact);
    follows(&r, "c.re", |_| 3.0, exact);
    follows(&r, "c.im", |_| 1.0, exact);
    follows(&r, "k.re", |t| 1.0 + t, exact);
    follows(&r, "k.im", |t| 2.0 * (1.0 + t), exact);
    follows(&r, "e.re", f64::cos, exact);
    follows(&r, "e.im", f64::sin, exact);
    follows(&r, "w.re", |_| 0.0, exact);
    follows(&r, "w.im", |_| 2.0, exact);
    follows(&r, "m", |_| 10f64.sqrt(), exact);
    follows(&r, "r", |t| t, exact);
    follows(&r, "ph", |_| 0.5, exact);
    follows(&r, "same", |_| 1.0, 0.0);
    follows(&r, "other", |_| 1.0, 0.0);
}

#[test]
fn an_rc_circuit_in_the_phasor_domain_draws_the_analytic_current() {
    let Some(root) = msl_root() else { return };
    let r = simulate(
        "ComplexCircuits.mo",
        "ComplexCircuits.RCPhasor",
        Some(&root),
    );
    let (resistance, capacitance, w, v) = (100.0, 1e-5, 2.0 * std::f64::consts::PI * 50.0, 10.0);
    let reactance: f64 = 1.0 / (w * capacitance);
    let magnitude = v / (resistance * resistance + reactance * reactance).sqrt();
    for x in r.column("Imag") {
        assert!(
            ((x - magnitude) / magnitude).abs() <= 1e-12,
            "|I| = {x}, V/sqrt(R^2 + 1/(wC)^2) = {magnitude}"
        );
    }
    // The current leads the voltage: I = V/Z with Z = R - j/(wC).
    let z2 = resistance * resistance + reactance * reactance;
    follows(&r, "I.re", |_| v * resistance / z2, 1e-12);
    follows(&r, "I.im", |_| v * reactance / z2, 1e-12);
}

#[test]
fn a_users_vector_record_chooses_among_its_constructors_and_operators() {
    let r = simulate("Vectors.mo", "Vectors.Use", None);
    follows(&r, "a.x", |_| 1.0, 0.0);
    follows(&r, "a.y", |_| 2.0, 0.0);
    // Vec2(3) has one argument: fromScalar, not fromXY.
    follows(&r, "b.x", |_| 3.0, 0.0);
    follows(&r, "b.y", |_| 3.0, 0.0);
    follows(&r, "c.x", |_| 4.0, 0.0);
    follows(&r, "c.y", |_| 5.0, 0.0);
    // a + 2: '+' takes two Vec2, so 2 becomes Vec2(2) through fromScalar (spec 14.5).
    follows(&r, "e.x", |_| 3.0, 0.0);
    follows(&r, "e.y", |_| 4.0, 0.0);
    follows(&r, "s.x", |_| 2.0, 0.0);
    follows(&r, "s.y", |_| 4.0, 0.0);
    follows(&r, "dot", |_| 9.0, 0.0);
    follows(&r, "t.x", |t| 4.0 * t, 1e-12);
    follows(&r, "t.y", |t| 5.0 * t, 1e-12);
    // The if-statement of the inlined function: |(t, 0)| clamped at 0.5; the row just
    // before the event at t = 0.5 is located to 1e-9 (its left limit is n = t).
    follows(&r, "n", |t| t.min(0.5), 1e-9);
}

/// The error codes of `hydrosim flatten` of `model` (it must fail), and its messages.
fn refusal(model: &str) -> (Vec<String>, String) {
    let run = hydrosim(&["flatten", &path("Vectors.mo"), "--model", model]);
    assert!(!run.ok, "{model} was accepted:\n{}", run.stdout);
    let codes = error_codes(&run.stderr);
    (codes, run.stderr)
}

#[test]
fn an_operator_without_a_matching_function_is_refused() {
    let (codes, text) = refusal("Vectors.NoMatch");
    assert_eq!(codes, ["E0475"], "{text}");
    insta::assert_snapshot!("no_matching_operator", text);
    let (codes, text) = refusal("Vectors.NoConstructor");
    assert_eq!(codes, ["E0475"], "{text}");
    insta::assert_snapshot!("no_matching_constructor", text);
}

#[test]
fn two_constructors_matching_one_call_are_refused() {
    let (codes, text) = refusal("Vectors.Ambiguous");
    assert_eq!(codes, ["E0476"], "{text}");
    insta::assert_snapshot!("ambiguous_constructors", text);
}

#[test]
fn a_record_extending_an_operator_record_is_refused() {
    let (codes, text) = refusal("Vectors.UsesExtended");
    assert_eq!(codes, ["E0477"], "{text}");
    insta::assert_snapshot!("extends_operator_record", text);
}
