//! HydroSim.Fluids: one oil record for every component, entrained air.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn one_oil_record_passed_to_the_components_sets_their_properties() {
    let r = simulate("HydroSim.Examples.CircuitOil", 0.01);
    // p = p_0 + E q t / V with the circuit's E = 1.0e9 (not the default 1.4e9).
    let (e, q, v) = (1.0e9, 1e-6, 1e-5);
    for (t, p) in r.time().iter().zip(r.column("volume.p")) {
        let want = 1e5 + e * q * t / v;
        assert!((p - want).abs() < 1e-6 * want, "p({t}) = {p}, {want}");
    }
    // Pipe started from rest: dq/dt = dp/L at t = 0 with L = rho l / A, rho = 850.
    let l = 850.0 * 1.15 / (PI / 4.0 * 3e-3f64.powi(2));
    let dqdt = r.at("pipe.q", 1e-4) / 1e-4;
    assert!(
        rel(dqdt, 19e5 / l) < 0.01,
        "dq/dt = {dqdt}, dp/L = {}",
        19e5 / l
    );
}

/// Documented effective bulk modulus of oil with free air (HydroSim.Fluids).
fn effective_bulk_modulus(p: f64, alpha: f64) -> f64 {
    let (p_ref, n) = (1e5, 1.4f64);
    let x = alpha * (p_ref / p).powf(1.0 / n);
    ((1.0 - alpha) + x) / ((1.0 - alpha) / E_OIL + x / (n * p))
}

#[test]
fn entrained_air_keeps_the_absolute_pressure_positive() {
    let r = simulate("HydroSim.Examples.EntrainedAir", 0.3);
    let (v, q, alpha, p0) = (1e-5, 1e-6, 0.005, 10e5f64);
    let (t, p) = (r.time(), r.column("volume.p"));
    // Pure oil would reach p = 0 at V p0/(E q) = 7.1 ms; with air p stays positive.
    assert!(
        p.iter().all(|p| *p > 0.0),
        "min p {}",
        p.iter().copied().fold(f64::MAX, f64::min)
    );
    assert!(r.last("volume.p") < 1e4, "p(end) = {}", r.last("volume.p"));
    // dp/dt = -E_eff(p) q / V, so the time to fall from p0 to p is the integral of
    // V / (q E_eff(p')) over [p, p0] (Simpson's rule, 2000 panels in log p).
    let time_to = |p: f64| {
        let n = 2000;
        let (a, b) = (p.ln(), p0.ln());
        let h = (b - a) / n as f64;
        let f = |u: f64| {
            let p = u.exp();
            v / (q * effective_bulk_modulus(p, alpha)) * p
        };
        let mut sum = f(a) + f(b);
        for i in 1..n {
            sum += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        sum * h / 3.0
    };
    for tc in [0.005, 0.02, 0.1, 0.25] {
        let i = r.row_at(tc);
        let want = time_to(p[i]);
        assert!(
            (want - t[i]).abs() < 1e-4 * t[i],
            "p = {} reached at {} s, quadrature of the air law {want} s",
            p[i],
            t[i]
        );
    }
    assert_eq!(r.at("volume.cavitation", 0.005), 0.0);
    assert_eq!(r.last("volume.cavitation"), 1.0);
}
