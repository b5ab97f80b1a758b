//! HydroSim.Lines: the inertance pipe, the segmented and TLM lines, swapped by redeclare.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn inertance_pipe_flow_builds_up_with_l_over_r_and_the_segmented_line_agrees() {
    let r = simulate("HydroSim.Examples.PipeStartUp", 0.3);
    let (l, d, dp) = (1.15, 3e-3f64, 49e5);
    let a = PI / 4.0 * d * d;
    let inertance = RHO * l / a;
    let resistance = 128.0 * RHO * NU * l / (PI * d.powi(4));
    assert!(
        rel(inertance, 1.42e8) < 0.01,
        "rigs.md: L = 1.42e8, here {inertance}"
    );
    let (t, q) = (r.time(), r.column("pipe.q"));
    let q_inf = dp / resistance;
    let worst = t
        .iter()
        .zip(&q)
        .map(|(t, q)| (q - q_inf * (1.0 - (-t * resistance / inertance).exp())).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-5 * q_inf,
        "max deviation from q_inf (1 - exp(-t R/L)): {worst}"
    );
    // Initial acceleration dq/dt = dp / L.
    let q1 = r.at("pipe.q", 1e-4);
    assert!(
        rel(q1 / 1e-4, dp / inertance) < 0.01,
        "initial dq/dt {}, dp/L {}",
        q1 / 1e-4,
        dp / inertance
    );
    // Blasius friction: dp = 0.3164 Re^-0.25 (l/d) rho v^2/2 with Re = v d/nu gives
    // v^1.75 = 2 dp d / (0.3164 l rho) (d/nu)^0.25.
    let v_turb = (2.0 * dp * d / (0.3164 * l * RHO) * (d / NU).powf(0.25)).powf(1.0 / 1.75);
    let re = v_turb * d / NU;
    assert!(
        re > 1188.0 && re < 1e5,
        "Re = {re} outside the Blasius range"
    );
    assert!(
        rel(r.last("turbulentPipe.q"), v_turb * a) < 1e-6,
        "turbulent q = {}, Blasius {}",
        r.last("turbulentPipe.q"),
        v_turb * a
    );
    // The segmented line with Blasius friction reaches the same turbulent flow.
    assert!(
        rel(r.last("turbulentLine.port_a.q"), v_turb * a) < 1e-5,
        "turbulent line q = {}, Blasius {}",
        r.last("turbulentLine.port_a.q"),
        v_turb * a
    );
    // The 4-segment line has the same total resistance; after 16 L/R it carries dp/R at both
    // ends (the remaining transient exp(-16) ~ 1e-7).
    for name in ["line.port_a.q", "line.port_b.q"] {
        let q_end = r.last(name).abs();
        assert!(rel(q_end, q_inf) < 1e-4, "{name} = {q_end}, dp/R = {q_inf}");
    }
}

#[test]
fn the_three_lines_swap_by_redeclare_and_carry_the_same_steady_flow() {
    // Each branch: 51 bar, the line (l = 1.15 m, d = 3 mm), a laminar load G = 5 l/min / 50 bar
    // to a 1 bar tank. Steady: q = (p_S - p_T)/(R + 1/G), R = 128 rho nu l/(pi d^4) for every
    // line (the TLM line lumps it as R/2 at each end, the segmented one as n R/n).
    let r_line = 128.0 * RHO * NU * 1.15 / (PI * 3e-3f64.powi(4));
    let want = 50e5 / (r_line + 50e5 / (5.0 / 60000.0));
    let single = simulate("HydroSim.Examples.LineBranch", 0.1);
    assert!(rel(single.last("load.q"), want) < 1e-9);
    let r = simulate("HydroSim.Examples.LinesInterchanged", 0.3);
    // The segmented line's inner nodes ring at 1/sqrt(L_seg C_node) = 611 Hz, decaying with
    // R_seg/L_seg = 53 1/s, gone by 0.3 s to the integration error of its states.
    for (branch, tol) in [("pipe", 1e-9), ("segmented", 1e-6), ("tlm", 1e-9)] {
        let q = r.last(&format!("{branch}.load.q"));
        assert!(
            rel(q, want) < tol,
            "{branch}: q = {q}, (p_S - p_T)/(R + 1/G) = {want}"
        );
    }
    // They differ on the way: the transmission line's flow changes in steps of 2 l/c.
    let (p, t) = (r.at("pipe.load.q", 0.001), r.at("tlm.load.q", 0.001));
    assert!((p - t).abs() > 0.01 * want, "pipe {p}, tlm {t} at 1 ms");
}

#[test]
fn tlm_line_gives_the_joukowsky_surge_and_its_return_after_two_travel_times() {
    each_method("HydroSim.Examples.WaterHammer", 0.01, water_hammer_checks);
}

fn water_hammer_checks(r: &Results, method: Method) {
    // HBC pipe: l = 1.15 m, d = 3 mm; c = sqrt(E/rho), T = l/c, Z = rho c/A.
    let (l, d) = (1.15, 3e-3);
    let area = PI / 4.0 * d * d;
    let c = (E_OIL / RHO).sqrt();
    let (t, z) = (l / c, RHO * c / area);
    let (p_s, p_t, t_c): (f64, f64, f64) = (50e5, 1e5, 2e-3);
    let k = 0.75 / 60000.0 / 49e5f64.sqrt();
    // Lossless: p_b = p_S while flowing, so q_0 = K sqrt(p_S - p_T); the Joukowsky surge at
    // the closed valve is rho c v_0 = Z q_0; reflected at the supply with the opposite sign
    // it returns after 2T: a square wave p_S +- Z q_0 of period 4T.
    let q0 = k * (p_s - p_t).sqrt();
    let dp_j = RHO * c * (q0 / area);
    assert!(rel(dp_j, z * q0) < 1e-12);
    assert_plateau(r, "lossless.port_b.p", 0.0, t_c, p_s);
    assert_plateau(r, "lossless.port_a.q", 0.0, t_c + t, q0);
    for j in 0..4 {
        let t0 = t_c + 2.0 * j as f64 * t;
        let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
        assert_plateau(r, "lossless.port_b.p", t0, t0 + 2.0 * t, p_s + sign * dp_j);
        // The source sees the wave T later: its flow reverses, -q_0 on (t_c + T, t_c + 3T).
        assert_plateau(
            r,
            "lossless.port_a.q",
            t0 + t,
            (t0 + 3.0 * t).min(0.01),
            -sign * q0,
        );
        // The delayed jumps are events at exactly t_c + (2j + 1) T and t_c + 2 (j + 1) T.
        for te in [t0 + t, t0 + 2.0 * t] {
            assert!(!r.all_at("time", te).is_empty(), "no event row at {te}");
        }
    }
    // With laminar friction R = 128 mu l/(pi d^4) lumped as R/2 at each end: steady flow with
    // p_a - p_b = R q_0 and q_0 = K sqrt(p_b - p_T); after the closure
    // p_b = p_S + (Z - R/2) q_0 for 2T, then each reflection scales the wave by
    // -(Z - R/2)/(Z + R/2).
    let res = 128.0 * RHO * NU * l / (PI * d.powi(4));
    let q0f = bisect(|q| k * (p_s - res * q - p_t).sqrt() - q, 0.0, 2.0 * q0);
    assert_plateau(r, "lossy.port_a.q", 0.0, t_c + t, q0f);
    assert_plateau(r, "lossy.port_b.p", 0.0, t_c, p_s - res * q0f);
    let (zm, zp) = (z - res / 2.0, z + res / 2.0);
    assert_plateau(r, "lossy.port_b.p", t_c, t_c + 2.0 * t, p_s + zm * q0f);
    assert_plateau(r, "lossy.port_a.q", t_c + t, t_c + 3.0 * t, -zm / zp * q0f);
    assert_plateau(
        r,
        "lossy.port_b.p",
        t_c + 2.0 * t,
        t_c + 4.0 * t,
        p_s - zm * zm / zp * q0f,
    );
    // A line between two volumes at equal pressure stays at rest: no flow from nothing.
    // Exactly with BDF and TR-BDF2; ESDIRK34's stages leave round-off (measured: flows of
    // 6e-21 m3/s, 1e-16 of q_0, and pressures 1 ulp off).
    let (q_tol, p_ulps) = if method == Method::Esdirk34 {
        (1e-13 * q0, 4.0)
    } else {
        (0.0, 0.0)
    };
    for n in ["atRest.port_a.q", "atRest.port_b.q"] {
        let worst = r.column(n).iter().fold(0.0, |m: f64, q| m.max(q.abs()));
        assert!(worst <= q_tol, "{n} = {worst} at rest ({method:?})");
    }
    for n in ["left.p", "right.p"] {
        let worst = r
            .column(n)
            .iter()
            .fold(0.0, |m: f64, p| m.max((p - 60e5).abs()));
        assert!(
            worst <= p_ulps * f64::EPSILON * 60e5,
            "{n} moved by {worst} ({method:?})"
        );
    }
}

#[test]
fn segmented_line_takes_the_oil_of_its_compliance() {
    let r = simulate("HydroSim.Examples.LineCompliance", 0.5);
    // Every inner node and the end volume rise from 1 to 50 bar: the oil taken in is
    // (A l + V_end) (p_S - p_0)/E (the n - 1 inner nodes share A l).
    let a = PI / 4.0 * 3e-3f64.powi(2);
    let want = (a * 1.15 + 1e-6) * 49e5 / E_OIL;
    let got = r.last("volumeIn.y");
    assert!(
        rel(got, want) < 1e-5,
        "oil taken {got} m3, (A l + V_end) dp/E = {want} m3"
    );
    // The closed end rings above the supply pressure before it settles (a wave reflected at a
    // closed end doubles the step).
    let peak = r
        .column("endVolume.p")
        .iter()
        .copied()
        .fold(f64::MIN, f64::max);
    assert!(peak > 90e5, "peak at the closed end {peak}");
    assert!(rel(r.last("endVolume.p"), 50e5) < 1e-5);
}
