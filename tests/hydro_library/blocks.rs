//! HydroSim.Blocks: the signal blocks, PWM, controllers (continuous and sampled) and
//! trajectories.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn pt2_overshoot_pt1_and_pi_anti_windup_match_the_analytic_step_responses() {
    let r = simulate("HydroSim.Examples.FilterSteps", 1.0);
    let (t, y) = (r.time(), r.column("pt2.y"));
    let (d, w, t0) = (0.7f64, 2.0 * PI * 30.0, 0.1);
    let overshoot = (-PI * d / (1.0 - d * d).sqrt()).exp();
    let t_peak = PI / (w * (1.0 - d * d).sqrt());
    let i = (0..t.len()).max_by(|&a, &b| y[a].total_cmp(&y[b])).unwrap();
    assert!(
        ((y[i] - 1.0) - overshoot).abs() < 1e-4,
        "overshoot {}, exp(-pi D/sqrt(1 - D^2)) = {overshoot}",
        y[i] - 1.0
    );
    assert!(
        ((t[i] - t0) - t_peak).abs() <= 1e-4,
        "peak after {} s, pi/(w sqrt(1 - D^2)) = {t_peak}",
        t[i] - t0
    );
    // PT1: k (1 - exp(-(t - t0)/T)).
    let worst = t
        .iter()
        .zip(r.column("pt1.y"))
        .filter(|(t, _)| **t > t0)
        .map(|(t, y)| (y - 2.0 * (1.0 - (-(t - t0) / 0.05).exp())).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-5, "PT1 max error {worst}");
    // PI, k = 2, T_i = 0.1, unit error: y = k (1 + (t - t0)/T_i) until y = 5 at t0 + 0.15.
    let y_pi = r.at("pi.y", t0 + 0.1);
    assert!((y_pi - 4.0).abs() < 1e-6, "PI at t0 + T_i: {y_pi}");
    assert!(
        (r.at("pi.y", t0 + 0.3) - 5.0).abs() < 1e-12,
        "PI not limited"
    );
    // Back-calculation with T_t = T_i: dx/dt = u/T_i + (yMax - k (u + x))/(k T_t) = 0 at
    // x = yMax/k = 2.5, so the unlimited output settles at k u + yMax = 7, not winding up.
    assert!(
        (r.last("pi.x") - 2.5).abs() < 1e-3,
        "integrator {}",
        r.last("pi.x")
    );
    assert!(r.column("pi.y_unlimited").iter().all(|y| *y < 7.0 + 1e-9));
    assert_eq!(r.last("limiter.y"), 0.5);
}

/// The expected edges of a command: (instant, value after it), from a list of
/// (start, end) on-intervals; intervals that touch merge (no edge between them).
fn edges(on: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut e: Vec<(f64, f64)> = Vec::new();
    for &(a, b) in on {
        if let Some(last) = e.last()
            && last.1 == 0.0
            && (last.0 - a).abs() <= 1e-12
        {
            e.pop();
        } else {
            e.push((a, 1.0));
        }
        e.push((b, 0.0));
    }
    e
}

fn assert_edges(got: &[(f64, f64)], want: &[(f64, f64)], what: &str) {
    assert_eq!(
        got.len(),
        want.len(),
        "{what}: edges {got:?}, expected {want:?}"
    );
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g.0 - w.0).abs() <= 1e-12 && g.1 == w.1,
            "{what}: edge {g:?}, expected {w:?}"
        );
    }
}

#[test]
fn pwm_switches_at_the_exact_instants_and_its_duty_average_is_the_sampled_kappa() {
    each_method("HydroSim.Examples.PWMCommands", 0.2, |r, _| pwm_checks(r));
}

fn pwm_checks(r: &Results) {
    let t_p = 0.01;
    // The ramp -0.95 + 2 t/0.2 sampled at t_k = k T and held for the period.
    let kappa = |k: usize| -0.95 + 2.0 * (k as f64 * t_p) / 0.2;
    let (mut p_signed, mut t_signed, mut p_compl, mut t_compl) = (vec![], vec![], vec![], vec![]);
    // Periods 0..19, and the period starting at the stop time 0.2 (kappa 1.05, clamped to 1):
    // its rising edge is the last row.
    for k in 0..=20 {
        let (t0, kap) = (k as f64 * t_p, kappa(k).min(1.0));
        let t1 = t0 + kap.abs() * t_p;
        if kap > 0.0 {
            p_signed.push((t0, t1));
            p_compl.push((t0, t1));
            t_compl.push((t1, t0 + t_p));
        } else {
            t_signed.push((t0, t1));
            t_compl.push((t0, t0 + t_p));
        }
    }
    // The last period is cut by the stop time: no falling edge at 0.21.
    let cut = |mut e: Vec<(f64, f64)>| {
        e.retain(|x| x.0 <= 0.2 + 1e-12);
        e
    };
    // An edge at the start time is the value of the first row, not a change.
    let check = |name: &str, on: &[(f64, f64)]| {
        let mut want = cut(edges(on));
        let first = r.column(name)[0];
        if want[0].0 == 0.0 {
            assert_eq!(want.remove(0).1, first, "{name} at the start");
        } else {
            assert_eq!(first, 0.0, "{name} at the start");
        }
        assert_edges(&r.changes(name), &want, name);
    };
    // kappa_0 = -0.95: signed T and complementary T (kappa clamped to 0) open at the start.
    check("signed.onP", &p_signed);
    check("signed.onT", &t_signed);
    check("complementary.onP", &p_compl);
    check("complementary.onT", &t_compl);
    assert_eq!(r.column("complementary.onT")[0], 1.0, "T open at the start");
    // The Real commands equal the Boolean ones.
    for (y, on) in [
        ("signed.yP", "signed.onP"),
        ("complementary.yT", "complementary.onT"),
    ] {
        assert_eq!(r.column(y), r.column(on), "{y}");
    }
    // kappa = +-1: one command on in every row, the other off (no glitch at k T).
    for (on, off) in [
        ("fullP.onP", "fullP.onT"),
        ("fullT.onT", "fullT.onP"),
        ("fullCompl.onP", "fullCompl.onT"),
    ] {
        assert!(
            r.column(on).iter().all(|&v| v == 1.0),
            "{on} is not always on"
        );
        assert!(
            r.column(off).iter().all(|&v| v == 0.0),
            "{off} is not always off"
        );
    }
    // kappa = 0 in the signed mode: both valves stay closed the whole run.
    assert!(
        r.column("rest.onP")
            .iter()
            .chain(&r.column("rest.onT"))
            .all(|&v| v == 0.0)
    );
    // Duty average per period: the on-time integrated over period k is |kappa_k| T for the
    // signed command of the sign of kappa_k; in the complementary mode max(kappa_k, 0) T for P
    // and the rest of the period for T.
    for k in 0..20 {
        let (t0, t1) = (k as f64 * t_p, (k + 1) as f64 * t_p);
        let kap = kappa(k);
        let duty = |name: &str| {
            let (a, b) = (r.all_at(name, t0), r.all_at(name, t1));
            (b[0] - a[a.len() - 1]) / t_p
        };
        let cases = [
            ("onP_signed.y", kap.max(0.0)),
            ("onT_signed.y", (-kap).max(0.0)),
            ("onP_compl.y", kap.max(0.0)),
            ("onT_compl.y", 1.0 - kap.max(0.0)),
        ];
        for (name, want) in cases {
            let got = duty(name);
            assert!(
                (got - want).abs() < 1e-9,
                "period {k}: duty of {name} = {got}, kappa_k = {kap}, expected {want}"
            );
        }
    }
    // Over the 20 periods: sum of the positive kappa_k = 0.05 + 0.15 + ... + 0.95 = 5, times T.
    for (name, want) in [
        ("onP_signed.y", 0.05),
        ("onT_signed.y", 0.05),
        ("onP_compl.y", 0.05),
        ("onT_compl.y", 0.15),
    ] {
        let got = r.all_at(name, 0.2)[0];
        assert!(
            (got - want).abs() < 1e-9,
            "{name}(0.2) = {got}, expected {want}"
        );
    }
}

#[test]
fn pid_gives_the_filtered_derivative_kick_and_the_table_interpolates() {
    let r = simulate("HydroSim.Examples.ControllerSteps", 4.0);
    let (k, t_i, t_d, n, t0) = (2.0, 0.5, 0.02, 5.0, 0.1);
    let (t, y) = (r.time(), r.column("pid.y"));
    for i in 0..t.len() {
        // Rows after the step (the event at t0 appears twice: its left limit comes first).
        if t[i] > t0 {
            let tau = t[i] - t0;
            let want = k * (1.0 + tau / t_i + n * (-tau * n / t_d).exp());
            assert!(
                (y[i] - want).abs() < 1e-6 * want,
                "y({}) = {}, {want}",
                t[i],
                y[i]
            );
        } else if t[i] < t0 {
            assert_eq!(y[i], 0.0);
        }
    }
    // Table rows (0, 0), (1, 2), (2, 2), (3, -1), held outside.
    let table = |t: f64| match t {
        t if t <= 1.0 => 2.0 * t,
        t if t <= 2.0 => 2.0,
        t if t <= 3.0 => 2.0 - 3.0 * (t - 2.0),
        _ => -1.0,
    };
    for (t, y) in t.iter().zip(r.column("table.y")) {
        assert!((y - table(*t)).abs() < 1e-12, "table({t}) = {y}");
    }
}

#[test]
fn signal_blocks_variable_pump_and_flow_signal_follow_their_closed_forms() {
    let r = simulate("HydroSim.Examples.SignalBlocks", 1.0);
    let w = 4.0 * PI;
    let u = |t: f64| 0.2 + (w * t + 0.5).sin();
    // 2 integral of u from 0: 0.4 t + 2 (cos(0.5) - cos(w t + 0.5))/w.
    let integral = |t: f64| 0.4 * t + 2.0 * ((0.5f64).cos() - (w * t + 0.5).cos()) / w;
    let dead = |x: f64| (x - 0.5).max(0.0) + (x + 0.5).min(0.0);
    let cols = [
        "sine.y",
        "gain.y",
        "add.y",
        "deadZone.y",
        "integrator.y",
        "pump.q",
        "volume.p",
    ];
    let c: Vec<Vec<f64>> = cols.iter().map(|n| r.column(n)).collect();
    for (i, t) in r.time().iter().enumerate() {
        let t = *t;
        assert!((c[0][i] - u(t)).abs() < 1e-12, "sine({t})");
        assert!((c[1][i] - 3.0 * u(t)).abs() < 1e-12, "gain({t})");
        assert!((c[2][i] - (2.0 * u(t) - 1.0)).abs() < 1e-12, "add({t})");
        assert!((c[3][i] - dead(u(t))).abs() < 1e-12, "dead zone({t})");
        assert!(
            (c[4][i] - integral(t)).abs() < 1e-6,
            "integrator({t}) = {}, {}",
            c[4][i],
            integral(t)
        );
        // Variable pump: q = eta_v e D_max w with e = t (ramp over 1 s).
        assert!(
            (c[5][i] - 0.9 * t * 2e-6 * 100.0).abs() < 1e-15,
            "pump q({t})"
        );
        // Flow signal 1e-6 m3/s into 10 cm3: p = 1e5 + E 1e-6 t / V.
        let p = 1e5 + E_OIL * 1e-6 * t / 1e-5;
        assert!((c[6][i] - p).abs() < 1e-6 * p, "volume p({t})");
    }
    // Pump torque e D_max dp / eta_hm at e = 1.
    assert!(rel(r.last("pump.tau"), 2e-6 * 50e5 / 0.8) < 1e-12);
}

#[test]
fn trapezoid_and_table_trajectories_have_their_corners_and_areas() {
    // Trapezoid: offset 1, amplitude 2, rising 0.1, width 0.2, falling 0.1, period 0.5,
    // two periods from 0.1 s. Table: (0, 0), (0.2, 0.1), (0.5, 0.1), (0.7, 0) from 0.1 s.
    let trapezoid = |t: f64| {
        let tau = (t - 0.1) % 0.5;
        if !(0.1..1.1).contains(&t) {
            1.0
        } else if tau < 0.1 {
            1.0 + 2.0 * tau / 0.1
        } else if tau < 0.3 {
            3.0
        } else if tau < 0.4 {
            1.0 + 2.0 * (0.4 - tau) / 0.1
        } else {
            1.0
        }
    };
    let path = |t: f64| {
        let tau = t - 0.1;
        if tau <= 0.0 {
            0.0
        } else if tau < 0.2 {
            0.5 * tau
        } else if tau < 0.5 {
            0.1
        } else if tau < 0.7 {
            0.1 - 0.5 * (tau - 0.5)
        } else {
            0.0
        }
    };
    each_method("HydroSim.Examples.TrajectorySources", 1.5, |r, method| {
        for t in [
            0.05, 0.15, 0.25, 0.35, 0.45, 0.55, 0.62, 0.75, 0.83, 1.0, 1.3,
        ] {
            let y = r.at("trapezoid.y", t);
            assert!((y - trapezoid(t)).abs() < 1e-9, "{method:?} t = {t}: {y}");
            let s = r.at("path.y", t);
            assert!((s - path(t)).abs() < 1e-9, "{method:?} t = {t}: {s}");
        }
        // The area: t plus amplitude (width + (rising + falling)/2) = 0.6 per trapezoid.
        let area = r.last("area.y");
        assert!(
            (area - (1.5 + 2.0 * 0.6)).abs() < 1e-6,
            "{method:?}: {area}"
        );
        // The velocity jumps exactly at the corners and integrates to the position.
        let changes: Vec<f64> = r.changes("path.dy").iter().map(|c| c.0).collect();
        for corner in [0.1, 0.3, 0.6, 0.8] {
            assert!(
                changes.iter().any(|&t| (t - corner).abs() < 1e-9),
                "{method:?}: dy changes at {changes:?}, not at {corner}"
            );
        }
        for t in [0.2, 0.5, 0.7, 1.2] {
            let (stroke, s) = (r.at("stroke.y", t), r.at("path.y", t));
            assert!(
                (stroke - s).abs() < 1e-6,
                "{method:?} t = {t}: {stroke} vs {s}"
            );
        }
    });
}

#[test]
fn sampled_controllers_follow_their_difference_equations() {
    let r = simulate("HydroSim.Examples.SampledControl", 1.0);
    let t_s = 0.01;
    // An integrator under sampled P control: x_j = 1 - (1 - k T_s)^j at t_j, linear between.
    for (plant, k) in [("plant.y", 20.0_f64), ("plant2.y", 150.0)] {
        for j in 0..30 {
            let want = 1.0 - (1.0 - k * t_s).powi(j);
            let got = r.at(plant, j as f64 * t_s);
            assert!(
                (got - want).abs() < 1e-7,
                "{plant} j = {j}: {got} vs {want}"
            );
        }
        let (x1, x2) = (1.0 - (1.0 - k * t_s), 1.0 - (1.0 - k * t_s).powi(2));
        let mid = r.at(plant, 1.5 * t_s);
        assert!(
            (mid - 0.5 * (x1 + x2)).abs() < 1e-7,
            "{plant} between samples: {mid}"
        );
    }
    // Sampled PI, k = 2, T_i = T_t = 0.1, limit 1; e = 0.1, then -0.1 from 0.605 s. The
    // recurrence of its documentation, iterated here, gives the held output of each period.
    let (k, t_i, t_t) = (2.0, 0.1, 0.1);
    let mut x: f64 = 0.0;
    for j in 0..99 {
        let t_j = j as f64 * t_s;
        let e = if t_j < 0.605 { 0.1 } else { -0.1 };
        let y_unlimited = k * (e + x);
        let y = y_unlimited.clamp(-1.0, 1.0);
        x += t_s / t_i * e + t_s / t_t * (y - y_unlimited) / k;
        let got = r.at("pi.y", t_j + 0.5 * t_s);
        assert!((got - y).abs() < 1e-9, "pi j = {j}: {got} vs {y}");
        if j <= 40 {
            // Within the limits: the staircase 0.2 (1 + 0.1 j).
            assert!((y - 0.2 * (1.0 + 0.1 * j as f64)).abs() < 1e-12);
        }
    }
    // Out of the limit at the first sample after the error changed sign (no windup).
    assert!(r.at("pi.y", 0.615) < 1.0 && r.at("pi.y", 0.605) == 1.0);
}

#[test]
fn controllers_add_their_offset_before_the_limits() {
    // P: y = clamp(offset + k u); PI from x = 0: y = offset + k (u + u t/T_i) for u constant.
    let text = "model Offsets\n  HydroSim.Blocks.Constant u(k = 0.5);\n  \
                HydroSim.Blocks.P p(k = 2, offset = 0.25, yMax = 10);\n  \
                HydroSim.Blocks.P clamped(k = 2, offset = 0.75, yMax = 1.5);\n  \
                HydroSim.Blocks.PI pi(k = 2, T_i = 0.5, offset = -1, yMax = 10);\n\
                equation\n  connect(u.y, p.u);\n  connect(u.y, clamped.u);\n  connect(u.y, pi.u);\n\
                end Offsets;\n";
    let r = simulate_text(text, "Offsets", 1.0).unwrap_or_else(|e| panic!("{e}"));
    assert!((r.last("p.y") - 1.25).abs() < 1e-12);
    assert!((r.last("clamped.y") - 1.5).abs() < 1e-12);
    for t in [0.0, 0.5, 1.0] {
        let want = -1.0 + 2.0 * (0.5 + 0.5 * t / 0.5);
        assert!(
            (r.at("pi.y", t) - want).abs() < 1e-6,
            "t = {t}: {}",
            r.at("pi.y", t)
        );
    }
}
