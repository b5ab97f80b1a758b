//! Examples of the Modelica Standard Library that failed in the 93-example list on the
//! numerics of Newton's method (issue 11), simulated by the `hydrosim` binary and
//! checked against the physics. The library is found through `MODELICAPATH`; the tests
//! skip with a message without it.

#[path = "common/binary.rs"]
mod binary;
use binary::msl_simulate_csv;

#[path = "common/results.rs"]
mod results;
use results::Results;

#[test]
fn a_lossy_gear_and_a_bearing_both_stuck_at_the_start_run_and_never_make_power() {
    let class = "Modelica.Mechanics.Rotational.Examples.LossyGearDemo2";
    // Both friction elements stuck at t = 0: the torque between them is not determined
    // (a singular loop, solved by its least-norm step); it was E0533 'Newton did not
    // converge (residual 1)' at t = 0.
    let Some(csv) = msl_simulate_csv(class, "PowerLoss,Inertia1.w,Inertia2.w") else {
        return;
    };
    let r = Results::from_csv(&csv);
    let time = r.time();
    assert_eq!(time.last().copied(), Some(0.5), "runs to its StopTime");
    // The gear of ratio 2 ties the speeds; its losses are never negative (it makes no
    // power), up to the rounding of the products of torques and speeds.
    let (w1, w2) = (r.column("Inertia1.w"), r.column("Inertia2.w"));
    for (k, loss) in r.column("PowerLoss").into_iter().enumerate() {
        let t = time[k];
        assert!(loss >= -1e-9, "PowerLoss({t}) = {loss} < 0");
        assert!((w1[k] - 2.0 * w2[k]).abs() <= 1e-9, "w1 != 2 w2 at {t}");
    }
    assert_eq!((w1[0], w2[0]), (0.0, 0.0), "both start at rest");
    // It moves: the driving torque overcomes the friction at some point.
    assert!(w1.iter().any(|w| w.abs() > 1e-3), "never moves");
}

/// The heat capacitor of a NOR gate example: its temperature rise against the heat its two
/// thermal conductors bring (`C dT = (TC1.Q_flow + TC2.Q_flow) dt`), integrated by the
/// trapezoidal rule over the output grid.
fn nor_gate_heats_its_capacitor_by_the_heat_it_receives(class: &str) {
    let Some(csv) = msl_simulate_csv(class, "HeatCapacitor1.T,TC1.Q_flow,TC2.Q_flow") else {
        return;
    };
    let r = Results::from_csv(&csv);
    let time = r.time();
    assert_eq!(
        time.last().copied(),
        Some(200.0),
        "{class} runs to its StopTime"
    );
    let temperature = r.column("HeatCapacitor1.T");
    let q: Vec<f64> = (r.column("TC1.Q_flow").iter())
        .zip(r.column("TC2.Q_flow"))
        .map(|(a, b)| a + b)
        .collect();
    let heat: f64 = (1..time.len())
        .map(|k| 0.5 * (q[k] + q[k - 1]) * (time[k] - time[k - 1]))
        .sum();
    let rise = temperature.last().unwrap() - temperature[0];
    // C = 0.1 J/K. The grid (0.4 s) resolves the heat pulses (5 s ramps) to well under 1%.
    let from_heat = heat / 0.1;
    assert!(
        rise > 1.0,
        "{class}: the transistors do not heat it ({rise} K)"
    );
    assert!(
        (rise - from_heat).abs() <= 0.01 * rise,
        "{class}: rise {rise} K, heat received / C {from_heat} K"
    );
}

#[test]
fn the_npn_nor_gate_runs_past_its_trial_steps_that_fail_and_keeps_its_energy_balance() {
    // E0533 at t = 3.7 before: a trial step too long failed the loop's Newton and left its
    // last iterate where the shorter retry started.
    nor_gate_heats_its_capacitor_by_the_heat_it_receives(
        "Modelica.Electrical.Analog.Examples.HeatingNPN_NORGate",
    );
}

#[test]
fn the_pnp_nor_gate_runs_past_its_trial_steps_that_fail_and_keeps_its_energy_balance() {
    // E0533 at t = 79.9 before.
    nor_gate_heats_its_capacitor_by_the_heat_it_receives(
        "Modelica.Electrical.Analog.Examples.HeatingPNP_NORGate",
    );
}
