//! HydroSim.Cylinders: force balance, metering, end stops, cushions, leakage and
//! stiffness.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn cylinder_lifts_the_load_at_the_force_balance_velocity_and_rests_on_the_end_stop() {
    let r = simulate("HydroSim.Examples.CylinderLift", 3.0);
    let (a1, a2) = areas();
    let (m, g, d_v, p_s, stroke, c_stop) = (20.0, 9.81, 200.0, 100e5, 0.2, 1e8);
    let k = 2.0 / 60000.0 / 5e5f64.sqrt();
    // Steady lift: p_A A_1 = p_S A_2 + m g + d v (force balance) and A_1 v = K sqrt(p_S - p_A).
    let p_a = |v: f64| (p_s * a2 + m * g + d_v * v) / a1;
    let v_ss = bisect(|v| a1 * v - k * (p_s - p_a(v)).max(0.0).sqrt(), 0.0, 1.0);
    for t in [0.5, 1.0, 1.5] {
        let v = r.at("load.v", t);
        assert!(
            rel(v, v_ss) < 1e-6,
            "t = {t}: v = {v}, force balance {v_ss}"
        );
        let p = r.at("cylinder.p_A", t);
        assert!(
            rel(p, p_a(v_ss)) < 1e-6,
            "t = {t}: p_A = {p}, {}",
            p_a(v_ss)
        );
    }
    // Upper end stop: at rest p_A = p_S, the stop holds F = -(p_S (A_1 - A_2) - m g).
    let f_stop = -(p_s * (a1 - a2) - m * g);
    assert!(
        rel(r.last("cylinder.F_stop"), f_stop) < 1e-6,
        "stop force {}, force balance {f_stop}",
        r.last("cylinder.F_stop")
    );
    let penetration = r.last("cylinder.x") - stroke;
    assert!(
        rel(penetration, -f_stop / c_stop) < 1e-6,
        "penetration {penetration}, F/c {}",
        -f_stop / c_stop
    );
    assert!(
        r.last("load.v").abs() < 1e-9,
        "v at rest {}",
        r.last("load.v")
    );
    // The stops only push: never a negative force at the lower one, never positive at the top.
    let (x, f) = (r.column("cylinder.x"), r.column("cylinder.F_stop"));
    for i in 0..x.len() {
        assert!(
            (x[i] < stroke / 2.0 && f[i] >= 0.0) || (x[i] >= stroke / 2.0 && f[i] <= 0.0),
            "stop pulls: x = {}, F_stop = {}",
            x[i],
            f[i]
        );
    }
}

#[test]
fn differential_cylinder_meters_in_and_out_at_the_analytic_velocity() {
    let r = simulate("HydroSim.Examples.CylinderTwoChambers", 0.5);
    let (a1, a2) = areas();
    let (p_s, p_t, d_v) = (100e5, 1e5, 2000.0);
    let k = 2.0 / 60000.0 / 5e5f64.sqrt();
    // A_1 v = K sqrt(p_S - p_A), A_2 v = K sqrt(p_B - p_T), p_A A_1 - p_B A_2 = d v.
    let p_a = |v: f64| p_s - (a1 * v / k).powi(2);
    let p_b = |v: f64| p_t + (a2 * v / k).powi(2);
    let v_ss = bisect(|v| p_a(v) * a1 - p_b(v) * a2 - d_v * v, 0.0, 1.0);
    let v = r.last("load.v");
    assert!(rel(v, v_ss) < 1e-6, "v = {v}, analytic {v_ss}");
    assert!(rel(r.last("cylinder.p_A"), p_a(v_ss)) < 1e-6);
    assert!(rel(r.last("cylinder.p_B"), p_b(v_ss)) < 1e-6);
    // Both chambers start at their p_start.
    assert_eq!(r.column("cylinder.p_A")[0], 1e5);
    assert_eq!(r.column("cylinder.p_B")[0], 1e5);
    // Still inside the stroke, so this is the free motion.
    let x = r.last("cylinder.x");
    assert!(x > 0.06 && x < 0.2, "x = {x}");
}

#[test]
fn cylinder_load_with_stick_slip_friction_breaks_away_when_the_chamber_pressure_overcomes_stiction()
{
    let r = simulate("HydroSim.Examples.CylinderBreakaway", 0.3);
    let (a1, a2) = areas();
    let (p_s, m, g, r_h, d_v, d_c, v_0) = (100e5, 20.0, 9.81, 400.0, 200.0, 100.0, 0.01);
    let k = 2.0 / 60000.0 / 5e5f64.sqrt();
    let vol = 1e-6 + a1 * 0.1;
    // Stuck, the chamber volume is constant: (V/E) dp/dt = K sqrt(p_S - p), so
    // u = sqrt(p_S - p) falls linearly, u = u_0 - E K t/(2 V), from the holding pressure
    // p_0 = (p_S A_2 + m g)/A_1 to the breakaway pressure p_b = p_0 + r_H/A_1.
    let p0 = (p_s * a2 + m * g) / a1;
    let pb = p0 + r_h / a1;
    let rate = E_OIL * k / (2.0 * vol);
    let t_b = ((p_s - p0).sqrt() - (p_s - pb).sqrt()) / rate;
    let modes = r.changes("load.mode");
    assert_eq!(modes.len(), 1, "{modes:?}");
    assert!(
        (modes[0].0 - t_b).abs() < 1e-9 && modes[0].1 == 1.0,
        "breakaway {:?}, exact {t_b}",
        modes[0]
    );
    let (time, p_a, x) = (r.time(), r.column("cylinder.p_A"), r.column("load.s"));
    let mut n = 0;
    for i in 0..time.len() {
        if time[i] < t_b - 1e-12 {
            assert_eq!(x[i], 0.1, "x({}) while stuck", time[i]);
            let u = (p_s - p0).sqrt() - rate * time[i];
            let want = p_s - u * u;
            assert!(
                rel(p_a[i], want) < 1e-8,
                "p_A({}) = {}, exact {want}",
                time[i],
                p_a[i]
            );
            n += 1;
        }
    }
    assert!(n > 30, "{n} rows stuck");
    // Lifted at the steady velocity of A_1 v = K sqrt(p_S - p_A) with
    // p_A A_1 = p_S A_2 + m g + d_v v + d_c + (r_H - d_c) exp(-(v/v_0)^2).
    let f_f = |v: f64| d_v * v + d_c + (r_h - d_c) * (-(v / v_0) * (v / v_0)).exp();
    let v_ss = bisect(
        |v| a1 * v - k * (p_s - (p_s * a2 + m * g + f_f(v)) / a1).sqrt(),
        1e-3,
        1.0,
    );
    let v_end = r.last("load.v");
    assert!(rel(v_end, v_ss) < 1e-6, "v = {v_end}, steady {v_ss}");
}

/// The frequency of `name` from its upward zero crossings (interpolated between rows),
/// over at least ten periods.
fn oscillation_frequency(r: &Results, name: &str) -> f64 {
    let (t, v) = (r.time(), r.column(name));
    let crossings: Vec<f64> = (1..t.len())
        .filter(|&i| v[i - 1] < 0.0 && v[i] >= 0.0)
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * (-v[i - 1]) / (v[i] - v[i - 1]))
        .collect();
    assert!(crossings.len() >= 10, "{} periods", crossings.len());
    (crossings.len() - 1) as f64 / (crossings[crossings.len() - 1] - crossings[0])
}

#[test]
fn cylinder_and_accumulator_share_a_node_and_oscillate_at_the_gas_spring_frequency() {
    let r = simulate("HydroSim.Examples.GasSpringCylinder", 1.0);
    let f = oscillation_frequency(&r, "load.v");
    // Linearised about p_hold: C = V_G/(kappa p) + (V_A - V_G)/E + (V_oil + V_0A + A_1 x)/E.
    let (a1, a2) = areas();
    let (m, g, p_s, v_a, p_0g, kappa) = (20.0, 9.81, 100e5, 0.04e-3, 40e5, 1.4f64);
    let p = (p_s * a2 + m * g) / a1;
    let v_g = v_a * (p_0g / p).powf(1.0 / kappa);
    let c = v_g / (kappa * p) + (v_a - v_g) / E_OIL + (10e-6 + 1e-6 + a1 * 0.1) / E_OIL;
    let f_want = (a1 * a1 / (m * c)).sqrt() / (2.0 * PI);
    assert!(rel(f, f_want) < 0.005, "f = {f} Hz, linearised {f_want} Hz");
    assert!(
        rel(r.column("cylinder.p_A")[0], p) < 1e-12,
        "p_A(0) = p_hold"
    );
    assert!(
        rel(r.column("accumulator.p")[0], p) < 1e-12,
        "one node pressure"
    );
}

#[test]
fn blocked_differential_cylinder_oscillates_at_the_hydraulic_stiffness_frequency() {
    let r = simulate("HydroSim.Examples.BlockedCylinder", 0.2);
    let f = oscillation_frequency(&r, "load.v");
    // k = E (A_1^2/V_A + A_2^2/V_B), V_A = V_0A + A_1 x, V_B = V_0B + A_2 (L - x), x = 0.1 m.
    let (a1, a2) = areas();
    let (v_a, v_b) = (5e-6 + a1 * 0.1, 5e-6 + a2 * 0.1);
    let k = E_OIL * (a1 * a1 / v_a + a2 * a2 / v_b);
    let f_want = (k / 20.0).sqrt() / (2.0 * PI);
    assert!(
        rel(f, f_want) < 0.002,
        "f = {f} Hz, sqrt(k/m)/2pi = {f_want} Hz"
    );
    // Force equilibrium at the start: p_A A_1 = p_B A_2.
    let (p_a, p_b) = (r.column("cylinder.p_A")[0], r.column("cylinder.p_B")[0]);
    assert!((p_a * a1 - p_b * a2).abs() < 1e-9 * p_a * a1);
}

#[test]
fn clamped_cylinder_chambers_equalise_through_the_piston_leakage() {
    let r = simulate("HydroSim.Examples.CylinderLeakage", 0.5);
    let (a1, a2) = areas();
    let (v_a, v_b, g) = (5e-6 + a1 * 0.1, 5e-6 + a2 * 0.1, 1e-12);
    // V_A/E p_A' = -G (p_A - p_B), V_B/E p_B' = G (p_A - p_B): the difference decays with
    // G E (1/V_A + 1/V_B), the volume-weighted mean stays.
    let mean = (v_a * 100e5 + v_b * 1e5) / (v_a + v_b);
    let rate = g * E_OIL * (1.0 / v_a + 1.0 / v_b);
    for t in [0.01, 0.05, 0.1] {
        let diff = 99e5 * (-rate * t).exp();
        let p_a = mean + v_b / (v_a + v_b) * diff;
        let p_b = mean - v_a / (v_a + v_b) * diff;
        for (name, want) in [("cylinder.p_A", p_a), ("cylinder.p_B", p_b)] {
            assert!(
                (r.at(name, t) - want).abs() < 1e-6 * 99e5,
                "t = {t}: {name} = {}, analytic {want}",
                r.at(name, t)
            );
        }
    }
    assert!(rel(r.last("cylinder.p_A"), mean) < 1e-6);
}

#[test]
fn cushioned_cylinder_brakes_the_piston_before_the_stop() {
    let r = simulate("HydroSim.Examples.CushionedRetraction", 2.0);
    let (a1, a2) = areas();
    let (p_s, p_t, d_v) = (100e5, 1e5, 500.0);
    let k_o = 20.0 / 60000.0 / 5e5f64.sqrt();
    let k_c = 0.5 / 60000.0 / 5e5f64.sqrt();
    // Quasi-static retraction at speed u: p_A = p_T + (A_1 u/K_A)^2 (outflow through the
    // cushion), p_B = p_S - (A_2 u/K_o)^2 (inflow through the check valve), and
    // p_B A_2 - p_A A_1 = d u.
    let speed = |k_a: f64| {
        bisect(
            |u| (p_s - (a2 * u / k_o).powi(2)) * a2 - (p_t + (a1 * u / k_a).powi(2)) * a1 - d_v * u,
            0.0,
            10.0,
        )
    };
    let (x, v) = (r.column("load.s"), r.column("load.v"));
    let near = |target: f64| {
        (0..x.len())
            .min_by(|&a, &b| (x[a] - target).abs().total_cmp(&(x[b] - target).abs()))
            .unwrap()
    };
    // Outside the cushion (x > l_c = 20 mm): the open port, K_A = K_o.
    let i = near(0.04);
    let free = speed(k_o);
    assert!(
        rel(-v[i], free) < 1e-6,
        "free retraction {} m/s, quasi-static {free}",
        -v[i]
    );
    // At x = 0.5 mm: K_A = K_c + (K_o - K_c) x/l_c. The braking there is slow enough that
    // the inertia of the 2 kg load is ~0.1 % of the forces (measured 0.11 %).
    let i = near(0.0005);
    let k_a = k_c + (k_o - k_c) * x[i] / 0.02;
    let cushioned = speed(k_a);
    assert!(
        rel(-v[i], cushioned) < 5e-3,
        "cushioned {} m/s, quasi-static {cushioned}",
        -v[i]
    );
    assert!(-v[i] < 0.1 * free, "not braked: {} m/s", -v[i]);
    // At rest on the stop: F_stop = p_S A_2 - p_T A_1 (no flow, so the port pressures).
    let f_stop = p_s * a2 - p_t * a1;
    assert!(
        rel(r.last("cylinder.F_stop"), f_stop) < 1e-6,
        "stop force {}",
        r.last("cylinder.F_stop")
    );
}

#[test]
fn cylinder_chambers_can_start_at_steady_state() {
    let r = simulate("HydroSim.Examples.CylinderSteadyStart", 0.01);
    let (a1, a2) = areas();
    let (p_s, p_t, m) = (100e5, 1e5, 20.0);
    // At rest der(p) = 0 means no throttle flow: p_A = p_S, p_B = p_T.
    assert!(
        rel(r.column("cylinder.p_A")[0], p_s) < 1e-9,
        "p_A(0) = {}",
        r.column("cylinder.p_A")[0]
    );
    assert!(
        rel(r.column("cylinder.p_B")[0], p_t) < 1e-9,
        "p_B(0) = {}",
        r.column("cylinder.p_B")[0]
    );
    let a0 = r.column("load.a")[0];
    let want = (p_s * a1 - p_t * a2) / m;
    assert!(
        rel(a0, want) < 1e-9,
        "a(0) = {a0}, (p_S A_1 - p_T A_2)/m = {want}"
    );
}
