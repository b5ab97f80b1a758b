//! inner/outer (spec 5.4), issue 11: an `outer` without `inner` whose class can be
//! instantiated gets one of its class at the top of the model, with a warning (E0473) that
//! is rendered and does not refuse the model; `inner` enumerations and arrays fit their
//! `outer`s. The values are checked against what the declarations give.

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
