//! The sorted system (`hydrosim flatten --emit blt`) as snapshots: states, aliases, blocks,
//! torn loops; and structural errors that name the culprit.

use hydrosim::driver::{LibraryOptions, Report};

fn blt(target: &str) -> String {
    blt_of(target, None)
}

fn blt_of(target: &str, model: Option<&str>) -> String {
    let mut report = Report::new();
    let flat = report.flatten(target, model, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    match report.analyse(&flat) {
        Some(a) => hydrosim::structure::emit_blt(&a, &flat),
        None => report.render(),
    }
}

#[test]
fn a_volume_pinned_by_a_tank_cannot_also_have_a_fixed_start() {
    // The volume sits straight on the tank: index reduction makes its pressure algebraic
    // (800000 Pa), so its `fixed = true` start value of 1e5 Pa is one condition too many.
    let text = blt_of("tests/flatten/Circuit.mo", Some("Circuit.System"));
    assert!(text.contains("E0510"), "{text}");
    assert!(text.contains("vol.port.p - 100000"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn orifices_and_junction_form_one_torn_loop_of_four() {
    let text = blt("tests/simulate/OrificeJunction.mo");
    assert!(text.contains("torn nonlinear loop of 4, tearing"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn hose_on_piston_is_reduced_to_index_one_with_a_dummy_derivative() {
    let text = blt("tests/simulate/HoseOnPiston.mo");
    assert!(text.starts_with("states (2)"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn bouncing_ball_has_two_states_and_no_loops() {
    insta::assert_snapshot!(blt("tests/simulate/BouncingBall.mo"));
}

#[test]
fn a_variable_no_equation_determines_is_named() {
    let text = blt("tests/structure/Underdetermined.mo");
    assert!(text.contains("E0508"), "{text}");
    assert!(text.contains("`y`"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn an_external_function_is_refused_by_name() {
    let text = blt("tests/structure/ExternalFunction.mo");
    assert!(text.contains("error[E0501]"), "{text}");
    assert!(
        text.contains("external function `ExternalFunction.valveCharacteristic`"),
        "{text}"
    );
    assert!(text.contains("ExternalFunction.mo:8:"), "{text}");
}

#[test]
fn reinit_of_an_alias_of_a_state_is_allowed_and_of_a_non_state_is_e0507() {
    let text = blt("tests/structure/ReinitAlias.mo");
    assert!(text.starts_with("states (2)"), "{text}");
    let dir = std::env::temp_dir().join(format!("hydrosim-reinit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("Relief.mo");
    // `q` is computed by an algebraic equation: reinit of it would do nothing at run time.
    let model = "model Relief\n  Real p(start = 1e5, fixed = true);\n  Real q;\nequation\n  der(p) = 1e9 * (1e-3 - q);\n  q = 1e-3;\n  when p > 2e7 then\n    reinit(q, 0);\n  end when;\nend Relief;\n";
    std::fs::write(&path, model).unwrap();
    let text = blt(path.to_str().unwrap());
    let _ = std::fs::remove_dir_all(&dir);
    assert!(text.starts_with("error[E0507]: `reinit` of `q`"), "{text}");
}
