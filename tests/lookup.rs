//! Name lookup (issue 19): each valid model in `tests/lookup/` simulates, its Modelica
//! `assert`s hold (a failed one stops the run, which fails the test) and its values are
//! checked here against the spec's; each invalid twin is refused with its error code.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

fn path(file: &str) -> String {
    format!("tests/lookup/{file}")
}

/// Simulates `model` of `file`; panics with the rendered errors if it does not run to
/// its end.
fn simulate(file: &str, model: &str) -> Results {
    run::try_run(&path(file), Some(model), &SimulateOptions::default())
        .unwrap_or_else(|e| panic!("{model}: {e}"))
        .results
}

/// The error codes `model` of `file` is refused with (flattening, else simulating).
fn refused(file: &str, model: &str) -> Vec<String> {
    run::refused_codes(&path(file), model)
}

fn first_code(file: &str, model: &str) -> String {
    refused(file, model).remove(0)
}

// Item 1: `extends` of local classes (spec 5.6.1), protected classes (spec 4.1).

#[test]
fn extends_of_a_class_declared_in_the_same_class() {
    let r = simulate("LocalClasses.mo", "LocalClasses.ExtendsLocal");
    assert_eq!(r.last("x"), 2.0);
}

#[test]
fn local_two_pin_and_capacitor_side_by_side_discharge_through_the_resistor() {
    let r = simulate("LocalClasses.mo", "LocalClasses.Circuit");
    // v' = -v / (R C) with R C = 1 s: v = exp(-t).
    let (t, v) = (r.column("time"), r.column("c.v"));
    for (t, v) in t.iter().zip(&v) {
        assert!((v - (-t).exp()).abs() < 1e-4, "t = {t}: v = {v}");
    }
    assert_eq!(*t.last().unwrap(), 1.0);
}

#[test]
fn replaceable_local_class_and_its_redeclaration() {
    assert_eq!(
        simulate("LocalClasses.mo", "LocalClasses.Replaceable").last("part.y"),
        1.0
    );
    assert_eq!(
        simulate("LocalClasses.mo", "LocalClasses.Redeclared").last("part.y"),
        5.0
    );
}

#[test]
fn protected_local_class_of_a_base_is_visible_in_the_inheriting_class() {
    let r = simulate("LocalClasses.mo", "LocalClasses.InheritsProtected");
    assert_eq!(r.last("b.z"), 3.0);
}

#[test]
fn protected_class_reached_from_outside_is_refused() {
    assert_eq!(
        first_code("LocalClasses.mo", "LocalClasses.ProtectedFromOutside"),
        "E0422"
    );
}

#[test]
fn a_base_found_only_through_another_extends_is_unknown() {
    // Spec 5.6.1: elements that come in through `extends` are not used to find a base.
    assert_eq!(
        first_code("LocalClasses.mo", "LocalClasses.ExtendsOwnComponentClass"),
        "E0402"
    );
}

// Item 2: a long type extending a predefined type (spec 4.9).

#[test]
fn long_type_extending_real_is_a_real_with_its_attributes() {
    let r = simulate("PredefinedBase.mo", "PredefinedBase.Use");
    // der(theta) = w = 3 from theta(0) = 0.5.
    assert!((r.last("theta") - 3.5).abs() < 1e-6);
    assert_eq!(r.last("l"), 2.0);
    let mut report = Report::new();
    let flat = report
        .flatten(
            &path("PredefinedBase.mo"),
            Some("PredefinedBase.Use"),
            &LibraryOptions::default(),
        )
        .unwrap();
    let text = hydrosim::flat::print(&flat);
    assert!(text.contains("unit = \"rad\""), "{text}");
    assert!(text.contains("quantity = \"Length\""), "{text}");
}

#[test]
fn a_type_extending_real_with_components_is_refused() {
    assert_eq!(
        first_code("PredefinedBase.mo", "PredefinedBase.UseBad"),
        "E0424"
    );
}

// Item 3: conversions (spec 3.7.1, 4.9.5).

#[test]
fn string_and_integer_conversions_give_the_spec_texts() {
    // Each text is checked by an assert in the model: a wrong one stops the run.
    simulate("Conversions.mo", "Conversions.Strings");
}

#[test]
fn a_wrong_expected_text_fails_the_run() {
    // The twin of the test above: the asserts are really evaluated.
    assert_eq!(
        first_code("Conversions.mo", "Conversions.WrongText"),
        "E0535"
    );
}

#[test]
fn integer_of_an_enumeration_parameter_is_its_ordinal() {
    let r = simulate("Conversions.mo", "Conversions.IntegerOfEnum");
    // e = E.three: y = 3 * time.
    assert!((r.last("y") - 3.0).abs() < 1e-12);
}

#[test]
fn conversions_with_wrong_arguments_are_refused() {
    assert_eq!(
        first_code("Conversions.mo", "Conversions.BadArgument"),
        "E0319"
    );
    assert_eq!(
        first_code("Conversions.mo", "Conversions.NotAnEnumeration"),
        "E0423"
    );
    // Valid Modelica that hydrosim does not handle: reported as such.
    assert_eq!(
        first_code("Conversions.mo", "Conversions.NotConstant"),
        "E0405"
    );
}

#[test]
fn assert_messages_with_string_conversions() {
    let r = simulate("Conversions.mo", "Conversions.Messages");
    assert_eq!(r.last("x"), 1.0);
    let mut report = Report::new();
    let options = LibraryOptions::default();
    let model = Some("Conversions.FailingMessage");
    let flat = report
        .flatten(&path("Conversions.mo"), model, &options)
        .unwrap();
    let mut csv = Vec::new();
    let outcome = report
        .simulate(flat, &SimulateOptions::default(), &mut csv)
        .unwrap();
    assert!(outcome.failure.is_some());
    let rendered = report.render();
    // The constant part is computed, the value of the simulation shown as written.
    let message =
        r#"assertion failed: "x = " + String(x, significantDigits = 3) + " for n = " + String(n)"#;
    assert!(rendered.contains(message), "{rendered}");
    assert!(rendered.contains("E0535"), "{rendered}");
}

// Item 6: functions through components and classes (spec 5.3.2).

#[test]
fn functions_called_through_a_component_and_through_classes() {
    let r = simulate("FunctionPaths.mo", "FunctionPaths.Use");
    let t = r.column("time");
    let y1 = r.column("y1");
    let y2 = r.column("y2");
    for i in 0..t.len() {
        assert!((y1[i] - 3.0 * t[i]).abs() < 1e-12);
        assert!((y2[i] - (t[i] + 10.0)).abs() < 1e-12);
    }
    assert_eq!(r.last("y3"), 12.0);
}

#[test]
fn a_function_called_through_an_array_element() {
    let r = simulate("FunctionPaths.mo", "FunctionPaths.ThroughArrayElement");
    assert_eq!(r.last("y"), 12.0);
    // Through the whole array: which element's class is meant is not said.
    assert_eq!(
        first_code("FunctionPaths.mo", "FunctionPaths.ThroughWholeArray"),
        "E0407"
    );
}

#[test]
fn protected_functions_and_components_called_as_functions_are_refused() {
    let file = "FunctionPaths.mo";
    assert_eq!(first_code(file, "FunctionPaths.ProtectedFunction"), "E0422");
    assert_eq!(
        first_code(file, "FunctionPaths.ProtectedClassPath"),
        "E0422"
    );
    assert_eq!(first_code(file, "FunctionPaths.NotAFunction"), "E0425");
}

// Item 4: nested inner/outer (spec 5.4).

#[test]
fn outer_names_resolve_through_several_levels_of_inner() {
    let r = simulate("InnerOuterNested.mo", "InnerOuterNested.Top");
    assert_eq!(r.last("a.ij"), 210.0);
    assert_eq!(r.last("a.b.k"), 210.0);
    assert_eq!(r.last("a.b.aj"), 200.0);
    assert_eq!(r.last("mass.f"), 20.0);
    assert_eq!(r.last("mass.t"), 300.0);
    // `inner Env.Settings settings(n = 3)` comes after `inner A a` in Top, but `a.b` needs
    // its `n` for an array size: the inner is built first.
    let sized: Vec<&String> = r.names.iter().filter(|n| n.starts_with("a.b.u[")).collect();
    assert_eq!(sized, ["a.b.u[1]", "a.b.u[2]", "a.b.u[3]"]);
    assert_eq!(r.last("a.b.u[3]"), 3.0);
    assert_eq!(r.last("a.b.g2"), 20.0);
}

#[test]
fn an_outer_without_its_inner_further_out_gets_a_default_inner() {
    // `outer i` in `a` and in `a.b`, `outer settings` in `a.b`: no inner for them, so one
    // of each outer's class is added at the top with the warning E0473 (spec 5.4), `i`
    // once for both of its outers; no error.
    let mut report = Report::new();
    let target = path("InnerOuterNested.mo");
    let flat = report.flatten(
        &target,
        Some("InnerOuterNested.NoOuterI"),
        &LibraryOptions::default(),
    );
    let rendered = report.render();
    assert!(flat.is_some() && !report.has_errors(), "{rendered}");
    assert_eq!(rendered.matches("warning[E0473]").count(), 2, "{rendered}");
    assert!(rendered.contains("no `inner i`") && rendered.contains("no `inner settings`"));
}

// Item 5: overconstrained connectors on a tree-shaped graph (spec 9.4).

#[test]
fn the_root_and_branches_of_a_tree_of_overdetermined_connectors() {
    let r = simulate("Overconstrained.mo", "Overconstrained.Tree");
    // The source is the definite root; the load's potential root is not taken.
    assert_eq!(r.last("source.isRoot"), 1.0);
    assert_eq!(r.last("load.isRoot"), 0.0);
    // line.a is connected to the root, line.b one branch further.
    assert_eq!(r.last("line.aRooted"), 1.0);
    // theta = w t everywhere (w = 2); V = 10 over R = 1 + 4: i = 2, the load at 8 V.
    for name in ["source.p.theta", "line.b.theta", "load.p.theta"] {
        assert!((r.last(name) - 2.0).abs() < 1e-9, "{name}");
    }
    assert!((r.last("load.p.i") - 2.0).abs() < 1e-9);
    assert!((r.last("load.p.v") - 8.0).abs() < 1e-9);
}

#[test]
fn rooted_follows_the_direction_of_the_root_and_a_lone_potential_root_is_the_root() {
    let r = simulate("Overconstrained.mo", "Overconstrained.Reversed");
    assert_eq!(r.last("line.aRooted"), 0.0);
    let r = simulate("Overconstrained.mo", "Overconstrained.LoadOnly");
    assert_eq!(r.last("load.isRoot"), 1.0);
    // The root branch of the if-equation sets the angle.
    assert_eq!(r.last("load.p.theta"), 0.0);
}

#[test]
fn no_root_and_wrong_operators_are_refused_and_a_loop_is_broken() {
    let file = "Overconstrained.mo";
    // Two definite roots joined by a connect are two spanning trees (spec 9.4.2): the graph
    // is valid (tests/overconstrained.rs has the graphs that are not).
    assert!(!refused(file, "Overconstrained.TwoRoots").contains(&"E0426".to_string()));
    assert_eq!(first_code(file, "Overconstrained.NoRoot"), "E0426");
    assert_eq!(first_code(file, "Overconstrained.NotAnOperator"), "E0402");
    assert_eq!(first_code(file, "Overconstrained.NotAComponent"), "E0423");
    // The loop's connect outside the spanning tree gives equalityConstraint (no equation):
    // two lines of R = 1 in parallel feed the load of R = 4 from V = 10.
    let r = simulate(file, "Overconstrained.Loop");
    assert!((r.last("load.p.i") - 10.0 / 4.5).abs() < 1e-9);
}

// A redeclared component of an extends clause whose modifier reads a parameter declared
// after the extends (SM_PermanentMagnet's `thermalPort(final useDamperCage =
// useDamperCage)`): the extends is instantiated after that parameter.

#[test]
fn a_redeclaration_modifier_reads_a_parameter_declared_after_the_extends() {
    let off = simulate("RedeclaredModifier.mo", "RedeclaredModifier.Machine");
    assert_eq!(off.last("port.magnet"), 3.0);
    assert!(
        !off.names.iter().any(|n| n == "port.cage"),
        "{:?}",
        off.names
    );
    let on = simulate("RedeclaredModifier.mo", "RedeclaredModifier.WithCage");
    assert_eq!(on.last("machine.port.cage"), 2.0);
}
