//! The fluid-library pattern of Modelica.Media (issue 11): a model with `replaceable
//! package Medium = PartialMedium` and `Medium.BaseProperties medium`, a medium package
//! extending the partial one with `redeclare record extends ThermodynamicState`, `redeclare
//! model extends BaseProperties` and its constants set in its extends modifier. Values are
//! checked against the medium's formula (ideal gas, `d = p / (R_s T)`).

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

fn simulate(model: &str) -> Results {
    run::try_run(
        "tests/media/MediumPattern.mo",
        Some(model),
        &run::stop_at(1.0),
    )
    .unwrap_or_else(|e| panic!("{model}: {e}"))
    .results
}

/// Each row's density against the ideal gas law with the medium's `R_s`.
fn assert_ideal_gas(r: &Results, prefix: &str, r_s: f64) {
    let (p, t, d) = (
        r.column(&format!("{prefix}.medium.p")),
        r.column(&format!("{prefix}.medium.T")),
        r.column(&format!("{prefix}.medium.d")),
    );
    assert!(!p.is_empty());
    for ((p, t), d) in p.iter().zip(&t).zip(&d) {
        let expected = p / (r_s * t);
        assert!(
            (d - expected).abs() < 1e-9 * expected,
            "{prefix}: d = {d}, p/(R T) = {expected}"
        );
    }
}

#[test]
fn base_properties_of_a_redeclared_medium_follow_its_formula_and_constants() {
    let r = simulate("MediumPattern.Two");
    assert_ideal_gas(&r, "air", 287.05);
    assert_ideal_gas(&r, "helium", 2077.1);
    // p = 1e5 (1 + t): at t = 1 the density doubled.
    assert!((r.last("air.medium.p") - 2e5).abs() < 1e-6);
}

#[test]
fn the_state_record_is_the_one_the_medium_redeclares() {
    let r = simulate("MediumPattern.Two");
    for prefix in ["air", "helium"] {
        let p = r.column(&format!("{prefix}.medium.p"));
        let state_p = r.column(&format!("{prefix}.medium.state.p"));
        assert_eq!(p, state_p, "{prefix}.medium.state.p");
        assert_eq!(r.column(&format!("{prefix}.pState")), p);
        assert_eq!(r.last(&format!("{prefix}.TState")), 300.0);
    }
}

#[test]
fn constants_set_in_extends_modifiers_reach_the_model() {
    let r = simulate("MediumPattern.Two");
    // `extends PartialMedium(final singleState = false, T_min = 200)`, Helium's own
    // extends modifier `T_min = 250` over it.
    assert_eq!(r.last("air.tMinSeen"), 200.0);
    assert_eq!(r.last("helium.tMinSeen"), 250.0);
    assert_eq!(r.last("air.singleSeen"), 0.0);
}
