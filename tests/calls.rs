//! Language gaps of issue 11 closed in instantiation, each construct alone with its valid and
//! invalid twins (models in `tests/calls/`): named arguments of calls in bindings and
//! equations (spec 12.4.1, E0460-E0463), if-expressions whose branches differ in size under
//! a parameter condition (spec 3.6.5), no knock-on misfit after a name declared twice
//! (E0451), and E0441 for arguments computed from parameters. Values are computed by hand.
//! Runs the `hydrosim` binary as a user would.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

/// The results of `model` of `tests/calls/FILE` simulated to its stop time.
fn simulate(file: &str, model: &str) -> Results {
    let path = format!("tests/calls/{file}");
    let run = hydrosim(&["simulate", &path, "--model", model]);
    assert!(run.ok, "{file} {model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// The error codes of `hydrosim flatten` on `model` of `path` (it must fail) and its text.
fn refusal(path: &str, model: &str) -> (Vec<String>, String) {
    let run = hydrosim(&["flatten", path, "--model", model]);
    assert!(!run.ok, "{path} {model} was accepted:\n{}", run.stdout);
    let codes = error_codes(&run.stderr);
    (codes, run.stderr)
}

fn only_code(file: &str, model: &str, code: &str) -> String {
    let (codes, text) = refusal(&format!("tests/calls/{file}"), model);
    assert_eq!(codes, vec![code.to_string()], "{text}");
    text
}

fn follows(r: &Results, column: &str, exact: impl Fn(f64) -> f64) {
    let times = r.time();
    assert!(times.len() >= 3, "{column}: too few rows");
    for (t, x) in times.into_iter().zip(r.column(column)) {
        let e = exact(t);
        assert!(
            (x - e).abs() <= 1e-9 * e.abs().max(1.0),
            "{column} at {t}: {x}, not {e}"
        );
    }
}

#[test]
fn named_arguments_fill_their_inputs_and_the_rest_take_defaults() {
    let r = simulate("Named.mo", "Named.Calls");
    // weigh(a, b, c) = a + 100 b + 10000 c with b = 2, c = 10 by default.
    follows(&r, "skipped", |_| 1.0 + 200.0 + 30000.0);
    follows(&r, "reordered", |_| 1.0 + 500.0 + 30000.0);
    follows(&r, "defaults", |_| 1.0 + 200.0 + 100000.0);
    follows(&r, "named", |t| t + 200.0 + 100000.0);
    follows(&r, "later", |t| 1.0 + 100.0 * t + 100000.0);
    follows(&r, "delayed", |t| if t < 0.5 { 0.0 } else { t - 0.5 });
    follows(&r, "smoothed", |t| 2.0 * t);
}

#[test]
fn a_named_argument_that_names_no_input_is_refused_with_a_suggestion() {
    let text = only_code("Named.mo", "Named.Unknown", "E0460");
    assert!(text.contains("`weigh` has no input named `d`"), "{text}");
    assert!(text.contains("did you mean"), "{text}");
    let text = only_code("Named.mo", "Named.UnknownBuiltin", "E0460");
    assert!(text.contains("did you mean `delayTime`?"), "{text}");
}

#[test]
fn an_input_given_twice_is_refused() {
    let text = only_code("Named.mo", "Named.Twice", "E0461");
    assert!(text.contains("the input `a` of `weigh`"), "{text}");
    let text = only_code("Named.mo", "Named.TwiceNamed", "E0461");
    assert!(text.contains("the input `c` of `weigh`"), "{text}");
}

#[test]
fn an_input_without_argument_or_default_is_refused() {
    let text = only_code("Named.mo", "Named.Missing", "E0462");
    assert!(text.contains("no argument for the input `a`"), "{text}");
}

#[test]
fn more_arguments_than_inputs_are_refused() {
    let text = only_code("Named.mo", "Named.TooMany", "E0463");
    assert!(
        text.contains("takes 3 inputs, but this call gives 4"),
        "{text}"
    );
}

#[test]
fn a_parameter_condition_picks_a_branch_of_another_size() {
    let r = simulate("Sized.mo", "Sized.Picked");
    follows(&r, "y[1]", |t| 3.0 * t);
    follows(&r, "y[2]", |t| 3.0 * t);
    let r = simulate("Sized.mo", "Sized.PickedElse");
    follows(&r, "y[1]", |t| 3.0 * t);
    follows(&r, "y[2]", |t| 4.0 * t);
}

#[test]
fn a_run_time_condition_still_needs_branches_that_fit() {
    let text = only_code("Sized.mo", "Sized.Kept", "E0407");
    assert!(text.contains("an array [2] against an array [1]"), "{text}");
}

#[test]
fn a_false_parameter_condition_drops_a_branch_of_strings() {
    let r = simulate("Sized.mo", "Sized.StringBranch");
    follows(&r, "y", |_| 2.0);
}

#[test]
fn a_name_declared_twice_gives_no_knock_on_misfit() {
    let (codes, text) = refusal("tests/records/DuplicateInIf.mo", "DuplicateInIf");
    assert_eq!(codes, vec!["E0451", "E0451"], "{text}");
}

#[test]
fn a_parameter_outside_a_functions_domain_is_refused() {
    let text = only_code("Domain.mo", "Domain.FromParameter", "E0441");
    assert!(text.contains("the parameter `q`"), "{text}");
    let text = only_code("Domain.mo", "Domain.ThroughParameters", "E0441");
    assert!(text.contains("`sqrt` is given -2.546"), "{text}");
    assert!(text.contains("the parameter `area`"), "{text}");
}

#[test]
fn a_guarded_or_valid_parameter_argument_is_accepted() {
    let r = simulate("Domain.mo", "Domain.Guarded");
    follows(&r, "p", |_| 0.0);
    let r = simulate("Domain.mo", "Domain.Valid");
    follows(&r, "p", |t| 2.0 * t);
}
