//! Names, arrays and function arguments of outside models (issue 11): the patterns of the
//! Modelica Standard Library that hydrosim refused or failed on, reduced to the models of
//! `tests/lookup/OutsideModels.mo`. Each valid model runs to its StopTime with the values
//! the spec gives; each invalid twin is refused with its error code.

use hydrosim::pipeline::SimulateOptions;

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

const FILE: &str = "tests/lookup/OutsideModels.mo";

fn simulate(model: &str) -> Results {
    let class = format!("OutsideModels.{model}");
    run::run_to(FILE, Some(&class), &SimulateOptions::default(), 1.0)
}

/// The error codes `model` is refused with (flattening, else simulating).
fn refused(model: &str) -> Vec<String> {
    run::refused_codes(FILE, &format!("OutsideModels.{model}"))
}

/// The largest difference between column `name` and `exact(t)` over the run.
fn max_error(r: &Results, name: &str, exact: impl Fn(f64) -> f64) -> f64 {
    let rows = r.time().into_iter().zip(r.column(name));
    rows.map(|(t, x)| (x - exact(t)).abs()).fold(0.0, f64::max)
}

fn has_column(r: &Results, name: &str) -> bool {
    r.names.iter().any(|n| n == name)
}

#[test]
fn an_array_size_may_name_parameters_declared_after_it() {
    let r = simulate("SizeBeforeParameter");
    // n = m + 1 = 2.
    assert!(has_column(&r, "y[2]") && !has_column(&r, "y[3]"));
    assert!(max_error(&r, "y[2]", |t| t) < 1e-12);
}

#[test]
fn the_modifier_of_an_extends_clause_is_evaluated_in_the_class_that_holds_it() {
    let r = simulate("ExtendsModifierScope");
    // columns = 2:size(table, 2) = {2, 3}: two outputs, y[i] = columns[i] t.
    assert!(has_column(&r, "byDefault.y[2]") && !has_column(&r, "byDefault.y[3]"));
    assert!(max_error(&r, "byDefault.y[1]", |t| 2.0 * t) < 1e-12);
    assert!(max_error(&r, "byDefault.y[2]", |t| 3.0 * t) < 1e-12);
    // columns = {3}: one output.
    assert!(has_column(&r, "picked.y[1]") && !has_column(&r, "picked.y[2]"));
    assert!(max_error(&r, "picked.y[1]", |t| 3.0 * t) < 1e-12);
    // A table of four columns: three outputs, each shifted by the offset.
    assert!(has_column(&r, "shifted.y[3]") && !has_column(&r, "shifted.y[4]"));
    assert!(max_error(&r, "shifted.y[3]", |t| 4.0 * t + 1.0) < 1e-12);
}

#[test]
fn a_condition_may_come_from_an_extends_clause_written_after_the_component() {
    let r = simulate("ConditionFromLaterExtends");
    // `use` is true by the base class: `on.s` exists; `off.s` (use = false) does not.
    assert!(max_error(&r, "on.s.v", |t| 2.0 * t) < 1e-12);
    assert!(!r.names.iter().any(|n| n.starts_with("off.s")));
}

#[test]
fn vectors_of_integers_select_array_elements_in_equations() {
    let r = simulate("VectorSubscripts");
    for i in 1..=4 {
        let x = format!("x[{i}]");
        assert!(max_error(&r, &x, |t| i as f64 * t) < 1e-12, "{x}");
        let z = format!("z[{}]", i + 1);
        assert!(max_error(&r, &z, |t| i as f64 * t) < 1e-12, "{z}");
    }
    assert!(max_error(&r, "z[1]", |_| -1.0) < 1e-12);
}

#[test]
fn array_arguments_and_vectorised_calls_of_user_functions_in_equations() {
    let r = simulate("ArrayArguments");
    // state1({x, v}, time) = x = exp(-t).
    let e = max_error(&r, "u", |t| (-t).exp());
    assert!(e < 1e-4, "u is {e} off exp(-t)");
    // total(u[:]) = sum(u) + size(u, 1), called with three and with two elements.
    assert!(max_error(&r, "t3", |t| 3.0 + t + 3.0) < 1e-12);
    assert!(max_error(&r, "t2", |t| 2.0 * t + 2.0) < 1e-12);
    // square applied to each element; scaled with a vector and a scalar.
    assert!(max_error(&r, "w[2]", |_| 4.0) < 1e-12);
    assert!(max_error(&r, "w[3]", |t| t * t) < 1e-12);
    assert!(max_error(&r, "k[2]", |t| 6.0 * t) < 1e-12);
}

#[test]
fn a_function_that_passes_its_input_to_a_built_in_is_differentiated_as_the_built_in() {
    let r = simulate("DifferentiatedWrapper");
    assert!(max_error(&r, "x", |t| (2.0 * t).sin()) < 1e-9);
    let e = max_error(&r, "v", |t| 2.0 * (2.0 * t).cos());
    assert!(e < 1e-6, "der(x) is {e} off 2 cos(2 t)");
}

#[test]
fn a_called_function_reads_package_constants_during_the_simulation() {
    let r = simulate("FunctionReadsConstant");
    assert!(max_error(&r, "c", |t| 300.0 + t - 273.15) < 1e-12);
    // A protected array sized by a package constant: k = {1, 1}.
    assert!(max_error(&r, "d", |t| 2.0 * t) < 1e-12);
}

#[test]
fn an_argument_of_the_wrong_size_is_refused() {
    assert_eq!(refused("WrongArgumentSize")[0], "E0407");
}

#[test]
fn a_vectorised_call_over_arguments_of_different_shapes_is_refused() {
    assert_eq!(refused("VectorisedShapesDiffer")[0], "E0407");
}

#[test]
fn an_index_vector_outside_the_dimension_is_refused() {
    assert_eq!(refused("SubscriptOutOfRange")[0], "E0407");
}

#[test]
fn a_vector_of_reals_as_a_subscript_is_refused() {
    assert_eq!(refused("RealSubscripts")[0], "E0406");
}
