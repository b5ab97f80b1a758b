//! HydroSim.Volumes: the volume and the gas, piston and bladder accumulators.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn volume_charges_exponentially_and_can_start_at_steady_state() {
    let r = simulate("HydroSim.Examples.VolumeCharging", 0.5);
    // (V/E) dp/dt = G (p_S - p): tau = V/(E G), G = 1 l/min / 100 bar.
    let (v, g, p_s, p_0) = (1e-4, 1.0 / 60000.0 / 100e5, 100e5, 1e5);
    let tau = v / (E_OIL * g);
    let (t, p) = (r.time(), r.column("volume.p"));
    let worst = t
        .iter()
        .zip(&p)
        .map(|(t, p)| (p - (p_s + (p_0 - p_s) * (-t / tau).exp())).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-6 * p_s,
        "max deviation from the exponential {worst} Pa"
    );
    // Steady state at the start: no flow, so p = p_S throughout.
    let steady = r.column("steady.p");
    assert!(
        steady.iter().all(|p| (p - p_s).abs() < 1e-6 * p_s),
        "steady volume left p_S: {:?}",
        steady.first()
    );
}

/// Accumulator capacitance of the documentation (oil + gas, paper eq. (1)) plus the port volume.
fn accumulator_capacitance(p: f64, v_a: f64, p_0g: f64, kappa: f64, v_oil: f64) -> f64 {
    let gas = if p > p_0g {
        let v_g = v_a * (p_0g / p).powf(1.0 / kappa);
        v_g / (kappa * p) + (v_a - v_g) / E_OIL
    } else {
        0.0
    };
    gas + v_oil / E_OIL
}

/// Simpson's rule with 2000 intervals: the oil taken in, integral of C(p) dp, over a range
/// where C is smooth.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let n = 2000;
    let h = (b - a) / n as f64;
    let weight = |i: usize| match i {
        0 => 1.0,
        i if i == n => 1.0,
        i if i % 2 == 1 => 4.0,
        _ => 2.0,
    };
    (0..=n)
        .map(|i| weight(i) * f(a + i as f64 * h))
        .sum::<f64>()
        * h
        / 3.0
}

#[test]
fn accumulator_gas_follows_the_polytropic_law_and_has_the_right_capacitance() {
    let (q, v_a, p_0g, kappa, v_oil, p_start) = (2e-6, 0.04e-3f64, 40e5, 1.4f64, 1e-6, 20e5);
    let r = simulate("HydroSim.Examples.AccumulatorCharging", 8.0);
    let (t, p) = (r.time(), r.column("accumulator.p"));
    // Volume balance: the oil that entered, q t, fills the port volume V_oil (compressed by
    // (p - p_start)/E) and the accumulator: stored oil V_A - V_G, itself compressed. The
    // compression of the stored oil, integral of (V_A - V_G)/E dp from p_0G, is below 1 % of
    // the stored volume; it is integrated with the trapezoidal rule along the simulated
    // pressures using the gas volume of the previous row (first order in a 1 % term).
    let const_want = p_0g * v_a.powf(kappa);
    let mut compression = 0.0;
    let mut v_g_prev = v_a;
    let mut checked = 0;
    for i in 1..t.len() {
        if p[i] <= p_0g {
            continue;
        }
        let p_lo = p[i - 1].max(p_0g);
        compression += (v_a - v_g_prev) / E_OIL * (p[i] - p_lo);
        let stored = q * t[i] - v_oil * (p[i] - p_start) / E_OIL - compression;
        let v_g = v_a - stored;
        v_g_prev = v_g;
        if t[i] >= 0.5 && i % 500 == 0 {
            let c = p[i] * v_g.powf(kappa);
            assert!(
                rel(c, const_want) < 1e-4,
                "t = {}: p V_G^kappa = {c}, p_0G V_A^kappa = {const_want}",
                t[i]
            );
            checked += 1;
        }
    }
    assert!(checked >= 10, "{checked} points checked");
    // The compression covers p from 42 to 80 bar, so the check is a real one.
    assert!(p[t.len() - 1] > 75e5, "final pressure {}", p[t.len() - 1]);
    // Capacitance: q = C(p) dp/dt, measured by central differences at 2, 4, 6 s.
    for tc in [2.0, 4.0, 6.0] {
        let i = r.row_at(tc);
        let dpdt = (p[i + 1] - p[i - 1]) / (t[i + 1] - t[i - 1]);
        let c_meas = q / dpdt;
        let c_want = accumulator_capacitance(p[i], v_a, p_0g, kappa, v_oil);
        assert!(
            rel(c_meas, c_want) < 1e-4,
            "t = {tc}: C = {c_meas} m3/Pa, V_G/(kappa p) + (V_A - V_G)/E + V_oil/E = {c_want}"
        );
    }
}

#[test]
fn piston_accumulator_fills_to_its_gas_side_stop_and_then_has_only_the_oil_stiffness() {
    // 1 l/min into V_A = 0.04 l pre-charged to 40 bar, starting at 50 bar, gas-side stop at
    // V_G_min = V_A/2: full at p_full = p_0G 2^kappa. The time to full is the oil taken in,
    // the integral of C(p) from 50 bar to p_full divided by q; afterwards
    // dp/dt = q E/(V_A - V_G_min + V_oil).
    let text = "model Full\n  HydroSim.Sources.FlowSource pump(q = 1 / 60000);\n  \
                HydroSim.Volumes.PistonAccumulator acc(V_A = 0.04e-3, p_0G = 40e5, kappa = 1.4, \
                V_oil = 1e-6, V_G_min = 0.02e-3, p_start = 50e5);\nequation\n  \
                connect(pump.port, acc.port);\n  \
                annotation(experiment(Interval = 1e-4, Tolerance = 1e-9));\nend Full;\n";
    let r = simulate_text(text, "Full", 0.9).unwrap_or_else(|e| panic!("{e}"));
    let (q, v_a, p_0g, kappa, v_oil, v_min) = (1.0 / 60000.0, 0.04e-3, 40e5, 1.4, 1e-6, 0.02e-3f64);
    let p_full = p_0g * (v_a / v_min).powf(kappa);
    let c = |p: f64| accumulator_capacitance(p, v_a, p_0g, kappa, v_oil);
    let t_full = simpson(c, 50e5, p_full) / q;
    let (time, full, p) = (r.time(), r.column("acc.full"), r.column("acc.p"));
    let first = (0..time.len())
        .find(|&i| full[i] == 1.0)
        .expect("never full");
    assert!(
        (time[first] - t_full).abs() <= 2e-4,
        "full at {} s, analytic {t_full} s",
        time[first]
    );
    assert!(rel(p[first - 1], p_full) < 1e-3 && p[first - 1] < p_full && p[first] >= p_full);
    // Full: the gas volume stays at the stop and the oil alone is compressed.
    let slope = q * E_OIL / (v_a - v_min + v_oil);
    let (i1, i2) = (r.row_at(t_full + 0.01), time.len() - 1);
    let measured = (p[i2] - p[i1]) / (time[i2] - time[i1]);
    assert!(
        rel(measured, slope) < 1e-6,
        "dp/dt = {measured} Pa/s when full, q E/(V_A - V_G_min + V_oil) = {slope}"
    );
    assert_eq!(r.last("acc.V_G"), v_min);
    assert_eq!(r.last("acc.full"), 1.0);
}

#[test]
fn bladder_accumulator_takes_the_oil_of_its_polytropic_gas_and_capacitance() {
    // Defaults V_A = 0.16 l, p_0G = 40 bar, kappa = 1.4, V_oil = 1 cm3; 1 l/min from p_0G.
    let (q, v_a, p_0g, kappa, v_oil) = (1.0 / 60000.0, 0.16e-3, 40e5, 1.4, 1e-6);
    let r = simulate("HydroSim.Examples.BladderCharging", 4.0);
    let c = |p: f64| accumulator_capacitance(p, v_a, p_0g, kappa, v_oil);
    // Oil balance: q t = integral of C from p_0G to p(t), solved for p. (C jumps at p_0G
    // from the empty branch to the gas one: the rule starts just above it.)
    let p_lo = p_0g * (1.0 + 1e-12);
    for t in [1.0, 2.0, 4.0] {
        let want = bisect(|p| simpson(c, p_lo, p) - q * t, p_lo, 10.0 * p_0g);
        let got = r.at("accumulator.p", t);
        assert!(
            rel(got, want) < 1e-5,
            "t = {t}: p = {got}, oil balance {want}"
        );
        let v_g = v_a * (p_0g / got).powf(1.0 / kappa);
        assert!(rel(r.at("accumulator.V_G", t), v_g) < 1e-12);
    }
    assert!(
        r.last("accumulator.p") > 2.0 * p_0g,
        "{}",
        r.last("accumulator.p")
    );
}

#[test]
fn empty_accumulator_below_its_pre_charge_has_only_the_port_volume() {
    let (q, p_0g, v_oil, p_start) = (2e-6, 40e5, 1e-6, 20e5);
    let opts = SimulateOptions {
        stop: Some(2e-3),
        interval: Some(1e-6),
        ..SimulateOptions::default()
    };
    let r = simulate_with("HydroSim.Examples.AccumulatorCharging", 2e-3, &opts);
    // Below p_0G: (V_oil/E) dp/dt = q, a straight line reaching p_0G at t1.
    let t1 = v_oil * (p_0g - p_start) / (E_OIL * q);
    let (t, p) = (r.time(), r.column("accumulator.p"));
    for i in 0..t.len() {
        if t[i] < 0.95 * t1 {
            let want = p_start + q * E_OIL / v_oil * t[i];
            assert!(
                (p[i] - want).abs() < 1e-6 * p_0g,
                "t = {}: p = {}, port volume only {want}",
                t[i],
                p[i]
            );
        }
    }
    let i = (1..t.len())
        .find(|&i| p[i] > p_0g)
        .expect("never reached p_0G");
    let crossing = t[i - 1] + (t[i] - t[i - 1]) * (p_0g - p[i - 1]) / (p[i] - p[i - 1]);
    assert!(
        rel(crossing, t1) < 1e-3,
        "reached the pre-charge at {crossing} s, V_oil (p_0G - p_0)/(E q) = {t1} s"
    );
    // Above it the accumulator takes the flow: the slope drops by the capacitance ratio.
    let i = r.row_at(1.5e-3);
    let slope = (p[i + 1] - p[i - 1]) / (t[i + 1] - t[i - 1]);
    let c = accumulator_capacitance(p[i], 0.04e-3, p_0g, 1.4, v_oil);
    assert!(
        rel(slope, q / c) < 1e-3,
        "dp/dt above the pre-charge {slope}, q/C = {}",
        q / c
    );
    assert_eq!(r.at("accumulator.empty", 0.5e-3), 1.0);
    assert_eq!(r.at("accumulator.empty", 1.5e-3), 0.0);
}
