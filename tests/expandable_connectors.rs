//! Expandable connectors (spec 9.1.3) with the models of `tests/expandable/`: signals
//! through the declared elements of a bus, a connector with a flow carried in a bus, an
//! expandable connector declaring a flow (E0467), elements added by `connect`
//! (augmentation: scalars, arrays, through bus-to-bus connects and sub-buses, read by other
//! components), the causality an element takes from what it is connected to (two parts
//! driving one element: E0454) and an element read that nothing adds (E0427). Values are
//! computed by hand. Runs the `hydrosim` binary as a user would.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

const BUSES: &str = "tests/expandable/Buses.mo";

fn simulate(model: &str) -> Results {
    let run = hydrosim(&["simulate", BUSES, "--model", model, "--stop", "1"]);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    Results::from_csv(&run.stdout)
}

fn follows(r: &Results, column: &str, exact: impl Fn(f64) -> f64) {
    let times = r.time();
    assert!(times.len() >= 3, "{column}: too few rows");
    for (t, x) in times.into_iter().zip(r.column(column)) {
        let e = exact(t);
        assert!(
            (x - e).abs() <= 1e-12 * e.abs().max(1.0),
            "{column} at {t}: {x}, not {e}"
        );
    }
}

/// The rendered errors of `hydrosim flatten` on `model`, which must have exactly `code`.
fn refusal(model: &str, code: &str) -> String {
    let run = hydrosim(&["flatten", BUSES, "--model", model]);
    assert!(!run.ok, "{model} was accepted:\n{}", run.stdout);
    assert_eq!(error_codes(&run.stderr), vec![code], "{}", run.stderr);
    run.stderr
}

#[test]
fn signals_pass_through_the_declared_elements_of_a_bus() {
    let r = simulate("Buses.Declared");
    follows(&r, "bus.speed", |t| 2.0 * t);
    follows(&r, "gain.u", |t| 2.0 * t);
    follows(&r, "bus.torque", |t| 6.0 * t);
}

#[test]
fn a_declared_element_nothing_reaches_is_not_present() {
    // spec 9.1.3: `bus.torque` is only potentially present; without it the model balances.
    let r = simulate("Buses.Unused");
    follows(&r, "gain.y", |t| 6.0 * t);
    let run = hydrosim(&["flatten", BUSES, "--model", "Buses.Unused"]);
    assert!(run.ok, "{}", run.stderr);
    assert!(run.stdout.contains("'bus.speed'"), "{}", run.stdout);
    assert!(!run.stdout.contains("torque"), "{}", run.stdout);
}

#[test]
fn a_connector_carried_in_a_bus_keeps_its_flow_sum() {
    // r1 to 10 V and r2 to 0 V, both 2 ohm, meet at the bus pin: 5 V, 2.5 A through both.
    let r = simulate("Buses.Powered");
    follows(&r, "bus.pin.v", |_| 5.0);
    follows(&r, "r2.p.i", |_| 2.5);
    follows(&r, "r1.p.i", |_| -2.5);
}

#[test]
fn an_expandable_connector_declares_no_flow() {
    insta::assert_snapshot!("flow_in_expandable", refusal("Buses.WithFlow", "E0467"));
}

#[test]
fn an_element_added_by_connect_carries_its_signal() {
    // sensor.y = 2t reaches gain.u through the added bus.extra: gain.y = 6t.
    let r = simulate("Buses.Augmented");
    follows(&r, "bus.extra", |t| 2.0 * t);
    follows(&r, "gain.y", |t| 6.0 * t);
}

#[test]
fn an_added_element_is_read_by_another_component() {
    // reader.bus is connected to bus, so it has bus.extra too: z = 5 * 2t.
    let r = simulate("Buses.ReadElsewhere");
    follows(&r, "reader.z", |t| 10.0 * t);
    follows(&r, "reader.bus.extra", |t| 2.0 * t);
}

#[test]
fn an_added_array_takes_the_sizes_of_what_it_is_connected_to() {
    // bus.arr = {t, 2t, 3t}; z = arr[2] + arr[3] = 5t.
    let r = simulate("Buses.AddedArray");
    follows(&r, "reader.z", |t| 5.0 * t);
    follows(&r, "bus.arr[1]", |t| t);
}

#[test]
fn a_subscripted_addition_makes_an_array() {
    let r = simulate("Buses.AddedIndexed");
    follows(&r, "gain.y", |t| 6.0 * t);
    let run = hydrosim(&["flatten", BUSES, "--model", "Buses.AddedIndexed"]);
    assert!(run.ok, "{}", run.stderr);
    assert!(run.stdout.contains("'bus.v[2]'"), "{}", run.stdout);
    assert!(!run.stdout.contains("'bus.v[1]'"), "{}", run.stdout);
}

#[test]
fn a_bus_to_bus_connect_augments_both() {
    // x is added to b1 by the sensor and read from b2 by the gain; the declared speed and
    // torque of both buses are reached by nothing but each other: not present.
    let r = simulate("Buses.BusToBus");
    follows(&r, "gain.y", |t| 6.0 * t);
    follows(&r, "b2.x", |t| 2.0 * t);
    let run = hydrosim(&["flatten", BUSES, "--model", "Buses.BusToBus"]);
    assert!(run.ok, "{}", run.stderr);
    assert!(!run.stdout.contains("speed"), "{}", run.stdout);
}

#[test]
fn a_connect_adds_to_a_sub_bus() {
    let r = simulate("Buses.Nested");
    follows(&r, "bus.sub.extra", |t| 2.0 * t);
    follows(&r, "gain.y", |t| 6.0 * t);
}

#[test]
fn an_element_read_that_no_connect_adds_is_refused() {
    let text = refusal("Buses.ReadMissing", "E0427");
    assert!(text.contains("bus.nothing"), "{text}");
    insta::assert_snapshot!("element_not_in_expandable", text);
}

#[test]
fn a_bus_element_takes_the_causality_of_what_it_is_connected_to() {
    // driver.bus.cmd is fed by the driver's sensor (an output), consumer.bus.cmd feeds
    // the consumer's gain (an input): joined, the gain gets 3 * 2t.
    let r = simulate("Buses.Deduced");
    follows(&r, "consumer.gain.y", |t| 6.0 * t);
    follows(&r, "consumer.bus.cmd", |t| 2.0 * t);
}

#[test]
fn two_parts_driving_one_bus_element_are_two_sources() {
    let text = refusal("Buses.TwoDrivers", "E0454");
    assert!(
        text.contains("d1.bus.cmd") && text.contains("d2.bus.cmd"),
        "{text}"
    );
}
