//! HydroSim.PumpsMotors: pumps and motors on a rotating inertia.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn a_torque_accelerates_the_inertia_and_a_held_motor_takes_no_flow_and_gives_its_stall_torque() {
    let r = simulate("HydroSim.Examples.TorqueAndHeldMotor", 1.0);
    // J w' = tau: w = (2/0.01) t, phi = 100 t^2.
    for t in [0.5, 1.0] {
        assert!(rel(r.at("flywheel.w", t), 200.0 * t) < 1e-9);
        assert!(rel(r.at("flywheel.phi", t), 100.0 * t * t) < 1e-9);
    }
    // Held shaft: w = 0, so q = D w/eta_v = 0; the housing takes eta_hm D (p_A - p_B).
    let stall = 0.85 * 10e-6 / (2.0 * PI) * 100e5;
    assert!(r.column("motor.q").iter().all(|&q| q == 0.0));
    assert!(rel(r.last("motor.tau"), stall) < 1e-12);
    assert!(
        rel(r.last("brake.flange.tau"), stall) < 1e-12,
        "{}",
        r.last("brake.flange.tau")
    );
}

#[test]
fn pump_delivers_displacement_times_speed_times_efficiency_and_the_motor_accelerates() {
    let r = simulate("HydroSim.Examples.PumpAndMotor", 1.0);
    let d = 10e-6 / (2.0 * PI);
    let w = 1500.0 * 2.0 * PI / 60.0;
    let dp = 99e5;
    let q_want = 0.95 * d * w;
    assert!(
        rel(r.last("pump.q"), q_want) < 1e-12,
        "pump q = {}, eta_v D w = {q_want}",
        r.last("pump.q")
    );
    // The supply takes the flows of both pumps (the second one turns at 100 rad/s).
    let q_both = q_want + 0.95 * d * 100.0;
    assert!(rel(r.last("supply.port.q"), q_both) < 1e-12);
    let tau_want = d * dp / 0.9;
    assert!(
        rel(r.last("pump.tau"), tau_want) < 1e-12,
        "pump torque {}, D dp / eta_hm = {tau_want}",
        r.last("pump.tau")
    );
    // Motor on J = 0.1: w(t) = eta_hm D dp t / J, q = D w / eta_v.
    let w_motor = 0.85 * d * dp * 1.0 / 0.1;
    assert!(
        rel(r.last("inertia.w"), w_motor) < 1e-6,
        "motor speed {}, {w_motor}",
        r.last("inertia.w")
    );
    assert!(rel(r.last("motor.q"), d * w_motor / 0.9) < 1e-6);
    // Variable motor at e = 0.5: w = eta_hm e D dp t / J, q = e D w / eta_v.
    let w_var = 0.85 * 0.5 * d * dp * 1.0 / 0.1;
    assert!(
        rel(r.last("inertia2.w"), w_var) < 1e-6,
        "variable motor speed {}, {w_var}",
        r.last("inertia2.w")
    );
    assert!(rel(r.last("variableMotor.q"), 0.5 * d * w_var / 0.9) < 1e-6);
    // Pump driven through a speed signal of 100 rad/s.
    assert!(rel(r.last("pump2.q"), 0.95 * d * 100.0) < 1e-12);
    assert!(rel(r.last("pump2.w"), 100.0) < 1e-12);
}
