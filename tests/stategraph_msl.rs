//! Modelica.StateGraph of the Modelica Standard Library (issue 11), whose steps reach their
//! `stateGraphRoot` through `outer`, and whose composite steps hold an `inner outer` one
//! (spec 5.4). Every example runs to its StopTime; FirstExample's step sequence and the
//! times its transitions fire are those its documentation gives. Skips with a message when
//! `MODELICAPATH` lacks the library.

use std::path::Path;
use std::process::Command;

#[path = "common/binary.rs"]
mod binary;
use binary::msl_root;

#[path = "common/results.rs"]
mod results;
use results::Results;

const METHODS: [&str; 3] = ["bdf", "esdirk34", "tr-bdf2"];

/// `hydrosim simulate CLASS` with `extra` arguments: its results; fails on an error.
fn simulate(root: &Path, class: &str, extra: &[&str]) -> Results {
    let out = Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args([&["simulate", class][..], extra].concat())
        .env("MODELICAPATH", root)
        .output()
        .expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{class} {extra:?} failed:\n{stderr}");
    assert!(!stderr.contains("warning["), "{class}: {stderr}");
    Results::from_csv(&String::from_utf8_lossy(&out.stdout))
}

/// The times at which Boolean column `name` changes value.
fn switch_times(r: &Results, name: &str) -> Vec<f64> {
    let rows: Vec<(f64, f64)> = r.time().into_iter().zip(r.column(name)).collect();
    rows.windows(2)
        .filter(|w| w[0].1 != w[1].1)
        .map(|w| w[1].0)
        .collect()
}

#[test]
fn first_example_alternates_its_two_steps_every_wait_time() {
    let Some(root) = msl_root() else { return };
    let class = "Modelica.StateGraph.Examples.FirstExample";
    let vars = "initialStep.active,step.active,stateGraphRoot.activeSteps";
    for method in METHODS {
        let r = simulate(&root, class, &["--method", method, "--vars", vars]);
        assert_eq!(*r.time().last().unwrap(), 5.5, "{method}");
        // initialStep is active at the start; transition1 (waitTime = 1) fires 1 s after it
        // became active, making `step` active; transition2 (waitTime = 1) fires 1 s later,
        // back to initialStep: switches at 1, 2, 3, 4, 5 within StopTime = 5.5.
        assert_eq!(r.column("initialStep.active")[0], 1.0, "{method}");
        assert_eq!(r.column("step.active")[0], 0.0, "{method}");
        let expected = [1.0, 2.0, 3.0, 4.0, 5.0];
        for name in ["initialStep.active", "step.active"] {
            let times = switch_times(&r, name);
            assert_eq!(times.len(), expected.len(), "{method} {name}: {times:?}");
            for (t, want) in times.iter().zip(expected) {
                assert!((t - want).abs() < 1e-9, "{method} {name}: {times:?}");
            }
        }
        // Exactly one step active at every row: the root counts the steps through the
        // flows of the connection set the steps' `outer stateGraphRoot` joins.
        let active = r.column("stateGraphRoot.activeSteps");
        assert!(active.iter().all(|&n| n == 1.0), "{method}: {active:?}");
        let both = (r.column("initialStep.active").iter())
            .zip(r.column("step.active"))
            .all(|(a, b)| a + b == 1.0);
        assert!(both, "{method}");
    }
}

#[test]
fn every_stategraph_example_runs_to_its_stop_time() {
    let Some(root) = msl_root() else { return };
    let examples = [
        ("FirstExample", 5.5),
        ("FirstExample_Variant2", 5.5),
        ("FirstExample_Variant3", 5.5),
        ("ExecutionPaths", 15.5),
        ("ShowCompositeStep", 15.0),
        ("ShowExceptions", 20.0),
        ("ControlledTanks", 100.0),
    ];
    for (name, stop) in examples {
        let class = format!("Modelica.StateGraph.Examples.{name}");
        let r = simulate(&root, &class, &["--vars", "stateGraphRoot.activeSteps"]);
        assert_eq!(*r.time().last().unwrap(), stop, "{class}");
        // A StateGraph always has at least one active step.
        let active = r.column("stateGraphRoot.activeSteps");
        assert!(active.iter().all(|&n| n >= 1.0), "{class}: {active:?}");
    }
}
