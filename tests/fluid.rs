//! `cardinality(c)` (spec 3.7.4.3; issue 11), which Modelica.StateGraph and
//! Modelica.Fluid use: the connect equations naming a connector, counted inside the
//! class (`connect(p, inside.p)`) and outside it, also in for-equations, as a value known
//! when compiling (if-equations choose their branch by it, asserts check it).

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

const FILE: &str = "tests/fluid/Cardinality.mo";

fn simulate(model: &str) -> Results {
    run::try_run(FILE, Some(model), &run::stop_at(1.0))
        .unwrap_or_else(|e| panic!("{model}: {e}"))
        .results
}

#[test]
fn a_connector_connected_zero_one_and_two_times() {
    let r = simulate("Cardinality.Test");
    assert_eq!(r.last("none.c"), 0.0);
    assert_eq!(r.last("one.c"), 1.0);
    assert_eq!(r.last("two.c"), 2.0);
    assert_eq!(r.last("probe.c"), 1.0);
}

#[test]
fn the_branch_chosen_by_cardinality_sets_the_physics() {
    let r = simulate("Cardinality.Test");
    // Unconnected: grounded. Connected: a 5 Ohm load on the 5 V source, i = 1 A each.
    assert_eq!(r.last("none.p.v"), 0.0);
    assert!((r.last("one.p.i") - 1.0).abs() < 1e-9);
    assert!((r.last("two.p.i") - 1.0).abs() < 1e-9);
    assert!((r.last("probe.p.i") - 1.0).abs() < 1e-9);
    // Two loads on one source: it delivers 2 A.
    assert!((r.last("src2.p.i") + 2.0).abs() < 1e-9);
}

#[test]
fn connects_in_a_for_equation_count_for_each_index() {
    let r = simulate("Cardinality.Test");
    assert_eq!(r.last("ports.c[1]"), 1.0);
    assert_eq!(r.last("ports.c[2]"), 1.0);
    assert_eq!(r.last("ports.c[3]"), 0.0);
    assert_eq!(r.last("ports.q[3].v"), 0.0);
}

#[test]
fn a_connect_inside_the_class_counts() {
    let r = simulate("Cardinality.Test");
    assert_eq!(r.last("wrapped.inside.c"), 1.0);
    assert!((r.last("wrapped.inside.p.i") - 1.0).abs() < 1e-9);
}

#[test]
fn cardinality_of_a_variable_that_is_no_connector_is_refused() {
    let codes = run::refused_codes(FILE, "Cardinality.NotAConnector");
    assert_eq!(codes[0], "E0408", "{codes:?}");
}
