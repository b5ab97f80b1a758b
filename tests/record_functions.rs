//! Records passed by value to user functions kept as run-time calls (issue 11, spec 12.4.1,
//! 12.6): `tests/record_functions/Args.mo` has one small model per construct — a record
//! component, a connector member, a nested record with an Integer field, a constructor call
//! given by name, a record result with array fields, a state integrated through such a call
//! — each function looping so that the operator-record inliner refuses it. Values are
//! computed by hand; the run goes through the `hydrosim` binary as a user's would.

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

const FILE: &str = "tests/record_functions/Args.mo";
const METHODS: [&str; 3] = ["bdf", "esdirk34", "tr-bdf2"];

/// A CSV as hydrosim writes it; names holding a comma (`"Q.T[1,2]"`) are quoted.
struct Results {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Results {
    fn from_csv(text: &str) -> Results {
        let mut lines = text.lines();
        let mut names = Vec::new();
        let mut quoted = false;
        let mut name = String::new();
        for c in lines.next().expect("header").chars() {
            match c {
                '"' => quoted = !quoted,
                ',' if !quoted => names.push(std::mem::take(&mut name)),
                _ => name.push(c),
            }
        }
        names.push(name);
        let rows = lines
            .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
            .collect();
        Results { names, rows }
    }

    fn column(&self, name: &str) -> Vec<f64> {
        let i = (self.names.iter().position(|n| n == name))
            .unwrap_or_else(|| panic!("no column {name}: {:?}", self.names));
        self.rows.iter().map(|r| r[i]).collect()
    }

    fn time(&self) -> Vec<f64> {
        self.column("time")
    }
}

/// The results of `model` simulated to its stop time with `method` (exit 0, no error).
fn simulate(model: &str, method: &str) -> Results {
    let run = hydrosim(&["simulate", FILE, "--model", model, "--method", method]);
    assert!(run.ok, "{model} with {method} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// Every row of `r`: `column(t)` against `exact(t)`.
fn follows(r: &Results, column: &str, exact: impl Fn(f64) -> f64, tolerance: f64) {
    let times = r.time();
    assert!(times.len() > 10, "{column}: too few rows");
    for (t, x) in times.into_iter().zip(r.column(column)) {
        assert!(
            (x - exact(t)).abs() <= tolerance,
            "{column} at t = {t}: {x} is not within {tolerance} of {}",
            exact(t)
        );
    }
}

#[test]
fn a_record_component_is_passed_field_by_field() {
    let r = simulate("Args.ComponentArgument", "bdf");
    // y = T*{t, 1} with T = [1, 2; 3, 4]: the matrix field arrives in row-major order.
    follows(&r, "y[1]", |t| t + 2.0, 1e-9);
    follows(&r, "y[2]", |t| 3.0 * t + 4.0, 1e-9);
}

#[test]
fn a_record_member_of_a_connector_is_passed_field_by_field() {
    let r = simulate("Args.ConnectorArgument", "bdf");
    // y = [0, -1; 1, 0]*{t, 2t}: a rotation by 90 degrees.
    follows(&r, "y[1]", |t| -2.0 * t, 1e-9);
    follows(&r, "y[2]", |t| t, 1e-9);
}

#[test]
fn a_nested_record_and_an_integer_field_keep_their_values() {
    let r = simulate("Args.NestedArgument", "bdf");
    // n = 3 terms of k*w[j]*t with k = 2 and w = {1, 10, 1}: 24 t; a Real n would not
    // be a valid loop bound, a lost nested field would give 0.
    follows(&r, "y", |t| 24.0 * t, 1e-9);
}

#[test]
fn a_constructor_call_given_by_name_is_a_record_argument() {
    let r = simulate("Args.ConstructorArgument", "bdf");
    // g = 3 times the trace of [t, 0; 0, 2].
    follows(&r, "y", |t| 3.0 * (t + 2.0), 1e-9);
}

#[test]
fn a_record_result_with_array_fields_comes_back_field_by_field() {
    let r = simulate("Args.RecordResult", "bdf");
    for (k, column) in ["Q.T[1,1]", "Q.T[1,2]", "Q.T[2,1]", "Q.T[2,2]"]
        .into_iter()
        .enumerate()
    {
        follows(&r, column, |t| (k + 1) as f64 * t, 1e-9);
    }
    follows(&r, "Q.w[1]", |t| 5.0 + t, 1e-9);
    follows(&r, "Q.w[2]", |t| 6.0 - t, 1e-9);
}

#[test]
fn a_state_integrates_through_a_call_taking_a_record_with_every_method() {
    for method in METHODS {
        let r = simulate("Args.StateThroughCall", method);
        // der(x) = -T x with T = diag(0.5, 1).
        follows(&r, "x[1]", |t| (-0.5 * t).exp(), 1e-4);
        follows(&r, "x[2]", |t| (-t).exp(), 1e-4);
    }
}

#[test]
fn an_argument_of_another_record_is_refused() {
    let run = hydrosim(&["flatten", FILE, "--model", "Args.WrongRecord"]);
    assert!(!run.ok, "accepted:\n{}", run.stdout);
    assert_eq!(error_codes(&run.stderr), ["E0407"], "{}", run.stderr);
    assert!(run.stderr.contains("Args.Orient"), "{}", run.stderr);
}
