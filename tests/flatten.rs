//! Instantiation and flattening: insta snapshots of `hydrosim flatten` for small circuits,
//! exact checks of the connection-set equations, and rendered errors.

use hydrosim::diagnostics::Report;
use hydrosim::flat::{EquationKind, FlatModel};
use hydrosim::pipeline::LibraryOptions;

fn flatten(file: &str, model: Option<&str>) -> Result<FlatModel, String> {
    let mut report = Report::new();
    let flat = report.flatten(
        &format!("tests/flatten/{file}"),
        model,
        &LibraryOptions::default(),
    );
    match flat {
        Some(m) if !report.has_errors() => Ok(m),
        _ => Err(report.render()),
    }
}

/// The flat text with the quotes of its names taken off (`'tank.vol.k'` read as
/// `tank.vol.k`): these tests check names and equations; `tests/flat_roundtrip.rs` checks
/// the quoted text reads back.
fn flat_text(file: &str, model: Option<&str>) -> String {
    let m = flatten(file, model).unwrap_or_else(|e| panic!("{file}: {e}"));
    hydrosim::flat::print(&m).replace('\'', "")
}

#[test]
fn circuit_of_connectors() {
    insta::assert_snapshot!(flat_text("Circuit.mo", Some("Circuit.System")));
}

#[test]
fn three_connectors_in_one_set_sum_their_flows() {
    let m = flatten("ThreeWay.mo", None).unwrap();
    let name = |v: hydrosim::flat::VarId| m.variable(v).name.clone();
    let sums: Vec<Vec<(f64, String)>> = m
        .equations
        .iter()
        .filter_map(|e| match &e.kind {
            EquationKind::FlowSum(terms) => {
                Some(terms.iter().map(|(s, v)| (*s, name(*v))).collect())
            }
            _ => None,
        })
        .collect();
    assert_eq!(sums.len(), 2, "{sums:?}");
    let node: Vec<(f64, String)> = ["s.p.i", "a.p.i", "b.p.i", "c.p.i"]
        .iter()
        .map(|n| (1.0, n.to_string()))
        .collect();
    let mut first = sums[0].clone();
    first.sort_by(|a, b| a.1.cmp(&b.1));
    let mut expected = node.clone();
    expected.sort_by(|a, b| a.1.cmp(&b.1));
    assert_eq!(first, expected);
    let text = hydrosim::flat::print(&m).replace('\'', "");
    assert!(
        text.contains("probe.i = 0.0;"),
        "unconnected top-level flow must be zero:\n{text}"
    );
    assert!(
        !text.contains("a.p.i = 0.0;"),
        "a connected flow must not be zeroed:\n{text}"
    );
    insta::assert_snapshot!(text);
}

#[test]
fn gas_spring_mass_example() {
    let mut report = Report::new();
    let m = report.flatten("Examples.GasSpringMass", None, &LibraryOptions::default());
    assert!(!report.has_errors(), "{}", report.render());
    let m = m.unwrap();
    assert_eq!(m.experiment.stop_time, Some(1.0));
    insta::assert_snapshot!(hydrosim::flat::print(&m));
}

#[test]
fn arrays_and_for_equations() {
    insta::assert_snapshot!(flat_text("Arrays.mo", None));
}

#[test]
fn when_clause_with_reinit() {
    insta::assert_snapshot!(flat_text("WhenClause.mo", None));
}

#[test]
fn rendered_errors() {
    for model in [
        "UnknownName",
        "Unbalanced",
        "BadModifier",
        "SizeMismatch",
        "CyclicBinding",
        "FinalModified",
        "LocallyUnbalanced",
        "DeepUnbalanced",
    ] {
        let rendered = flatten("Errors.mo", Some(&format!("Errors.{model}"))).expect_err(model);
        insta::assert_snapshot!(format!("error_{model}"), rendered);
    }
}

#[test]
fn function_with_an_algorithm_section() {
    let m = flatten("Function.mo", Some("Function.Line")).unwrap();
    // segments(1.15) by the function's while loop: 0.25 * 5 >= 1.15 first at n = 5.
    assert_eq!(
        m.variables
            .iter()
            .filter(|v| v.name.starts_with("p["))
            .count(),
        5
    );
    assert_eq!(m.functions.len(), 1, "only regRoot is called at run time");
    insta::assert_snapshot!(hydrosim::flat::print(&m));
}

#[test]
fn enumeration_parameter() {
    let text = flat_text("Enumeration.mo", None);
    assert!(
        text.contains("parameter E.Mode mode = E.Mode.complementary;"),
        "{text}"
    );
    insta::assert_snapshot!(text);
}

#[test]
fn redeclarations_are_reported_not_dropped() {
    let dir = std::env::temp_dir().join(format!("hydrosim-redeclare-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("R.mo");
    let text = "model R\n  model Part\n    replaceable model Inner = Real;\n    parameter Real k = 1;\n  end Part;\n  Part p(redeclare model Inner = Integer(min = 0), k = 2);\nend R;\n";
    std::fs::write(&path, text).unwrap();
    let mut report = Report::new();
    assert!(
        report
            .flatten(path.to_str().unwrap(), None, &LibraryOptions::default())
            .is_none()
    );
    assert!(
        report
            .render()
            .contains("error[E0405]: not supported yet: redeclaring a class as a predefined type"),
        "{}",
        report.render()
    );
}

#[test]
fn extends_modifiers_and_a_redeclared_component() {
    let text = flat_text("Redeclare.mo", Some("Redeclare.System"));
    assert!(
        text.contains("parameter Real valve.characteristic.gain = 2;"),
        "{text}"
    );
    assert!(
        text.contains(
            "valve.characteristic.k = valve.characteristic.gain * valve.characteristic.a ^ 2;"
        ),
        "{text}"
    );
    assert!(
        !text.contains("valve.characteristic.k = valve.characteristic.a;"),
        "the original type's equation stays out:\n{text}"
    );
    insta::assert_snapshot!(text);
}

#[test]
fn redeclared_package_of_fluid_properties() {
    let text = flat_text("Medium.mo", Some("Medium.System"));
    // The water line and the volume inside it (redeclared `Fluid = Fluid`) use Water.
    assert!(
        text.contains("der(water.q) = water.A / (998 * water.L)"),
        "{text}"
    );
    assert!(
        text.contains("der(water.vol.p) = 2200000000.0 / water.vol.V"),
        "{text}"
    );
    assert!(
        text.contains("Real water.vol.p(unit = \"Pa\", min = 0,"),
        "{text}"
    );
    // The oil line keeps the default.
    assert!(
        text.contains("der(oil.vol.p) = 1400000000.0 / oil.vol.V"),
        "{text}"
    );
    insta::assert_snapshot!(text);
}

#[test]
fn imported_constants() {
    let text = flat_text("Imports.mo", Some("Imp.M"));
    assert!(
        text.contains("parameter Real A = 3.141592653589793 / 4 * d ^ 2;"),
        "{text}"
    );
    assert!(text.contains("parameter Real w = 9.80665;"), "{text}");
}

#[test]
fn size_of_a_state_array_is_known_when_compiling() {
    let m = flatten("SizeOf.mo", None).unwrap();
    assert_eq!(
        m.variables
            .iter()
            .filter(|v| v.name.starts_with("y["))
            .count(),
        4
    );
    let n = m.find("n").map(|v| m.variable(v).binding.clone());
    assert_eq!(
        n,
        Some(Some(hydrosim::flat::FlatExpr::Literal(
            hydrosim::flat::Literal::Integer(4)
        )))
    );
}

#[test]
fn disabled_conditional_components_and_their_connections_are_removed() {
    let text = flat_text("Conditional.mo", Some("Conditional.System"));
    assert!(!text.contains(" r."), "{text}");
    assert!(!text.contains("rs["), "{text}");
    assert!(!text.contains("b.r."), "{text}");
    assert!(text.contains("y = kept.p.i;"), "{text}");
    insta::assert_snapshot!(text);
    let enabled = flat_text("Conditional.mo", Some("Conditional.Enabled"));
    assert!(enabled.contains("rs[2].n.v = b.a.v;"), "{enabled}");
    assert!(enabled.contains("y = r.p.v;"), "{enabled}");
    assert!(!enabled.contains("kept."), "{enabled}");
}

#[test]
fn conditional_component_errors() {
    for model in ["Used", "Dynamic", "NotBoolean"] {
        let rendered =
            flatten("Conditional.mo", Some(&format!("Conditional.{model}"))).expect_err(model);
        insta::assert_snapshot!(format!("conditional_{model}"), rendered);
    }
}

#[test]
fn vector_and_matrix_algebra_expands_to_scalars() {
    let text = flat_text("Matrix.mo", Some("Matrix.Algebra"));
    assert!(
        text.contains(
            "x[1] + x[2] + x[3] + max(max(x[1], x[2]), x[3]) + (x[1] * x[1] + x[2] * x[2] + x[3] * x[3]) = s;"
        ),
        "{text}"
    );
    assert!(
        text.contains("Real y[2] = A[2,1] * 1 + A[2,2] * 1;"),
        "{text}"
    );
    assert!(
        text.contains("Real P[1,2] = A[1,1] * A[1,2] + A[1,2] * A[2,2] + 0;"),
        "{text}"
    );
    insta::assert_snapshot!(text);
}

#[test]
fn array_size_errors_give_both_sizes() {
    for model in ["RowsMisfit", "ProductMisfit", "BindingMisfit"] {
        let rendered = flatten("Matrix.mo", Some(&format!("Matrix.{model}"))).expect_err(model);
        insta::assert_snapshot!(format!("matrix_{model}"), rendered);
    }
}

#[test]
fn replaceable_classes_redeclared_in_modifiers_extends_and_elements() {
    let text = flat_text("Replaceable.mo", Some("Replaceable.InModifier"));
    assert!(text.contains("parameter Real tank.vol.k = 5;"), "{text}");
    assert!(
        text.contains("parameter Real tank.props.rho = 998;"),
        "{text}"
    );
    assert!(
        text.contains("tank.y = Replaceable.sq(tank.vol.p)"),
        "{text}"
    );
    insta::assert_snapshot!(text);
    let extends = flat_text("Replaceable.mo", Some("Replaceable.InExtends"));
    assert!(extends.contains("der(vol.p) = vol.k / vol.V;"), "{extends}");
    let element = flat_text("Replaceable.mo", Some("Replaceable.AsElement"));
    assert!(element.contains("parameter Real vol.k = 3;"), "{element}");
    let again = flat_text("Replaceable.mo", Some("Replaceable.Replaceable2"));
    assert!(again.contains("parameter Real tank.vol.k = 10;"), "{again}");
    let twice = flat_text("Replaceable.mo", Some("Replaceable.ReplaceableTwice"));
    assert!(!twice.contains("tank.vol.k"), "{twice}");
    let component = flat_text("Replaceable.mo", Some("Replaceable.ComponentElement"));
    assert!(
        component.contains("parameter Real vol.k = 7;"),
        "{component}"
    );
}

#[test]
fn redeclaration_errors() {
    for model in [
        "Incompatible",
        "ComponentIncompatible",
        "FinalAgain",
        "NotReplaceable",
        "NoSuchComponent",
        "RedeclaredTwice",
    ] {
        let rendered =
            flatten("Replaceable.mo", Some(&format!("Replaceable.{model}"))).expect_err(model);
        insta::assert_snapshot!(format!("redeclare_{model}"), rendered);
    }
}

#[test]
fn whole_records_in_bindings_and_equations() {
    let text = flat_text("Records.mo", Some("Records.System"));
    assert!(
        text.contains("parameter Real oil.beta = 1600000000.0;"),
        "{text}"
    );
    assert!(
        text.contains("parameter Real table[2].rho = 900;"),
        "{text}"
    );
    assert!(text.contains("parameter Integer n = 2;"), "{text}");
    assert!(text.contains("Real mirror.w[2] = port.w[2];"), "{text}");
    assert!(text.contains("pair[2].q = b.q;"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn record_errors() {
    // `NotARecordValue` (a function returning a record) is valid now: tests/records.rs.
    for model in ["Misfit"] {
        let rendered = flatten("Records.mo", Some(&format!("Records.{model}"))).expect_err(model);
        insta::assert_snapshot!(format!("records_{model}"), rendered);
    }
}

#[test]
fn outer_components_refer_to_the_nearest_inner() {
    let text = flat_text("InnerOuter.mo", Some("InnerOuter.System"));
    assert!(
        text.contains("tank.p[3] = env.p_amb + 3 * env.T;"),
        "{text}"
    );
    assert!(
        text.contains("group.a.p[1] = group.env.p_amb + 1 * group.env.T;"),
        "{text}"
    );
    assert!(!text.contains("tank.env"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn inner_outer_errors_and_two_stream_connectors() {
    // No `inner env` for `tank`'s `outer env`: one of its class is added (a warning, E0473).
    flatten("InnerOuter.mo", Some("InnerOuter.NoInner")).expect("a default inner");
    // A `connect` through an outer is accepted: tests/inner_outer.rs checks its values.
    for model in ["Mismatch", "Modified"] {
        let rendered =
            flatten("InnerOuter.mo", Some(&format!("InnerOuter.{model}"))).expect_err(model);
        insta::assert_snapshot!(format!("inner_outer_{model}"), rendered);
    }
    // Two connected stream connectors: `inStream` of one is the other's outflow (spec 15.2).
    let text = flat_text("Stream.mo", None);
    assert!(text.contains("h = inStream(a.port.h_outflow);"), "{text}");
    assert!(
        text.contains("inStream(a.port.h_outflow) = b.port.h_outflow;"),
        "{text}"
    );
}
