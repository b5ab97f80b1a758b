//! Modelica.Blocks patterns that `hydrosim check` refused (issue 11): arrays of size 0,
//! sizes from bindings and from the declaration itself, calls with several outputs or an
//! array output in equations, subscripts not known when compiling. Each small model in
//! `tests/blocks/` is run through the `hydrosim` binary and its values checked by hand.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::hydrosim;

fn path(file: &str) -> String {
    format!("tests/blocks/{file}")
}

/// The results of `model` of `file` simulated to its stop time (exit 0, no error).
fn simulate(file: &str, model: &str, stop: &str) -> Results {
    let run = hydrosim(&["simulate", &path(file), "--model", model, "--stop", stop]);
    assert!(run.ok, "{file} {model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// The error codes `hydrosim flatten` reports for `model` of `file` (it must fail).
fn error_codes(file: &str, model: &str) -> Vec<String> {
    let run = hydrosim(&["flatten", &path(file), "--model", model]);
    assert!(!run.ok, "{file} {model} was accepted:\n{}", run.stdout);
    binary::error_codes(&run.stderr)
}

fn close(actual: f64, expected: f64, tolerance: f64) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{actual} is not within {tolerance} of {expected}"
    );
}

#[test]
fn a_multi_sum_without_inputs_sums_to_zero() {
    let r = simulate("EmptyArrays.mo", "EmptyArrays.NoInputs", "1");
    // z' = -z + 0, z(0) = 1.
    close(r.last("s.y"), 0.0, 0.0);
    close(r.last("z"), (-1.0f64).exp(), 1e-4);
}

#[test]
fn a_multi_sum_with_two_inputs_weighs_them() {
    let r = simulate("EmptyArrays.mo", "EmptyArrays.TwoInputs", "1");
    // y = 2 t + 3.
    for (t, y) in r.time().iter().zip(r.column("y")) {
        close(y, 2.0 * t + 3.0, 1e-9);
    }
}

#[test]
fn a_transfer_function_with_one_coefficient_has_no_state() {
    let r = simulate("EmptyArrays.mo", "EmptyArrays.Gain", "1");
    assert!(
        !r.names.iter().any(|n| n.starts_with("x[")),
        "{:?}",
        r.names
    );
    for (t, y) in r.time().iter().zip(r.column("y")) {
        close(y, 2.0 * t, 1e-9);
    }
}

#[test]
fn the_empty_sum_is_zero_and_the_empty_product_one() {
    let r = simulate("EmptyArrays.mo", "EmptyArrays.EmptyProduct", "1");
    close(r.last("s"), 0.0, 0.0);
    close(r.last("p"), 1.0, 0.0);
}

#[test]
fn a_matrix_sized_by_its_own_binding_builds_a_state_space() {
    let r = simulate("Sizes.mo", "Sizes.Decay", "1");
    // x1 = exp(-t), x2 = 1/2 + exp(-2 t)/2; y = x1 + x2.
    for (t, y) in r.time().iter().zip(r.column("y")) {
        let expected = (-t).exp() + 0.5 + 0.5 * (-2.0 * t).exp();
        close(y, expected, 1e-4);
    }
    close(r.last("n"), 2.0, 0.0);
}

#[test]
fn a_colon_takes_its_size_from_a_constructor_of_variables() {
    let r = simulate("Sizes.mo", "Sizes.TwoButtons", "1");
    close(r.last("n"), 2.0, 0.0);
    close(r.column("count")[r.row_at(0.25)], 0.0, 0.0);
    close(r.column("count")[r.row_at(0.6)], 1.0, 0.0);
    close(r.last("count"), 2.0, 0.0);
}

#[test]
fn an_own_size_without_a_binding_is_refused() {
    let codes = error_codes("Sizes.mo", "Sizes.OwnSizeWithoutBinding");
    assert!(!codes.is_empty());
}

#[test]
fn initial_equations_take_several_outputs_and_array_outputs() {
    let r = simulate("Outputs.mo", "Outputs.Initial", "1");
    // roots(3, 2) of x^2 + 3x + 2: -2 and -1; their sum -3, product 2, doubled -4, -2.
    close(r.last("r[1]"), -2.0, 1e-12);
    close(r.last("r[2]"), -1.0, 1e-12);
    close(r.last("s"), -3.0, 1e-12);
    close(r.last("p"), 2.0, 1e-12);
    close(r.last("t[1]"), -4.0, 1e-12);
    close(r.last("t[2]"), -2.0, 1e-12);
    close(r.last("x"), (-1.0f64).exp(), 1e-4);
}

#[test]
fn outputs_of_a_call_of_time_follow_time() {
    let r = simulate("Outputs.mo", "Outputs.Continuous", "1");
    for (k, t) in r.time().iter().enumerate() {
        let a = 1.0 + t;
        close(r.column("s")[k], 3.0 * a, 1e-9);
        close(r.column("t[1]")[k], 2.0 * a, 1e-9);
        close(r.column("t[2]")[k], 4.0 * a, 1e-9);
    }
}

#[test]
fn more_targets_than_outputs_is_a_misfit() {
    assert_eq!(
        error_codes("Outputs.mo", "Outputs.TooManyTargets"),
        ["E0407"]
    );
}

#[test]
fn a_variable_subscript_picks_the_element_it_names() {
    let r = simulate("Subscripts.mo", "Subscripts.Switch", "1");
    for (t, y) in r.time().iter().zip(r.column("y")) {
        let expected = if *t < 0.3 {
            -1.0
        } else if *t < 0.6 {
            20.0
        } else {
            30.0 * t
        };
        if (t - 0.3).abs() > 1e-6 && (t - 0.6).abs() > 1e-6 {
            close(y, expected, 1e-9);
        }
    }
}

#[test]
fn a_called_function_reads_the_package_constants_of_its_callee() {
    let r = simulate("Outputs.mo", "Outputs.Callee", "1");
    for (k, t) in r.time().iter().enumerate() {
        close(r.column("y")[k], 2.0 * (1.0 + t), 1e-12);
        close(r.column("z[2]")[k], -2.0 * (1.0 + t), 1e-12);
    }
}

#[test]
fn a_when_statement_on_a_vector_acts_on_each_element() {
    let r = simulate("Whens.mo", "Whens.Vector", "1");
    let at = |name: &str, t: f64| r.column(name)[r.row_at(t)];
    assert_eq!((at("n", 0.2), at("n", 0.3), at("n", 1.0)), (0.0, 1.0, 1.0));
    assert_eq!((at("m", 0.4), at("m", 0.6), at("m", 1.0)), (0.0, 1.0, 2.0));
}

#[test]
fn an_algorithm_assigns_several_outputs_and_skips_a_branch_known_false() {
    let r = simulate("Outputs.mo", "Outputs.Assigned", "1");
    for (k, t) in r.time().iter().enumerate() {
        let a = 1.0 + t;
        close(r.column("s")[k], 3.0 * a, 1e-9);
        close(r.column("t[2]")[k], 4.0 * a, 1e-9);
    }
}

#[test]
fn a_whole_record_value_sets_its_final_fields_too() {
    let r = simulate("FinalFields.mo", "FinalFields.WholeValue", "1");
    close(r.last("y"), 6.0, 0.0);
    let codes = error_codes("FinalFields.mo", "FinalFields.FieldModified");
    assert_eq!(codes, ["E0414"]);
}

#[test]
fn two_when_statements_on_one_variable_are_one_equation() {
    let r = simulate("Whens.mo", "Whens.TwoWhens", "1");
    let at = |t: f64| r.column("on")[r.row_at(t)];
    assert_eq!((at(0.2), at(0.5), at(0.9)), (0.0, 1.0, 0.0));
}

#[test]
fn a_colon_takes_its_size_from_a_component_declared_later() {
    let r = simulate("Sizes.mo", "Sizes.Later", "1");
    close(r.last("n"), 1.0, 0.0);
    close(r.column("count")[r.row_at(0.25)], 0.0, 0.0);
    close(r.last("count"), 1.0, 0.0);
}
