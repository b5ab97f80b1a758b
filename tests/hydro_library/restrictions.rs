//! HydroSim.Restrictions: the turbulent orifice.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn turbulent_orifice_follows_the_square_root_law_and_has_a_finite_slope_at_zero() {
    let r = simulate("HydroSim.Examples.OrificeCharacteristics", 1.0);
    // q = K sign(dp) sqrt(|dp|), K = Q_N / sqrt(dp_N), Q_N = 10 l/min, dp_N = 5 bar.
    let k = 10.0 / 60000.0 / 5e5f64.sqrt();
    let dp_tr = 5e3f64;
    let (dp, q) = (r.column("turbulent.dp"), r.column("turbulent.q"));
    // dp sweeps -10 .. +10 bar linearly: dp(t) = 20e5 t - 10e5.
    for want_dp in [-8e5, 2e5, 9e5] {
        let t = (want_dp + 10e5) / 20e5;
        let i = r.row_at(t);
        assert!(
            (dp[i] - want_dp).abs() < 1.0,
            "dp at t = {t}: {} (swept source)",
            dp[i]
        );
        let want = k * dp[i].signum() * dp[i].abs().sqrt();
        assert!(
            rel(q[i], want) < 1e-9,
            "dp = {} Pa: q = {} m3/s, square-root law {want}",
            dp[i],
            q[i]
        );
    }
    // Slope at dp = 0: the C1 cubic y = sqrt(dp_tr) x (5 - x^2)/4 has dq/ddp = 1.25 K/sqrt(dp_tr).
    let i0 = (0..dp.len())
        .min_by(|&a, &b| dp[a].abs().total_cmp(&dp[b].abs()))
        .unwrap();
    assert!(dp[i0].abs() < 1.0, "no row at dp = 0: {}", dp[i0]);
    let slope = (q[i0 + 1] - q[i0 - 1]) / (dp[i0 + 1] - dp[i0 - 1]);
    let want_slope = 1.25 * k / dp_tr.sqrt();
    // The secant over +-200 Pa (x = 0.04) is (5 - x^2)/4 / (5/4) = 0.99968 of the tangent.
    assert!(
        rel(slope, want_slope) < 1e-3,
        "slope at dp = 0: {slope}, C1 regularisation {want_slope}"
    );
    assert!(q[i0].abs() < 1e-12, "q(dp = 0) = {}", q[i0]);
    // Inside the band the documented cubic K sqrt(dp_tr) x (5 - x^2)/4, x = dp/dp_tr, which
    // stays below the root by at most 0.201 K sqrt(dp_tr); outside it the exact root.
    let mut inside = 0;
    for i in 0..dp.len() {
        let x = dp[i] / dp_tr;
        let root = k * dp[i].signum() * dp[i].abs().sqrt();
        if x.abs() < 1.0 {
            let cubic = k * dp_tr.sqrt() * x * (5.0 - x * x) / 4.0;
            assert!(
                (q[i] - cubic).abs() < 1e-12 * k * dp_tr.sqrt(),
                "dp = {}",
                dp[i]
            );
            assert!(
                (root - q[i]).abs() <= 0.2011 * k * dp_tr.sqrt(),
                "dp = {}",
                dp[i]
            );
            inside += 1;
        } else {
            assert!(
                rel(q[i], root) < 1e-12,
                "dp = {}: q = {}, root {root}",
                dp[i],
                q[i]
            );
        }
    }
    assert!(inside >= 40, "{inside} rows inside the band");
    // Continuity with the root at the edge of the band: the largest step of q between rows
    // stays that of the steepest part (no jump at |dp| = dp_tr).
    let worst_jump = q
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(0.0, f64::max);
    assert!(
        worst_jump <= want_slope * 200.0 * 1.0001,
        "largest step of q between rows {worst_jump}"
    );
    // Laminar orifice: q = G dp, G = 1 l/min / 10 bar.
    let g = 1.0 / 60000.0 / 10e5;
    let (dpl, ql) = (r.column("laminar.dp"), r.column("laminar.q"));
    for i in [100, 5000, 9000] {
        assert!(
            (ql[i] - g * dpl[i]).abs() < 1e-12 * (g * 10e5),
            "laminar at dp = {}: {} vs {}",
            dpl[i],
            ql[i],
            g * dpl[i]
        );
    }
    // Fitting: dp = zeta rho/2 (q/A)^2 -> q = A sqrt(2 dp/(zeta rho)) at dp = +10 bar (last row).
    let a = PI / 4.0 * 3e-3f64.powi(2);
    let want_bend = a * (2.0 * 10e5 / (0.3 * RHO)).sqrt();
    assert!(
        rel(r.last("bend.q"), want_bend) < 1e-9,
        "bend q = {}, loss law {want_bend}",
        r.last("bend.q")
    );
}
