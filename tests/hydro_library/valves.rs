//! HydroSim.Valves: switching, check, directional, reducing, relief and proportional
//! valves.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn switching_valve_ramps_its_stroke_opens_after_the_overlap_and_meters_by_the_root_law() {
    let r = simulate("HydroSim.Examples.SwitchingValveStep", 0.05);
    let (t0, t_sw, overlap) = (0.01, 1e-3, 0.5);
    // Linear stroke ramp s = (t - t0)/t_sw; no opening below the overlap.
    for frac in [0.1, 0.25, 0.45, 0.75, 0.95] {
        let t = t0 + frac * t_sw;
        let s = r.at("valve.s", t);
        assert!((s - frac).abs() < 1e-6, "s({t}) = {s}, ramp {frac}");
        let a = r.at("valve.a", t);
        let a_want = ((frac - overlap) / (1.0 - overlap)).max(0.0);
        assert!((a - a_want).abs() < 2e-6, "a({t}) = {a}, {a_want}");
    }
    assert_eq!(
        r.at("valve.q", t0 + 0.45 * t_sw),
        0.0,
        "opened in the overlap"
    );
    // Steady state: Q_N sqrt((p_S - p)/dp_N) = G (p - p_T).
    let (q_n, dp_n, g, p_s, p_t) = (10.0 / 60000.0, 5e5, 5.0 / 60000.0 / 50e5, 100e5, 1e5);
    let p = bisect(
        |p| q_n * ((p_s - p) / dp_n).sqrt() - g * (p - p_t),
        p_t,
        p_s,
    );
    assert!(
        rel(r.last("volume.p"), p) < 1e-6,
        "p = {}, steady {p}",
        r.last("volume.p")
    );
}

#[test]
fn pwm_drives_the_switching_valve_through_its_stroke_ramp_and_overlap() {
    let r = simulate("HydroSim.Examples.PWMValve", 0.05);
    let (t_p, kappa, t_sw, overlap) = (0.01, 0.3, 1e-3, 0.5);
    for k in 1..5 {
        let (t0, t1) = (k as f64 * t_p, k as f64 * t_p + kappa * t_p);
        // Rising ramp s = (t - t0)/t_sw after the command edge, falling ramp 1 - (t - t1)/t_sw
        // after the off edge (the ramp ends where the tracking law takes over, at 1 %
        // from the target).
        for frac in [0.1, 0.3, 0.45, 0.55, 0.7, 0.9] {
            for (t, s_want) in [(t0 + frac * t_sw, frac), (t1 + frac * t_sw, 1.0 - frac)] {
                let s = r.at("valve.s", t);
                assert!((s - s_want).abs() < 1e-6, "s({t}) = {s}, ramp {s_want}");
                let a = r.at("valve.a", t);
                let a_want = ((s_want - overlap) / (1.0 - overlap)).max(0.0);
                assert!((a - a_want).abs() < 2e-6, "a({t}) = {a}, expected {a_want}");
                if a_want == 0.0 {
                    assert_eq!(r.at("valve.q", t), 0.0, "flow at {t} inside the overlap");
                }
            }
        }
        // Fully open in between, closed after the falling ramp until the next period.
        let a_mid = r.at("valve.a", t0 + 2e-3);
        assert!((a_mid - 1.0).abs() < 1e-6, "a({}) = {a_mid}", t0 + 2e-3);
        for t in [t1 + 1.5e-3, t1 + 4e-3, t0 + t_p] {
            assert_eq!(r.at("valve.a", t), 0.0, "a({t})");
        }
        // Closed: the volume discharges through the laminar load with V/(G E).
        let (g, v, p_t) = (5.0 / 60000.0 / 50e5, 1e-4, 1e5);
        let (ta, tb) = (t1 + 1.5e-3, t0 + t_p);
        let ratio = (r.at("volume.p", tb) - p_t) / (r.at("volume.p", ta) - p_t);
        let want = (-g * E_OIL / v * (tb - ta)).exp();
        assert!(
            rel(ratio, want) < 1e-6,
            "discharge ratio {ratio}, exp {want}"
        );
    }
    // kappa = 0.04: a 0.4 ms command moves the stroke to 0.4 only, below the overlap: the
    // valve never opens.
    let opts = SimulateOptions {
        sets: vec![("duty.k".into(), 0.04)],
        ..SimulateOptions::default()
    };
    let r = simulate_with("HydroSim.Examples.PWMValve", 0.05, &opts);
    let s_max = r.column("valve.s").iter().cloned().fold(0.0, f64::max);
    assert!((s_max - 0.4).abs() < 1e-6, "largest stroke {s_max}");
    assert!(r.column("valve.q").iter().all(|&q| q == 0.0));
    assert!(
        rel(r.last("volume.p"), 1e5) < 1e-12,
        "p = {}",
        r.last("volume.p")
    );
}

/// The switching instants of a relay on `f`: starting off, on at the first time f rises
/// above `on`, off at the first time after that it falls below `off` (scan at 1e-6 s, then
/// bisection).
fn relay_instants(f: impl Fn(f64) -> f64, on: f64, off: f64, stop: f64) -> Vec<(f64, f64)> {
    let (mut out, mut state, h) = (Vec::new(), false, 1e-6);
    let n = (stop / h) as usize;
    for i in 0..n {
        let (a, b) = (i as f64 * h, (i + 1) as f64 * h);
        let level = if state { off } else { on };
        let crossed = if state { f(b) < level } else { f(b) > level };
        if crossed {
            let t = bisect(|t| f(t) - level, a, b);
            state = !state;
            out.push((t, if state { 1.0 } else { 0.0 }));
        }
    }
    out
}

#[test]
fn check_valve_with_hysteresis_does_not_chatter_under_a_ripple_around_its_cracking_pressure() {
    // dp = p_in - p_T = 1 bar + 1 bar sin(pi t - pi/2) + 0.05 bar sin(2 pi 200 t)
    let dp = |t: f64| 1e5 + 1e5 * (PI * t - PI / 2.0).sin() + 0.05e5 * (2.0 * PI * 200.0 * t).sin();
    let k = 1.0 / 60000.0 / 1e5f64.sqrt();
    let r = simulate("HydroSim.Examples.CheckValveRipple", 4.0);
    // Opens where dp first exceeds 1 bar, closes where it first falls below 0.8 bar: twice
    // per 2 s period, the ripple (0.1 bar peak to peak) is inside the hysteresis.
    let want = relay_instants(dp, 1e5, 0.8e5, 4.0);
    assert_eq!(want.len(), 4, "{want:?}");
    let got = r.changes("check.open");
    assert_eq!(got.len(), 4, "switches {got:?}, expected {want:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!(
            (g.0 - w.0).abs() < 1e-9 && g.1 == w.1,
            "switch {g:?}, expected {w:?}"
        );
    }
    // Open: the root law K sqrt(dp) (dp >= 0.8 bar, far above dp_tr); closed: no flow.
    let (open, q, dpc) = (
        r.column("check.open"),
        r.column("check.q"),
        r.column("check.dp"),
    );
    for i in 0..q.len() {
        let want_q = if open[i] == 1.0 {
            k * dpc[i].sqrt()
        } else {
            0.0
        };
        assert!(
            (q[i] - want_q).abs() <= 1e-12 * k * 2e5f64.sqrt(),
            "q = {} at row {i}",
            q[i]
        );
    }
    // Without hysteresis the same valve switches at every crossing of 1 bar: it chatters.
    let opts = SimulateOptions {
        sets: vec![("check.dp_hyst".into(), 0.0)],
        ..SimulateOptions::default()
    };
    let r = simulate_with("HydroSim.Examples.CheckValveRipple", 4.0, &opts);
    let want = relay_instants(dp, 1e5, 1e5, 4.0);
    assert!(want.len() > 40, "{} crossings", want.len());
    let got = r.changes("check.open");
    assert_eq!(got.len(), want.len(), "switches without hysteresis");
    for (g, w) in got.iter().zip(&want) {
        assert!(
            (g.0 - w.0).abs() < 1e-9 && g.1 == w.1,
            "switch {g:?}, expected {w:?}"
        );
    }
}

#[test]
fn check_valve_never_flows_backwards_and_meters_by_the_root_law_when_open() {
    let r = simulate("HydroSim.Examples.CheckValveVolume", 0.4);
    let (dp, q) = (r.column("check.dp"), r.column("check.q"));
    let k = 20.0 / 60000.0 / 5e5f64.sqrt();
    let (p_crack, dp_open, dp_tr) = (0.0, 0.1e5, 0.01 * 5e5);
    // The documented law: a = x^2 (3 - 2x), x = clamp((dp - p_crack)/dp_open, 0, 1), and the
    // C1-regularised root (exact root above dp_tr, cubic sqrt(dp_tr) x (5 - x^2)/4 below).
    let root = |dp: f64| {
        if dp.abs() >= dp_tr {
            dp.signum() * dp.abs().sqrt()
        } else {
            let x = dp / dp_tr;
            dp_tr.sqrt() * x * (5.0 - x * x) / 4.0
        }
    };
    let (mut closed, mut partly, mut open) = (0, 0, 0);
    for i in 0..dp.len() {
        if dp[i] <= p_crack {
            assert_eq!(q[i], 0.0, "backward flow {} at dp = {}", q[i], dp[i]);
            closed += 1;
        } else {
            let x = ((dp[i] - p_crack) / dp_open).min(1.0);
            let want = x * x * (3.0 - 2.0 * x) * k * root(dp[i]);
            assert!(
                rel(q[i], want) < 1e-9,
                "dp = {}: q = {}, check-valve law {want}",
                dp[i],
                q[i]
            );
            if x < 1.0 { partly += 1 } else { open += 1 }
        }
    }
    assert!(
        closed > 100 && partly > 100 && open >= 1,
        "closed rows {closed}, partly open {partly}, fully open {open}"
    );
    // Pumped up close to the 100 bar peak, then only the drain lowers the pressure.
    let p_max = r
        .column("volume.p")
        .iter()
        .copied()
        .fold(f64::MIN, f64::max);
    assert!(p_max > 95e5, "peak {p_max}");
}

#[test]
fn directional_valve_meters_and_its_centre_positions_connect_the_right_ports() {
    let r = simulate("HydroSim.Examples.DirectionalValveCircuits", 0.2);
    let k = 10.0 / 60000.0 / 5e5f64.sqrt();
    let (g, p_s, p_t) = (2.0 / 60000.0 / 50e5, 100e5, 1e5);
    // Closed centre at s = 0.5: 0.5 K sqrt(p_S - p_A) = G (p_A - p_T), G (p_S - p_B) = 0.5 K sqrt(p_B - p_T).
    let p_a = bisect(|p| 0.5 * k * (p_s - p).sqrt() - g * (p - p_t), p_t, p_s);
    let p_b = bisect(|p| g * (p_s - p) - 0.5 * k * (p - p_t).sqrt(), p_t, p_s);
    assert!(
        rel(r.last("vA.p"), p_a) < 1e-6,
        "p_A = {}, {p_a}",
        r.last("vA.p")
    );
    assert!(
        rel(r.last("vB.p"), p_b) < 1e-6,
        "p_B = {}, {p_b}",
        r.last("vB.p")
    );
    // Open centre at rest: A and B between equal edges to P and T.
    for name in ["oA.p", "oB.p"] {
        assert!(
            rel(r.last(name), (p_s + p_t) / 2.0) < 1e-6,
            "{name} = {}",
            r.last(name)
        );
    }
    // Tandem centre at rest: the pump flow Q returns through P -> T, p_P = p_T + (Q/K_c)^2,
    // and A, B stay at their blocked pressures.
    let q = 5.0 / 60000.0;
    let p_p = p_t + (q / k).powi(2);
    assert!(
        rel(r.last("vP.p"), p_p) < 1e-6,
        "p_P = {}, {p_p}",
        r.last("vP.p")
    );
    assert_eq!(r.last("tA.p"), 30e5);
    assert_eq!(r.last("tB.p"), 20e5);
}

#[test]
fn directional_valve_overlap_is_a_dead_band_and_an_underlap_connects_all_ports_centred() {
    let r = simulate("HydroSim.Examples.DirectionalValveLap", 0.3);
    let k = 10.0 / 60000.0 / 5e5f64.sqrt();
    let (g, p_s, p_t, v) = (2.0 / 60000.0 / 50e5, 100e5, 1e5, 1e-5);
    // Overlap 0.1 at s = 0.05: every edge closed, A drains through its load alone,
    // p_A = p_T + (50 bar - p_T) exp(-G E t/V).
    assert!(r.column("inside.q_PA").iter().all(|&q| q == 0.0));
    for t in [0.01, 0.05] {
        let want = p_t + (50e5 - p_t) * (-g * E_OIL * t / v).exp();
        assert!(
            (r.at("iA.p", t) - want).abs() < 1e-6 * (50e5 - p_t),
            "t = {t}: p_A = {}, closed edges {want}",
            r.at("iA.p", t)
        );
    }
    // Overlap 0.1 at s = 0.5: P -> A open by (0.5 - 0.1)/(1 - 0.1).
    let a = 0.4 / 0.9;
    let p_a = bisect(|p| a * k * (p_s - p).sqrt() - g * (p - p_t), p_t, p_s);
    assert!(
        rel(r.last("oA.p"), p_a) < 1e-6,
        "p_A = {}, {p_a}",
        r.last("oA.p")
    );
    // Underlap 0.05 centred: all edges open by 0.05/1.05; blocked A and B sit halfway and
    // P -> A -> T and P -> B -> T pass a_0 K sqrt((p_S - p_T)/2) each.
    let a0 = 0.05 / 1.05;
    for name in ["uA.p", "uB.p"] {
        assert!(
            rel(r.last(name), (p_s + p_t) / 2.0) < 1e-9,
            "{name} = {}",
            r.last(name)
        );
    }
    let q_centre = 2.0 * a0 * k * ((p_s - p_t) / 2.0).sqrt();
    assert!(rel(r.last("underlapped.port_P.q"), q_centre) < 1e-9);
}

#[test]
fn reducing_valve_holds_its_set_pressure_and_flow_control_holds_its_flow() {
    let r = simulate("HydroSim.Examples.PressureAndFlowControl", 1.0);
    let (p_s, p_t, p_set, band) = (100e5, 1e5, 50e5, 2e5);
    let k = 20.0 / 60000.0 / 5e5f64.sqrt();
    let g = 5.0 / 60000.0 / 50e5;
    // a((p_set - p)/band) K sqrt(p_S - p) = G (p - p_T), p within the band below p_set.
    let p = bisect(
        |p| smoothstep((p_set - p) / band) * k * (p_s - p).sqrt() - g * (p - p_t),
        p_set - band,
        p_set,
    );
    assert!(
        rel(r.last("reduced.p"), p) < 1e-6,
        "p = {}, {p}",
        r.last("reduced.p")
    );
    // Flow control: q = Q_set min(1, sqrt(dp/dp_min)); the back pressure ramps from 1 to 99 bar.
    let (q_set, dp_min) = (2.0 / 60000.0, 5e5);
    let (dp, q) = (r.column("flowControl.dp"), r.column("flowControl.q"));
    let (mut held, mut orifice) = (0, 0);
    for i in 0..dp.len() {
        let want = q_set * (dp[i] / dp_min).sqrt().min(1.0);
        assert!(
            rel(q[i], want) < 1e-9,
            "dp = {}: q = {}, {want}",
            dp[i],
            q[i]
        );
        if dp[i] > dp_min {
            held += 1
        } else {
            orifice += 1
        }
    }
    assert!(
        held > 1000 && orifice > 100,
        "{held} held, {orifice} orifice rows"
    );
}

#[test]
fn check_valve_plate_follows_the_pt2_step_response_up_to_its_stroke_limiter() {
    let r = simulate("HydroSim.Examples.CheckValvePlateStep", 5e-3);
    let (w, d, t0) = (2.0 * PI * 1000.0, 0.7f64, 1e-3);
    let w_d = w * (1.0 - d * d).sqrt();
    let pt2 = |t: f64| {
        1.0 - (-d * w * t).exp() * ((w_d * t).cos() + d / (1.0 - d * d).sqrt() * (w_d * t).sin())
    };
    let (t, x) = (r.time(), r.column("check.x"));
    let mut reached = None;
    for i in 0..t.len() {
        if t[i] <= t0 {
            assert_eq!(x[i], 0.0, "plate lifted before the step at {}", t[i]);
        } else if reached.is_none() {
            if x[i] >= 1.0 {
                reached = Some(t[i] - t0);
            } else {
                assert!(
                    (x[i] - pt2(t[i] - t0)).abs() < 1e-6,
                    "x({}) = {}, PT2 {}",
                    t[i],
                    x[i],
                    pt2(t[i] - t0)
                );
            }
        }
    }
    // The PT2 first reaches 1 where tan(w_d t) = -sqrt(1 - D^2)/D, i.e. at
    // t = (pi - atan(sqrt(1 - D^2)/D))/w_d.
    let t_reach = (PI - ((1.0 - d * d).sqrt() / d).atan()) / w_d;
    let reached = reached.expect("the plate never reached its limiter");
    assert!(
        (reached - t_reach).abs() <= 1.5e-6,
        "limiter reached after {reached} s, PT2 {t_reach} s"
    );
    // The limiter only lets it in by a fraction of a per cent and then holds it fully open.
    let x_max = x.iter().copied().fold(f64::MIN, f64::max);
    assert!(x_max < 1.001, "plate went {x_max} into the limiter");
    assert!((r.last("check.x") - 1.0).abs() < 1e-6);
    let k = 20.0 / 60000.0 / 5e5f64.sqrt();
    assert!(rel(r.last("check.q"), k * 49e5f64.sqrt()) < 1e-6);
}

#[test]
fn proportional_drive_holds_the_load_with_the_leakage_offset_of_the_p_controller() {
    let r = simulate("HydroSim.Examples.ProportionalDrive", 3.0);
    let (a1, a2) = areas();
    let (p_s, p_t, m, g, k_p) = (100e5, 8e5, 20.0, 9.81, 20.0);
    let p_hold = (p_s * a2 + m * g) / a1;
    let k = 10.0 / 60000.0 / 5e5f64.sqrt();
    let g_leak = 0.2 / 60000.0 / 100e5;
    // At rest: K y sqrt(p_S - p_hold) + G (p_S - p_hold) = G (p_hold - p_T), and y = K_P e.
    let y_ss = g_leak * (2.0 * p_hold - p_s - p_t) / (k * (p_s - p_hold).sqrt());
    let e_ss = y_ss / k_p;
    let e = 0.11 - r.last("load.s");
    // The smooth friction is a damper of slope ~r_H/v_reg = 4e6 N s/m near rest, so after 3 s
    // the load still creeps at ~2e-7 m/s; measured: error 6.935e-5 m vs 6.930e-5 m (8e-4).
    assert!(
        rel(e, e_ss) < 2e-3,
        "position error {e} m, leakage offset y_ss/K_P = {e_ss} m"
    );
    assert!(
        rel(r.last("cylinder.p_A"), p_hold) < 5e-4,
        "p_A = {}",
        r.last("cylinder.p_A")
    );
    // The valve takes G (p_hold - p_T) from the supply at rest (what the A -> T edge leaks).
    let q_rest = g_leak * (p_hold - p_t);
    assert!(
        rel(r.last("valve.port_P.q"), q_rest) < 5e-4,
        "supply flow at rest {}, G (p_hold - p_T) = {q_rest}",
        r.last("valve.port_P.q")
    );
    // A P loop this slow (velocity gain ~11 1/s, spool 30 Hz) does not overshoot the reference.
    let x_max = r.column("load.s").iter().copied().fold(f64::MIN, f64::max);
    assert!(x_max < 0.11, "overshoot to {x_max}");
}

/// The smoothstep opening of the check and relief valves: x^2 (3 - 2x), x clamped to [0, 1].
fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

#[test]
fn relief_valves_crack_at_the_set_pressure_and_pass_the_pump_flow() {
    let r = simulate("HydroSim.Examples.ReliefValveVolume", 0.5);
    let (q, v, p_t, p_set, band) = (10.0 / 60000.0, 1e-4, 1e5, 100e5, 5e5);
    let k = 20.0 / 60000.0 / 5e5f64.sqrt();
    // Closed until dp = p_set: the volume fills at q E / V from 1 bar (relative dp from tank).
    let t_crack = (p_set + p_t - 1e5) * v / (E_OIL * q);
    let t = r.time();
    let p = r.column("volume.p");
    for i in 0..t.len() {
        if t[i] < 0.99 * t_crack {
            let want = 1e5 + q * E_OIL / v * t[i];
            assert!(
                (p[i] - want).abs() < 1e-6 * p_set,
                "t = {}: p = {}, closed valve {want}",
                t[i],
                p[i]
            );
        }
    }
    // Steady state: the valve passes the pump flow, smoothstep((p - p_T - p_set)/band) K sqrt(p - p_T) = q.
    let p_ss = bisect(
        |p| smoothstep((p - p_t - p_set) / band) * k * (p - p_t).sqrt() - q,
        p_set + p_t + 1.0,
        p_set + p_t + band,
    );
    for name in ["volume.p", "volume2.p"] {
        assert!(
            rel(r.last(name), p_ss) < 1e-6,
            "{name} = {}, steady {p_ss}",
            r.last(name)
        );
    }
    // The lagging valve opens late, so it overshoots the static one.
    let peak2 = r
        .column("volume2.p")
        .iter()
        .copied()
        .fold(f64::MIN, f64::max);
    let peak1 = p.iter().copied().fold(f64::MIN, f64::max);
    assert!(
        peak2 > p_ss + 1e5 && peak1 < p_ss + 1e3,
        "peaks {peak1} {peak2}, steady {p_ss}"
    );
}

#[test]
fn proportional_valve_leaks_at_rest_and_meters_at_half_stroke() {
    let g = 0.2 / 60000.0 / 100e5;
    let (p_s, p_t, v) = (100e5, 8e5, 1e-5);
    let r = simulate("HydroSim.Examples.ProportionalValveRest", 0.2);
    // Two equal leaks: (V/E) dp/dt = G (p_S - p) - G (p - p_T), p -> (p_S + p_T)/2 with
    // tau = V/(2 G E).
    let (p_inf, tau) = ((p_s + p_t) / 2.0, v / (2.0 * g * E_OIL));
    let worst = r
        .time()
        .iter()
        .zip(r.column("chamber.p"))
        .map(|(t, p)| (p - (p_inf + (1e5 - p_inf) * (-t / tau).exp())).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-6 * p_s, "max deviation {worst} Pa");
    // Consumption at rest: G (p_S - p_T)/2 out of the supply.
    let q_rest = g * (p_s - p_t) / 2.0;
    assert!(
        rel(-r.last("supply.port.q"), q_rest) < 1e-6,
        "supply flow at rest {}, G (p_S - p_T)/2 = {q_rest}",
        -r.last("supply.port.q")
    );
    let r = simulate("HydroSim.Examples.ProportionalValveMetering", 0.3);
    let k = 10.0 / 60000.0 / 5e5f64.sqrt();
    let g_load = 5.0 / 60000.0 / 50e5;
    let p_ss = bisect(
        |p| 0.5 * k * (p_s - p).sqrt() + g * (p_s - p) - g * (p - p_t) - g_load * (p - p_t),
        p_t,
        p_s,
    );
    assert!(
        rel(r.last("chamber.p"), p_ss) < 1e-6,
        "p_A = {}, steady {p_ss}",
        r.last("chamber.p")
    );
    assert!((r.last("valve.y") - 0.5).abs() < 1e-6);
}
