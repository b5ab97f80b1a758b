//! Overconstrained connection graphs with loops (spec 9.4.2): the models in
//! `tests/overconstrained/` are small phasor circuits in the style of
//! Modelica.Electrical.QuasiStatic; their currents are checked against the analytic complex
//! phasor solution, and the graphs that have no spanning tree are refused with E0426.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

fn path(file: &str) -> String {
    format!("tests/overconstrained/{file}")
}

fn simulate(file: &str, model: &str) -> Results {
    run::try_run(&path(file), Some(model), &SimulateOptions::default())
        .unwrap_or_else(|e| panic!("{model}: {e}"))
        .results
}

fn refused(file: &str, model: &str) -> Vec<String> {
    run::refused_codes(&path(file), model)
}

/// `a` within 1e-9 of `b`, with the name in the message.
fn near(r: &Results, name: &str, expected: f64) {
    let got = r.last(name);
    assert!(
        (got - expected).abs() < 1e-9,
        "{name}: {got}, expected {expected}"
    );
}

#[test]
fn a_ring_of_three_impedances_has_the_phasor_currents_of_its_loops() {
    let r = simulate("Phasors.mo", "Phasors.Ring");
    // V = 1, w = 1: Z1 = 1, Z2 = j, Z3 = -2j. Z2 || Z3 = 2j, I = 1 / (1 + 2j) = 0.2 - 0.4j,
    // Va = I 2j = 0.8 + 0.4j, I2 = Va / j = 0.4 - 0.8j, I3 = Va / (-2j) = -0.2 + 0.4j.
    near(&r, "z1.ir", 0.2);
    near(&r, "z1.ii", -0.4);
    near(&r, "z2.ir", 0.4);
    near(&r, "z2.ii", -0.8);
    // z3 is connected reversed (its n at the node a): its current is -I3.
    near(&r, "z3.ir", 0.2);
    near(&r, "z3.ii", -0.4);
    near(&r, "z2.p.vr", 0.8);
    near(&r, "z2.p.vi", 0.4);
    // The source's definite root is taken, the ground's potential root is not.
    assert_eq!(r.last("source.isRoot"), 1.0);
    assert_eq!(r.last("ground.isRoot"), 0.0);
    // The source's pin p is the root; z1's p is one connect from it.
    assert_eq!(r.last("source.pRooted"), 1.0);
    assert_eq!(r.last("z1.pRooted"), 1.0);
    // The reference angle is the source's, everywhere: w t at t = 1.
    for name in [
        "z1.n.reference.gamma",
        "z2.p.reference.gamma",
        "z3.n.reference.gamma",
    ] {
        near(&r, name, 1.0);
    }
    near(&r, "z3.omega", 1.0);
}

#[test]
fn a_ring_without_a_definite_root_takes_the_potential_root() {
    let r = simulate("Phasors.mo", "Phasors.RingNoRoot");
    assert_eq!(r.last("ground.isRoot"), 1.0);
    near(&r, "z1.p.reference.gamma", 0.0);
    near(&r, "z2.n.reference.gamma", 0.0);
}

#[test]
fn connects_to_a_disabled_conditional_component_leave_the_graph() {
    // One loop: I = V / R = 1 / 2.
    let r = simulate("Phasors.mo", "Phasors.Conditional");
    near(&r, "z1.ir", 0.5);
    near(&r, "source.ir", -0.5);
    // With the extra resistor (R = 1) in parallel: two loops, I = 1/2 + 1.
    let r = simulate("Phasors.mo", "Phasors.ConditionalOn");
    near(&r, "extra.ir", 1.0);
    near(&r, "source.ir", -1.5);
}

#[test]
fn a_plug_of_three_pins_branched_in_a_for_equation_feeds_a_star() {
    let r = simulate("Plugs.mo", "Plugs.Star");
    // V_k = 2 (cos, sin)(-2 pi (k - 1) / 3) over R = 1, 2, 4.
    let s3 = 3f64.sqrt();
    for (k, (re, im)) in [(2.0, 0.0), (-0.5, -s3 / 2.0), (-0.25, s3 / 4.0)]
        .into_iter()
        .enumerate()
    {
        near(&r, &format!("r[{}].p.ir", k + 1), re);
        near(&r, &format!("r[{}].p.ii", k + 1), im);
    }
    // The reference reaches every phase of every resistor through the plug's branches.
    near(&r, "r[3].n.reference.gamma", 1.0);
    near(&r, "ground.pin.reference.gamma", 1.0);
}

#[test]
fn graphs_without_a_spanning_tree_are_refused() {
    // Two definite roots joined by a branch, a loop of branches, a closed set with no root.
    for model in ["DoubleRootCircuit", "BranchLoopCircuit", "Closed"] {
        let codes = refused("Phasors.mo", &format!("Phasors.{model}"));
        assert!(codes.contains(&"E0426".to_string()), "{model}: {codes:?}");
    }
}

#[test]
fn a_component_alone_is_balanced_with_its_rootless_tree_rooted_from_outside() {
    // A two-pin's reference angles form a spanning tree without a root, which a model using
    // it roots: the balance counts that tree's record as given (spec 4.8), so the component
    // is balanced and no E0426 is raised for a set that reaches its own connectors.
    for model in ["Resistor", "Inductor", "Capacitor", "Source", "Ground"] {
        let mut report = Report::new();
        let class = format!("Phasors.{model}");
        let flat = report.flatten(
            &path("Phasors.mo"),
            Some(&class),
            &LibraryOptions::default(),
        );
        assert!(
            flat.is_some() && !report.has_errors(),
            "{model}: {}",
            report.render()
        );
    }
}
