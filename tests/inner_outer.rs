//! inner/outer (spec 5.4), issue 11: an `outer` without `inner` whose class can be
//! instantiated gets one of its class at the top of the model, with a warning (E0473) that
//! is rendered and does not refuse the model; `inner` enumerations and arrays fit their
//! `outer`s. An `inner outer` component is the inner for the components below it and an
//! outer to the enclosing inner, which the names written beside it reach; a `connect` of a
//! connector of an outer component joins the inner's. The values are checked against what
//! the declarations give.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::LibraryOptions;

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;

const FILE: &str = "tests/inner_outer/InnerOuter.mo";

#[test]
fn inner_enumerations_and_arrays_fit_their_outers() {
    let r = run::run_to(FILE, Some("InnerOuter.Declared"), &run::stop_at(1.0), 1.0);
    assert_eq!(r.last("u.y"), 10.0 * 2.0 + 2.0);
}

#[test]
fn a_missing_inner_gets_the_outer_class_at_the_top() {
    let r = run::run_to(FILE, Some("InnerOuter.DefaultEnv"), &run::stop_at(1.0), 1.0);
    // One default `env` at the top, with Env's default g = 9.81, for both users.
    assert_eq!(r.last("u.y"), 9.81 + 3.0);
    assert_eq!(r.last("v.y"), 9.81 + 3.0);
}

/// `hydrosim check` of `text`: the rendered diagnostics and whether any is an error.
fn check(name: &str, text: &str) -> (String, bool) {
    let dir = std::env::temp_dir().join(format!("hydrosim-io-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("{name}.mo"));
    std::fs::write(&file, text).unwrap();
    let mut report = Report::new();
    report
        .check_file(&file, &LibraryOptions::default())
        .unwrap();
    let rendered = report.render().replace(&format!("{}/", dir.display()), "");
    let _ = std::fs::remove_dir_all(&dir);
    (rendered, report.has_errors())
}

#[test]
fn the_default_inner_is_a_warning_not_an_error() {
    let text = "model Env\n  parameter Real g = 9.81;\nend Env;\nmodel User\n  outer Env env;\n  Real y = env.g;\nend User;\n";
    let (rendered, errors) = check("default_inner", text);
    assert!(!errors, "refused:\n{rendered}");
    assert!(rendered.starts_with("warning[E0473]"), "{rendered}");
    insta::assert_snapshot!("default_inner_warning", rendered);
}

#[test]
fn an_outer_of_a_partial_class_without_inner_stays_an_error() {
    let text = "partial model Env\n  parameter Real g = 9.81;\nend Env;\nmodel User\n  outer Env env;\n  Real y = env.g;\nend User;\n";
    let (rendered, errors) = check("partial_outer", text);
    assert!(errors, "accepted:\n{rendered}");
    assert!(rendered.starts_with("error[E0419]"), "{rendered}");
}

#[test]
fn a_declared_inner_gives_no_warning() {
    let text = "model Env\n  parameter Real g = 9.81;\nend Env;\nmodel User\n  outer Env env;\n  Real y = env.g;\nend User;\nmodel Top\n  inner Env env(g = 3);\n  User u;\nend Top;\n";
    let (rendered, _) = check("declared_inner", text);
    // `User` alone has the warning; `Top` adds nothing.
    assert_eq!(rendered.matches("warning[E0473]").count(), 1, "{rendered}");
    assert!(!rendered.contains("error["), "{rendered}");
}

const HIERARCHY: &str = "tests/inner_outer/Hierarchy.mo";

#[test]
fn an_inner_outer_passes_the_outer_on_and_is_the_inner_below() {
    let r = run::run_to(HIERARCHY, Some("Hierarchy.Stages"), &run::stop_at(1.0), 1.0);
    // The top env has g = 3; each stage's inner part has g = 2 * (its outer part's g).
    assert_eq!(r.last("top.y"), 3.0);
    assert_eq!(r.last("stage.own"), 3.0);
    assert_eq!(r.last("stage.leaf.y"), 6.0);
    assert_eq!(r.last("stage.sub.own"), 6.0);
    assert_eq!(r.last("stage.sub.leaf.y"), 12.0);
}

#[test]
fn an_inner_outer_without_enclosing_inner_gets_a_default_one() {
    let text = std::fs::read_to_string(HIERARCHY).unwrap();
    let r = run::run_to(
        HIERARCHY,
        Some("Hierarchy.WithoutInner"),
        &run::stop_at(1.0),
        1.0,
    );
    // The default env at the top has Env's g = 1; the stage's inner part twice that.
    assert_eq!(r.last("stage.own"), 1.0);
    assert_eq!(r.last("stage.leaf.y"), 2.0);
    let (rendered, errors) = check("without_inner", &text);
    assert!(!errors, "refused:\n{rendered}");
    assert!(rendered.contains("warning[E0473]"), "{rendered}");
}

#[test]
fn a_connect_through_an_outer_joins_the_inner_connector() {
    let r = run::run_to(HIERARCHY, Some("Hierarchy.Loads"), &run::stop_at(1.0), 1.0);
    // One connection set: the supply's pin and both resistors' pins, all inside.
    assert_eq!(r.last("a.r.p.v"), 10.0);
    assert_eq!(r.last("b.r.p.v"), 10.0);
    assert_eq!(r.last("supply.delivered"), 10.0 / 5.0 + 10.0 / 10.0);
}

#[test]
fn a_connect_below_an_inner_outer_joins_its_inner_part() {
    let r = run::run_to(
        HIERARCHY,
        Some("Hierarchy.StagedLoads"),
        &run::stop_at(1.0),
        1.0,
    );
    assert_eq!(r.last("supply.delivered"), 10.0 / 10.0);
    assert_eq!(r.last("rack.supply.delivered"), 10.0 / 2.0);
}

#[test]
fn an_inner_outer_at_the_top_is_an_inner_with_a_warning() {
    let text = "model Stage\n  model Env\n    parameter Real g = 9.81;\n  end Env;\n  inner outer Env env(g = 3);\n  Real y = env.g;\nend Stage;\n";
    let (rendered, errors) = check("inner_outer_top", text);
    assert!(!errors, "refused:\n{rendered}");
    assert!(rendered.starts_with("warning[E0428]"), "{rendered}");
    let r = run::try_run_text(text, "Stage", &run::stop_at(1.0)).unwrap();
    assert_eq!(r.last("y"), 3.0);
}

#[test]
fn a_connect_of_an_outer_connector_is_refused() {
    let text = "connector Pin\n  Real v;\n  flow Real i;\nend Pin;\nmodel R\n  Pin p;\nequation\n  p.i = p.v;\nend R;\nmodel Load\n  outer Pin gnd;\n  R r;\nequation\n  connect(r.p, gnd);\nend Load;\nmodel Top\n  inner Pin gnd;\n  Load a;\nequation\n  gnd.v = 1;\nend Top;\n";
    let (rendered, errors) = check("outer_connector", text);
    assert!(errors, "accepted:\n{rendered}");
    assert!(
        rendered.contains("error[E0405]: not supported yet: `connect` of an `outer` connector"),
        "{rendered}"
    );
}
