//! Class extends (spec 7.3.1) and function calls through a component (spec 5.3.2), issue 11:
//! the models of `tests/class_extends/` simulate and their values are checked against the
//! analytic ones (a medium's density completed by `redeclare function extends density`, a
//! decay whose class extends adds an equation and a modifier); each new error (E0470-E0472)
//! has an invalid model refused with it first, snapshotted, and a valid twin accepted.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

fn path(file: &str) -> String {
    format!("tests/class_extends/{file}")
}

/// Simulates `model` of `file` to `stop`; panics with the rendered errors otherwise.
fn simulate(file: &str, model: &str, stop: f64) -> Results {
    run::run_to(&path(file), Some(model), &run::stop_at(stop), stop)
}

/// The oil of `Fluid.mo`: d = rho_ref (1 + (p - p_ref) / K).
fn oil_density(p: f64) -> f64 {
    870.0 * (1.0 + (p - 1e5) / 1.5e9)
}

fn assert_close(what: &str, got: f64, want: f64, relative: f64) {
    assert!(
        (got - want).abs() <= relative * want.abs().max(1.0),
        "{what}: {got}, expected {want}"
    );
}

#[test]
fn a_medium_function_completed_by_class_extends_gives_the_analytic_density() {
    let r = simulate("Fluid.mo", "Fluid.OilTank", 1.0);
    let want = oil_density(2e7);
    assert_close("d = Medium.density(p)", r.last("d"), want, 1e-12);
    // The medium's BaseProperties, completed by `redeclare model extends`: d = density(p).
    assert_close("medium.d", r.last("medium.d"), want, 1e-12);
    assert_close("medium.p", r.last("medium.p"), 2e7, 1e-12);
}

#[test]
fn a_function_called_through_a_component_of_a_class_that_holds_it() {
    let r = simulate("Fluid.mo", "Fluid.Cylinder", 1.0);
    assert_close("oil.density(p)", r.last("d"), oil_density(2e7), 1e-12);
    let (time, ramp) = (r.time(), r.column("d_ramp"));
    assert!(time.len() > 10, "rows: {}", time.len());
    for (t, d) in time.iter().zip(&ramp) {
        assert_close(
            &format!("d_ramp at t = {t}"),
            *d,
            oil_density(2e7 * t),
            1e-12,
        );
    }
}

#[test]
fn a_class_extends_adds_an_equation_and_a_modifier() {
    let r = simulate("Decay.mo", "Decay.Extended", 2.0);
    let time = r.time();
    assert!(time.len() > 10, "rows: {}", time.len());
    for prefix in ["tank", "second"] {
        let x = r.column(&format!("{prefix}.x"));
        let y = r.column(&format!("{prefix}.y"));
        for ((t, x), y) in time.iter().zip(&x).zip(&y) {
            // k = 2 by the class extends' modifier (the base's default is k = 1).
            let exact = (-2.0 * t).exp();
            assert!(
                (x - exact).abs() < 1e-4,
                "{prefix}.x({t}) = {x}, exp(-2t) = {exact}"
            );
            assert_close(&format!("{prefix}.y({t})"), *y, 3.0 * x, 1e-12);
        }
    }
}

#[test]
fn a_class_extends_of_a_class_extends() {
    let r = simulate("Decay.mo", "Decay.Twice", 1.0);
    let exact = (-2.0f64).exp();
    let x = r.last("tank.x");
    assert!(
        (x - exact).abs() < 1e-4,
        "tank.x(1) = {x}, exp(-2) = {exact}"
    );
    assert_close("tank.y", r.last("tank.y"), 3.0 * x, 1e-12);
    assert_close("tank.z", r.last("tank.z"), 4.0 * x, 1e-12);
}

#[test]
fn the_files_check_clean() {
    for file in ["Fluid.mo", "Decay.mo"] {
        let rendered = check_path(std::path::Path::new(&path(file)));
        assert!(rendered.is_empty(), "{file}:\n{rendered}");
    }
}

/// `hydrosim check` of one file: the rendered errors (empty when accepted).
fn check_path(file: &std::path::Path) -> String {
    let mut report = Report::new();
    report.check_file(file, &LibraryOptions::default()).unwrap();
    report.render()
}

/// `hydrosim check` of `text`, with the scratch directory taken out of the paths shown.
fn check(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("hydrosim-classext-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("{name}.mo"));
    std::fs::write(&file, text).unwrap();
    let rendered = check_path(&file);
    let _ = std::fs::remove_dir_all(&dir);
    rendered.replace(&format!("{}/", dir.display()), "")
}

/// `invalid` is refused with `code` first (its rendering snapshotted as `name`), `valid`
/// is accepted.
fn twins(code: &str, name: &str, invalid: &str, valid: &str) {
    let refused = check(&format!("{name}_invalid"), invalid);
    assert!(
        refused.starts_with(&format!("error[{code}]")),
        "{name}: not refused with {code}:\n{refused}"
    );
    insta::assert_snapshot!(name, refused);
    let accepted = check(&format!("{name}_valid"), valid);
    assert!(
        accepted.is_empty(),
        "{name}: the valid twin is refused:\n{accepted}"
    );
}

const BASE: &str = "model A\n  replaceable model B\n    Real x = 1;\n  end B;\n  B b;\nend A;\n";

#[test]
fn e0470_a_class_extends_of_a_name_no_base_holds() {
    let derived = |name: &str| {
        format!(
            "{BASE}model C\n  extends A;\n  redeclare model extends {name}\n    Real y = 2;\n  end {name};\nend C;\n"
        )
    };
    twins("E0470", "no_base", &derived("D"), &derived("B"));
}

#[test]
fn e0470_a_class_extends_in_a_class_without_extends() {
    let invalid =
        "model C\n  redeclare model extends B\n    Real y = 2;\n  end B;\n  B b;\nend C;\n";
    let valid = format!(
        "{BASE}model C\n  extends A;\n  redeclare model extends B\n    Real y = 2;\n  end B;\n  B b2;\nend C;\n"
    );
    twins("E0470", "no_extends", invalid, &valid);
}

#[test]
fn e0471_a_class_extends_of_a_class_not_replaceable() {
    let base = |prefix: &str| {
        format!(
            "model A\n  {prefix}model B\n    Real x = 1;\n  end B;\n  B b;\nend A;\nmodel C\n  extends A;\n  redeclare model extends B\n    Real y = 2;\n  end B;\nend C;\n"
        )
    };
    twins("E0471", "not_replaceable", &base(""), &base("replaceable "));
}

#[test]
fn e0471_a_class_extends_not_replaceable_extended_again() {
    let chain = |prefix: &str| {
        format!(
            "{BASE}model C\n  extends A;\n  redeclare {prefix}model extends B\n    Real y = 2;\n  end B;\nend C;\nmodel D\n  extends C;\n  redeclare model extends B\n    Real z = 3;\n  end B;\nend D;\n"
        )
    };
    twins(
        "E0471",
        "extended_again",
        &chain(""),
        &chain("replaceable "),
    );
}

const MEDIUM: &str = "package P\n  replaceable partial function f\n    input Real u;\n    output Real y;\n  end f;\nend P;\npackage Q\n  extends P;\n  redeclare function extends f\n  algorithm\n    y := 2 * u;\n  end f;\nend Q;\n";

#[test]
fn e0472_a_call_of_a_partial_function() {
    let call = |package: &str| format!("{MEDIUM}model A\n  Real y = {package}.f(time);\nend A;\n");
    twins("E0472", "partial_call", &call("P"), &call("Q"));
}

#[test]
fn e0472_a_medium_never_redeclared() {
    let tank = |modifier: &str| {
        format!(
            "{MEDIUM}model Tank\n  replaceable package Medium = P;\n  Real y = Medium.f(time);\nend Tank;\nmodel Use\n  Tank tank{modifier};\nend Use;\n"
        )
    };
    let refused = check("never_redeclared", &tank(""));
    assert!(refused.starts_with("error[E0472]"), "{refused}");
    let accepted = check("redeclared", &tank("(redeclare package Medium = Q)"));
    // `Tank` alone still calls the partial function; `Use` with Q is clean.
    assert_eq!(accepted.matches("error[").count(), 1, "{accepted}");
    assert!(accepted.contains("error[E0472]"), "{accepted}");
}

#[test]
fn e0472_a_partial_function_called_through_a_component() {
    let holder = "model Props\n  replaceable partial function f\n    input Real u;\n    output Real y;\n  end f;\nend Props;\nmodel Oil\n  extends Props;\n  redeclare function extends f\n  algorithm\n    y := 2 * u;\n  end f;\nend Oil;\n";
    let user =
        |class: &str| format!("{holder}model A\n  {class} oil;\n  Real y = oil.f(time);\nend A;\n");
    twins("E0472", "through_component", &user("Props"), &user("Oil"));
}

#[test]
fn a_function_class_extends_runs_with_the_extended_inputs() {
    let text = format!("{MEDIUM}model A\n  Real y = Q.f(time);\nend A;\n");
    let r = run::try_run_text(&text, "A", &SimulateOptions::default()).unwrap();
    for (t, y) in r.time().iter().zip(r.column("y")) {
        assert_close(&format!("y({t})"), y, 2.0 * t, 1e-12);
    }
}
