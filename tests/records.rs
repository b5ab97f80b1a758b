//! Record values (issue 11, spec 12.6) and the external table objects of the Modelica
//! Standard Library (spec 12.9.7): small models in `tests/records/`, each valid one's values
//! computed by hand, each invalid twin refused with its code. Runs the `hydrosim` binary as
//! a user would and reads its CSV or its error codes.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

fn path(file: &str) -> String {
    format!("tests/records/{file}")
}

/// The results of `model` of `file` simulated to its stop time (exit 0, no error).
fn simulate(file: &str, model: &str) -> Results {
    let run = hydrosim(&["simulate", &path(file), "--model", model]);
    assert!(run.ok, "{file} {model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// The error codes `hydrosim flatten` reports for `model` of `file` (it must fail), and
/// its messages.
fn refusal(file: &str, model: &str) -> (Vec<String>, String) {
    let run = hydrosim(&["flatten", &path(file), "--model", model]);
    assert!(!run.ok, "{file} {model} was accepted:\n{}", run.stdout);
    let codes = error_codes(&run.stderr);
    (codes, run.stderr)
}

fn close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{what}: {actual} is not within {tolerance} of {expected}"
    );
}

/// Every row of `r`: `column(t)` against `exact(t)`.
fn follows(r: &Results, column: &str, exact: impl Fn(f64) -> f64, tolerance: f64) {
    for (t, x) in r.time().into_iter().zip(r.column(column)) {
        close(x, exact(t), tolerance, &format!("{column} at t = {t}"));
    }
}

#[test]
fn a_function_returning_a_record_binds_each_field() {
    let r = simulate("Values.mo", "Values.CallBinding");
    follows(&r, "r.a", |t| t, 1e-9);
    follows(&r, "r.b", |t| 2.0 * t, 1e-9);
    follows(&r, "o.r.a", |t| t + 1.0, 1e-9);
    follows(&r, "o.r.b", |t| t + 2.0, 1e-9);
    follows(&r, "o.c", |t| 3.0 * (t + 1.0), 1e-9);
}

#[test]
fn an_equation_between_a_record_and_a_call_is_one_equation_per_field() {
    let r = simulate("Values.mo", "Values.CallEquation");
    follows(&r, "r.a", |t| 2.0 * t, 1e-9);
    follows(&r, "r.b", |t| 4.0 * t, 1e-9);
    follows(&r, "o.r.a", |t| t, 1e-9);
    follows(&r, "o.r.b", |t| t + 1.0, 1e-9);
    follows(&r, "o.c", |t| 3.0 * t, 1e-9);
}

#[test]
fn if_expressions_of_records_choose_every_field() {
    let r = simulate("Values.mo", "Values.IfRecords");
    follows(&r, "r.a", |_| 3.0, 0.0);
    follows(&r, "r.b", |_| 30.0, 0.0);
    // The switch at t = 0.5 is an event: its time has a row before and one after.
    let rows: Vec<usize> = (0..r.time().len())
        .filter(|&k| r.time()[k] != 0.5)
        .collect();
    assert!(rows.len() >= 4, "{} rows", rows.len());
    let (sa, sb, tb) = (r.column("s.a"), r.column("s.b"), r.column("t.b"));
    let (da, db) = (r.column("d.a"), r.column("d.b"));
    for k in rows {
        let t = r.time()[k];
        let before = t < 0.5;
        assert_eq!(
            (sa[k], sb[k]),
            if before { (1.0, 10.0) } else { (3.0, 30.0) },
            "s at {t}"
        );
        close(
            tb[k],
            if before { 50.0 } else { 2.0 * t },
            1e-9,
            &format!("t.b at {t}"),
        );
        // `D(1)` takes the default `b = 2`; `D(b = 4, a = 3)` names both.
        assert_eq!(
            (da[k], db[k]),
            if before { (1.0, 2.0) } else { (3.0, 4.0) },
            "d at {t}"
        );
    }
}

#[test]
fn a_parameter_record_from_a_function_is_known_when_compiling() {
    // p = make(3) = R(3, 6): n = 6 elements, each p.a = 3.
    let r = simulate("Values.mo", "Values.ParameterRecord");
    let header: Vec<String> = (1..=6).map(|k| format!("x[{k}]")).collect();
    for name in &header {
        assert_eq!(r.last(name), 3.0, "{name}");
    }
    let run = hydrosim(&[
        "flatten",
        &path("Values.mo"),
        "--model",
        "Values.ParameterRecord",
    ]);
    assert!(run.ok, "{}", run.stderr);
    assert!(!run.stdout.contains("x[7]"), "{}", run.stdout);
}

#[test]
fn records_of_different_fields_and_a_record_as_a_real_are_refused() {
    let (codes, text) = refusal("Values.mo", "Values.FieldsDiffer");
    assert_eq!(codes, ["E0407"], "{text}");
    let (codes, text) = refusal("Values.mo", "Values.RecordAsScalar");
    assert_eq!(codes, ["E0407"], "{text}");
}

#[test]
fn a_table_object_interpolates_linearly_and_extrapolates_through_the_last_two_points() {
    let r = simulate("Tables.mo", "Tables.Linear");
    // data = [0, 1, 10; 1, 3, 20; 3, 4, 0], u = 6 t - 1 from -1 to 5.
    let y1 = |u: f64| {
        if u < 1.0 {
            1.0 + 2.0 * u
        } else {
            3.0 + 0.5 * (u - 1.0)
        }
    };
    let y2 = |u: f64| {
        if u < 1.0 {
            10.0 + 10.0 * u
        } else {
            20.0 - 10.0 * (u - 1.0)
        }
    };
    follows(&r, "y1", |t| y1(6.0 * t - 1.0), 1e-9);
    follows(&r, "y2", |t| y2(6.0 * t - 1.0), 1e-9);
    follows(&r, "top", |_| 3.0, 0.0);
}

#[test]
fn a_table_object_of_constant_segments_holds_its_end_points() {
    let r = simulate("Tables.mo", "Tables.Constant");
    // data = [0, 1; 1, 3; 3, 4]: 1 before u = 1 (and below u = 0), 3 up to u = 3, then 4.
    let y = |u: f64| {
        if u < 1.0 {
            1.0
        } else if u < 3.0 {
            3.0
        } else {
            4.0
        }
    };
    follows(&r, "y", |t| y(6.0 * t - 1.0), 0.0);
    let r = simulate("Tables.mo", "Tables.OneRow");
    follows(&r, "y", |_| 7.0, 0.0);
}

#[test]
fn a_mass_braked_by_a_table_force_slows_at_the_force_over_the_mass() {
    let r = simulate("Tables.mo", "Tables.Friction");
    // m = 2, F = 4 for every v (held outside [0, 1]): v = 3 - 2 t.
    follows(&r, "v", |t| 3.0 - 2.0 * t, 1e-6);
}

#[test]
fn tables_hydrosim_cannot_build_are_refused_with_their_reason() {
    let (codes, text) = refusal("Tables.mo", "Tables.FromFile");
    assert_eq!(codes, ["E0481"], "{text}");
    assert!(text.contains("from file `data.txt`"), "{text}");
    // An external table function hydrosim does not implement fails the run at its first
    // call, naming the C function.
    let run = hydrosim(&[
        "simulate",
        &path("Tables.mo"),
        "--model",
        "Tables.OtherFunction",
    ]);
    assert!(!run.ok, "Tables.OtherFunction ran:\n{}", run.stdout);
    let text = run.stderr;
    assert!(text.starts_with("error[E0537]"), "{text}");
    assert!(
        text.contains("`ModelicaStandardTables_CombiTable1D_read` is not supported yet"),
        "{text}"
    );
}

#[test]
fn an_akima_table_passes_through_its_points() {
    // Smoothness.ContinuousDerivative runs natively (eval::tables); the spline meets the
    // table's points (0, 1), (1, 2), (2, 0) at the knots.
    let r = simulate("Tables.mo", "Tables.Spline");
    let mut knots_met = 0;
    for (t, y) in r.time().iter().zip(r.column("y")) {
        for (knot, value) in [(0.0, 1.0), (1.0, 2.0), (2.0, 0.0)] {
            if (t - knot).abs() < 1e-12 {
                close(y, value, 1e-12, "y at a knot");
                knots_met += 1;
            }
        }
    }
    assert!(knots_met >= 2, "the output grid meets {knots_met} knots");
}

#[test]
fn invalid_tables_are_refused() {
    let (codes, text) = refusal("Tables.mo", "Tables.BadColumn");
    assert_eq!(codes, ["E0480"], "{text}");
    assert!(text.contains("column number 3 is out of range"), "{text}");
    let (codes, text) = refusal("Tables.mo", "Tables.NotIncreasing");
    assert_eq!(codes, ["E0480"], "{text}");
    assert!(text.contains("strictly increasing"), "{text}");
}

#[test]
fn the_record_function_call_once_refused_in_the_flatten_tests_is_flattened() {
    let run = hydrosim(&[
        "flatten",
        "tests/flatten/Records.mo",
        "--model",
        "Records.NotARecordValue",
    ]);
    assert!(run.ok, "{}", run.stderr);
    assert!(
        run.stdout
            .contains("'b.p' = 'Records.NotARecordValue.make:p'(2);"),
        "{}",
        run.stdout
    );
}

#[test]
fn pre_of_an_integer_defined_outside_a_when_follows_it_after_the_event() {
    // The friction elements of the Modelica Standard Library switch `table_signs` on
    // `pre(mode)` with `mode` defined by an if-expression (no when-clause). After the event
    // at t = 0.3, event iteration makes `pre(mode) = mode = 1`: k, s switch to 1 and x rises.
    let r = simulate("Mode.mo", "Mode");
    let (k, s2, x) = (r.column("k"), r.column("s[2]"), r.column("x"));
    let time = r.time();
    let after = time
        .iter()
        .rposition(|&t| t == 0.3)
        .expect("a row at the event");
    for row in 0..time.len() {
        let t = time[row];
        let expected = if row >= after { 1.0 } else { -1.0 };
        assert_eq!((k[row], s2[row]), (expected, expected), "k, s[2] at {t}");
        let x_exact = if t <= 0.3 { 1.0 - t } else { 0.7 + (t - 0.3) };
        close(x[row], x_exact, 1e-9, &format!("x at {t}"));
    }
}

#[test]
fn an_if_expression_over_a_name_declared_twice_is_refused_without_a_panic() {
    let (codes, text) = refusal("DuplicateInIf.mo", "DuplicateInIf");
    assert!(codes.iter().any(|c| c == "E0451"), "{text}");
    assert!(!text.contains("panicked"), "{text}");
}
