//! HydroSim.Sensors: what each sensor reads, the energy meter.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn energy_meter_integrates_p_times_q() {
    let r = simulate("HydroSim.Examples.EnergyOfARamp", 1.0);
    // p = p_T + r t into a laminar throttle to p_T: q = G r t, P = (p_T + r t) G r t,
    // W(t) = G (p_T r t^2/2 + r^2 t^3/3).
    let (g, rate, p_t) = (1.0 / 60000.0 / 100e5, 100e5, 1e5);
    let w = |t: f64| g * (p_t * rate * t * t / 2.0 + rate * rate * t.powi(3) / 3.0);
    for t in [0.25, 0.5, 1.0] {
        let got = r.at("meter.W", t);
        assert!(rel(got, w(t)) < 1e-6, "W({t}) = {got}, analytic {}", w(t));
    }
    let p_end = (p_t + rate) * g * rate;
    assert!(rel(r.last("power.P"), p_end) < 1e-9);
}

#[test]
fn sensors_read_flow_pressure_power_position_velocity_and_force() {
    let r = simulate("HydroSim.Examples.SensorCheck", 0.2);
    let (g, p_s, p_t) = (1.0 / 60000.0 / 10e5, 50e5, 1e5);
    let q = g * (p_s - p_t);
    assert!(rel(r.last("flowMeter.q_out"), q) < 1e-12);
    assert!(rel(r.last("dp.dp"), p_s - p_t) < 1e-12);
    assert!(rel(r.last("p_in.p"), p_s) < 1e-12);
    assert!(rel(r.last("power.P"), p_s * q) < 1e-12);
    // Mass on a spring from s = 10 mm at rest: s = 0.01 cos(w t), v = -0.01 w sin(w t),
    // w = sqrt(c/m) = 100 rad/s; the force sensor reads the cut force -c s.
    let (t, s, v, f) = (
        r.time(),
        r.column("position.s"),
        r.column("velocity.v"),
        r.column("force.f"),
    );
    for i in 0..t.len() {
        assert!(
            (s[i] - 0.01 * (100.0 * t[i]).cos()).abs() < 1e-6,
            "s({})",
            t[i]
        );
        assert!((v[i] + (100.0 * t[i]).sin()).abs() < 1e-4, "v({})", t[i]);
        assert!((f[i] + 1e4 * s[i]).abs() < 1e-9, "f({})", t[i]);
    }
}
