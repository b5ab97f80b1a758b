//! Functions of a medium package called through the package of a model (issue 11): a
//! `redeclare function extends density` takes the inputs and outputs of the `density` it
//! extends, and a function written in the base package, called as `Gas.f`, reads `Gas`'s
//! constants (spec 5.3: an inherited element is looked up in the class that inherits it;
//! `Gas extends Base(R = 287)`). Values against the formulas by hand: `d = p / (R T)`.

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

fn simulate(model: &str) -> Results {
    run::try_run(
        "tests/media/CalledThroughPackage.mo",
        Some(model),
        &run::stop_at(1.0),
    )
    .unwrap_or_else(|e| panic!("{model}: {e}"))
    .results
}

fn close(actual: f64, expected: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= 1e-12 * expected.abs().max(1.0),
        "{what}: {actual}, expected {expected}"
    );
}

#[test]
fn a_redeclared_function_extends_takes_the_inputs_of_the_function_it_extends() {
    let r = simulate("CalledThroughPackage.Calls");
    let (p, d) = (r.column("s.p"), r.column("d"));
    assert!(!p.is_empty());
    for (p, d) in p.iter().zip(&d) {
        close(*d, p / (287.0 * 300.0), "Gas.density");
    }
}

#[test]
fn a_function_inherited_by_a_package_reads_that_packages_constants() {
    let r = simulate("CalledThroughPackage.Calls");
    for (p, y) in r.column("s.p").iter().zip(&r.column("pR")) {
        close(*y, p * 287.0, "Gas.pressureTimesR (inlined, record input)");
    }
    close(r.last("gasScaled"), 2.0 * 287.0, "Gas.scaled");
    close(r.last("otherScaled"), 2.0 * 5.0, "Other.scaled");
    close(r.last("baseScaled"), 2.0, "Base.scaled");
}

#[test]
fn a_redeclared_medium_package_gives_its_functions_and_constants() {
    let r = simulate("CalledThroughPackage.UsesReplaced");
    close(r.last("gas.d"), 2e5 / (287.0 * 350.0), "gas.d");
    close(r.last("gas.y"), 287.0, "Gas.scaled(time) at t = 1");
}

#[test]
fn a_callee_called_by_a_simple_name_reads_the_package_the_call_went_through() {
    let r = simulate("CalledThroughPackage.TwiceThroughGas");
    close(r.last("y"), 2.0 * 287.0, "Gas.twice(1) = 2 Gas.scaled(1)");
}

#[test]
fn a_callee_reached_through_two_packages_with_different_constants_is_refused() {
    // `twice` is one flat function for both packages, and its callee `scaled` is found by
    // its full name at run time: one of Gas's or Other's R would be read by both calls.
    let err = run::try_run(
        "tests/media/CalledThroughPackage.mo",
        Some("CalledThroughPackage.TwiceThroughTwo"),
        &run::stop_at(1.0),
    )
    .err()
    .expect("refused");
    assert!(
        err.contains("E0405") && err.contains("two packages"),
        "{err}"
    );
}
