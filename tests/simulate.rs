//! Simulations against physics: every expected number here comes from an analytic solution
//! (or a hand-derived steady state), never from an earlier run.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

#[path = "common/results.rs"]
mod results;
use results::Results;

impl Results {
    /// Times that appear twice in a row: the left and right limits of an event.
    fn event_times(&self) -> Vec<f64> {
        let t = self.time();
        t.windows(2)
            .filter(|w| w[0] == w[1])
            .map(|w| w[0])
            .collect()
    }
}

fn simulate_with(target: &str, opts: &SimulateOptions) -> Results {
    let mut report = Report::new();
    let flat = report.flatten(target, None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let mut csv = Vec::new();
    let outcome = report
        .simulate(flat, opts, &mut csv)
        .unwrap_or_else(|| panic!("{}", report.render()));
    assert!(outcome.failure.is_none(), "{target}: {:?}", outcome.failure);
    // A run the model (or the event iteration: "did not settle") ended early has no failure
    // but is not a result: it must have reached its stop time, and so must its last row.
    let stop = outcome.options.stop;
    assert!(
        outcome.stats.terminated.is_none(),
        "{target}: terminated at t = {}: {:?}",
        outcome.stats.end_time,
        outcome.stats.terminated
    );
    assert_eq!(
        outcome.stats.end_time, stop,
        "{target}: the run ended at t = {}, before its stop time {stop}",
        outcome.stats.end_time
    );
    let r = Results::from_csv(&String::from_utf8(csv).expect("utf-8"));
    let last = r.rows.last().map(|r| r[0]);
    assert_eq!(
        last,
        Some(stop),
        "{target}: the last row is not at the stop time"
    );
    r
}

fn simulate(target: &str) -> Results {
    simulate_with(target, &SimulateOptions::default())
}

#[test]
fn exponential_decay_matches_the_analytic_solution() {
    let r = simulate("tests/simulate/Decay.mo");
    let (t, x) = (r.time(), r.column("x"));
    let worst = t
        .iter()
        .zip(&x)
        .map(|(t, x)| (x - 3.0 * (-2.5 * t).exp()).abs())
        .fold(0.0, f64::max);
    assert!(worst < 3e-5, "max error {worst}");
    assert_eq!(*t.last().unwrap(), 2.0);
}

#[test]
fn oscillator_keeps_its_amplitude_over_20_periods() {
    let r = simulate("tests/simulate/Oscillator.mo");
    let (t, x) = (r.time(), r.column("x"));
    let last_period: Vec<f64> = t
        .iter()
        .zip(&x)
        .filter(|(t, _)| **t >= 19.0)
        .map(|(_, x)| x.abs())
        .collect();
    let amplitude = last_period.iter().copied().fold(0.0, f64::max);
    assert!(
        (amplitude - 1.0).abs() < 0.01,
        "amplitude after 20 periods {amplitude}"
    );
    let phase_error = t
        .iter()
        .zip(&x)
        .map(|(t, x)| (x - (2.0 * std::f64::consts::PI * t).cos()).abs())
        .fold(0.0, f64::max);
    assert!(
        phase_error < 0.02,
        "max deviation from cos(w t): {phase_error}"
    );
}

/// Times where `v` crosses zero upwards, by linear interpolation between rows.
fn upward_crossings(t: &[f64], v: &[f64]) -> Vec<f64> {
    (1..t.len())
        .filter(|&i| v[i - 1] < 0.0 && v[i] >= 0.0)
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * (-v[i - 1]) / (v[i] - v[i - 1]))
        .collect()
}

#[test]
fn gas_spring_and_mass_oscillate_at_the_linearised_natural_frequency() {
    let r = simulate("Examples.GasSpringMass");
    let crossings = upward_crossings(&r.time(), &r.column("v"));
    assert!(crossings.len() >= 10, "{} periods", crossings.len());
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    // Linearised about the holding pressure (../shared/rigs.md): C = V_G/(kappa p) + (V_A - V_G)/E.
    let (m, g, d_p, d_r, p_s) = (20.0, 9.81, 0.032f64, 0.020f64, 100e5);
    let (e_oil, v_a, p_0g, kappa) = (1.4e9, 0.04e-3, 40e5, 1.4f64);
    let pi = std::f64::consts::PI;
    let (a1, a2) = (
        pi / 4.0 * d_p.powi(2),
        pi / 4.0 * (d_p.powi(2) - d_r.powi(2)),
    );
    let p = (p_s * a2 + m * g) / a1;
    let v_g = v_a * (p_0g / p).powf(1.0 / kappa);
    let c = v_g / (kappa * p) + (v_a - v_g) / e_oil;
    let f_expected = (a1 * a1 / (m * c)).sqrt() / (2.0 * pi);
    let f = 1.0 / period;
    assert!(
        (f - f_expected).abs() / f_expected < 0.005,
        "f = {f} Hz, linearised {f_expected} Hz"
    );
    // The push v(0) = v_0 from the holding position: x = v_0/w sin(w t) in the linearised
    // model (the pressure swing, about 0.4 % of p, keeps it linear). The frequency above comes
    // from v alone; x is the integral of v and must have the amplitude that goes with it.
    let v_0 = 0.01;
    let amplitude = r.column("x").iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let expected = v_0 / (2.0 * pi * f_expected);
    assert!(
        (amplitude - expected).abs() / expected < 0.01,
        "x amplitude {amplitude} m, v_0/w = {expected} m"
    );
}

#[test]
fn bouncing_ball_hits_the_ground_at_the_analytic_times() {
    let r = simulate("tests/simulate/BouncingBall.mo");
    let (g, e, h0) = (9.81f64, 0.8f64, 1.0f64);
    let t1 = (2.0 * h0 / g).sqrt();
    let mut expected = vec![t1];
    let mut speed = g * t1;
    for _ in 0..3 {
        speed *= e;
        expected.push(expected.last().unwrap() + 2.0 * speed / g);
    }
    // Impacts: events at which the velocity jumps from falling to rising. (The ball leaving
    // h = 0 just after is an event too, where nothing changes.)
    let (t, v) = (r.time(), r.column("v"));
    let impacts: Vec<f64> = (1..t.len())
        .filter(|&i| t[i] == t[i - 1] && v[i - 1] < 0.0 && v[i] > 0.0)
        .map(|i| t[i])
        .collect();
    assert!(impacts.len() >= 4, "impacts {impacts:?}");
    for (got, want) in impacts.iter().zip(&expected) {
        assert!(
            (got - want).abs() < 1e-6,
            "impact at {got}, analytic {want}"
        );
    }
    for w in impacts.windows(1) {
        let i = t.iter().position(|x| *x == w[0]).unwrap();
        assert!(
            (v[i + 1] + 0.8 * v[i]).abs() < 1e-9,
            "reinit(v, -e*pre(v)) at {}",
            w[0]
        );
    }
    let bounces = r.column("bounces");
    assert_eq!(*bounces.last().unwrap(), impacts.len() as f64);
}

#[test]
fn pwm_valve_switches_exactly_and_follows_the_piecewise_exponential() {
    let r = simulate("tests/simulate/PwmVolume.mo");
    let (period, duty) = (0.01, 0.3);
    let mut switching = Vec::new();
    for k in 0..10 {
        let on = k as f64 * period;
        if k > 0 {
            switching.push(on);
        }
        switching.push(on + duty * period);
    }
    // the sample at the stop time is an event too (it opens the valve for no time)
    switching.push(10.0 * period);
    // Each event instant is two rows, left and right limit; at every one the valve flips
    // (a row pair where nothing changes would be an event the model does not have).
    let events = r.event_times();
    assert_eq!(events.len(), switching.len(), "events {events:?}");
    let (t, t_on, u) = (r.time(), r.column("tOn"), r.column("u"));
    for (got, want) in events.iter().zip(&switching) {
        assert!(
            (got - want).abs() < 1e-9,
            "switch at {got}, expected {want}"
        );
        let i = t.iter().position(|x| x == got).unwrap();
        assert_ne!(u[i], u[i + 1], "the valve does not switch at {got}");
    }
    // The sample instants k period: tOn = time there, so tOn jumps from (k-1) period to
    // k period and the valve opens; duty period later it closes with tOn unchanged.
    assert_eq!((t_on[0], u[0]), (0.0, 1.0), "at the start");
    for k in 1..10 {
        let on = k as f64 * period;
        let i = t
            .windows(2)
            .position(|w| w[0] == w[1] && (w[0] - on).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no event at the sample instant {on}"));
        assert!(
            (t_on[i] - (on - period)).abs() < 1e-9 && (t_on[i + 1] - on).abs() < 1e-9,
            "sample {k} at {}: tOn {} -> {}, expected {} -> {on}",
            t[i],
            t_on[i],
            t_on[i + 1],
            on - period
        );
        assert_eq!((u[i], u[i + 1]), (0.0, 1.0), "the valve opens at {on}");
        let off = on + duty * period;
        let j = t
            .windows(2)
            .position(|w| w[0] == w[1] && (w[0] - off).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no event at the closing instant {off}"));
        assert_eq!((u[j], u[j + 1]), (1.0, 0.0), "the valve closes at {off}");
        assert!(
            (t_on[j] - on).abs() < 1e-9 && t_on[j + 1] == t_on[j],
            "tOn at the closing {off}: {} -> {}",
            t_on[j],
            t_on[j + 1]
        );
    }
    // Exact solution: p' = b u - a p, piecewise exponential between the switching instants.
    let (e, v, q_in, res) = (1.4e9, 1e-4, 1e-4, 2.8e10);
    let (a, b) = (e / (v * res), e * q_in / v);
    let exact = |t: f64| {
        let (mut p, mut t0) = (0.0, 0.0);
        loop {
            let k = (t0 / period + 1e-9).floor();
            let phase_on = t0 - k * period < duty * period - 1e-12;
            let end = if phase_on {
                k * period + duty * period
            } else {
                (k + 1.0) * period
            };
            let u = if phase_on { 1.0 } else { 0.0 };
            let target = b * u / a;
            let until = end.min(t);
            p = target + (p - target) * (-a * (until - t0)).exp();
            if until >= t {
                return p;
            }
            t0 = end;
        }
    };
    let (t, p) = (r.time(), r.column("p"));
    let scale = q_in * res;
    let worst = t
        .iter()
        .zip(&p)
        .map(|(t, p)| (p - exact(*t)).abs() / scale)
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-5,
        "max relative deviation from the exact solution {worst}"
    );
}

#[test]
fn a_sample_clock_alone_fires_at_every_instant() {
    let r = simulate("tests/simulate/SampleCounter.mo");
    let period = 0.1;
    let (t, n, t_last, x) = (r.time(), r.column("n"), r.column("tLast"), r.column("x"));
    // The initial instant is the sample k = 0: n = 1, tLast = 0 from the first row on.
    assert_eq!((n[0], t_last[0]), (1.0, 0.0), "at the start");
    for k in 1..10 {
        let at = k as f64 * period;
        let i = t
            .windows(2)
            .position(|w| w[0] == w[1] && (w[0] - at).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no event at the sample instant {at}"));
        assert_eq!(
            (n[i], n[i + 1]),
            (k as f64, k as f64 + 1.0),
            "n at the sample {at}"
        );
        assert!(
            (t_last[i + 1] - at).abs() < 1e-9,
            "tLast after the sample {at}: {}",
            t_last[i + 1]
        );
    }
    // der(x) = n, n = k + 1 on [k period, (k + 1) period): x(1) = period (1 + 2 + ... + 10).
    let x_end = period * (1..=10).sum::<i32>() as f64;
    assert!(
        (x.last().unwrap() - x_end).abs() < 1e-6,
        "x(1) = {}, expected {x_end}",
        x.last().unwrap()
    );
}

#[test]
fn orifices_in_series_settle_at_the_algebraic_pressure() {
    let r = simulate("tests/simulate/Orifices.mo");
    let p = *r.column("p").last().unwrap();
    let (ps, pt, k1, k2) = (100e5, 1e5, 2e-7f64, 3e-7f64);
    // K1^2 (ps - p) = K2^2 (p - pt)
    let expected = (k1 * k1 * ps + k2 * k2 * pt) / (k1 * k1 + k2 * k2);
    assert!(
        (p - expected).abs() / expected < 1e-4,
        "p = {p}, expected {expected}"
    );
    let (q1, q2) = (
        *r.column("q1").last().unwrap(),
        *r.column("q2").last().unwrap(),
    );
    assert!((q1 - q2).abs() / q1 < 1e-4, "flows {q1} {q2}");
}

#[test]
fn delay_line_surge_is_joukowsky_and_the_reflection_returns_after_2l_over_c() {
    let r = simulate("tests/simulate/WaterHammer.mo");
    let (rho, c, l, v0, p0, t_c) = (870.0, 1200.0, 1.2, 1.0, 50e5, 0.002);
    let joukowsky = rho * c * v0;
    let (t, p_b) = (r.time(), r.column("p_B"));
    let surge = p_b.iter().copied().fold(f64::MIN, f64::max) - p0;
    assert!(
        (surge - joukowsky).abs() / joukowsky < 0.005,
        "surge {surge} Pa, Joukowsky {joukowsky} Pa"
    );
    // The relief wave arrives back at the valve 2L/c after closing: p_B falls below p0.
    let back = t
        .iter()
        .zip(&p_b)
        .find(|(t, p)| **t > t_c && **p < p0 - 0.5 * joukowsky)
        .map(|(t, _)| *t);
    let back = back.expect("the reflected wave never arrived");
    let expected = 2.0 * l / c;
    assert!(
        ((back - t_c) - expected).abs() / expected < 0.01,
        "reflection after {} s, 2L/c = {expected} s",
        back - t_c
    );
}

#[test]
fn set_overrides_a_parameter_and_dependent_parameters_follow() {
    let opts = SimulateOptions {
        sets: vec![("k".into(), 1.0)],
        ..SimulateOptions::default()
    };
    let r = simulate_with("tests/simulate/Decay.mo", &opts);
    let x = *r.column("x").last().unwrap();
    assert!((x - 3.0 * (-2.0f64).exp()).abs() < 3e-5, "x(2) = {x}");
}

#[test]
fn vars_selects_the_columns_and_their_values() {
    let opts = SimulateOptions {
        vars: vec!["p*".into()],
        ..SimulateOptions::default()
    };
    let selected = simulate_with("tests/simulate/WaterHammer.mo", &opts);
    assert_eq!(selected.names, ["time", "p_A", "p_B"]);
    // The selected columns are the full run's columns of those names, row by row (the
    // selection changes what is written, not what is computed).
    let full = simulate("tests/simulate/WaterHammer.mo");
    assert!(full.names.len() > 3, "{:?}", full.names);
    for name in ["time", "p_A", "p_B"] {
        assert_eq!(selected.column(name), full.column(name), "column {name}");
    }
    // And they hold the physics: the valve end p_B surges by rho c v0 above p0, the
    // reservoir end p_A stays at p0.
    let (rho, c, v0, p0) = (870.0, 1200.0, 1.0, 50e5);
    let surge = selected
        .column("p_B")
        .iter()
        .copied()
        .fold(f64::MIN, f64::max)
        - p0;
    assert!(
        (surge - rho * c * v0).abs() / (rho * c * v0) < 0.005,
        "surge {surge} Pa in the selected p_B"
    );
    let reservoir = selected
        .column("p_A")
        .iter()
        .fold(0.0f64, |w, p| w.max((p - p0).abs()));
    assert!(reservoir < 1e-6 * p0, "p_A leaves p0 by {reservoir} Pa");
}

#[test]
fn two_runs_of_the_same_model_write_identical_rows() {
    let opts = SimulateOptions {
        vars: vec!["p*".into()],
        ..SimulateOptions::default()
    };
    let a = simulate_with("tests/simulate/WaterHammer.mo", &opts);
    let b = simulate_with("tests/simulate/WaterHammer.mo", &opts);
    assert_eq!(a.rows, b.rows);
}

#[test]
fn hose_inertance_on_a_rigid_piston_moves_with_the_transformed_mass() {
    let r = simulate("tests/simulate/HoseOnPiston.mo");
    // A1 = pi/4 d^2 with the piston diameter d = 32 mm, as in the model.
    let a1 = std::f64::consts::PI / 4.0 * 0.032f64.powi(2);
    let (p, k, m, l): (f64, f64, f64, f64) = (50e5, 1e5, 20.0, 1.42e8);
    let w = (k / (m + l * a1 * a1)).sqrt();
    let stroke = p * a1 / k;
    let (t, x) = (r.time(), r.column("x"));
    let worst = t
        .iter()
        .zip(&x)
        .map(|(t, x)| (x - stroke * (1.0 - (w * t).cos())).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 0.005 * stroke,
        "max error {worst} m, 0.5 % of the stroke is {} m",
        0.005 * stroke
    );
}

#[test]
fn four_variable_loop_of_orifices_and_a_junction_is_solved_by_tearing() {
    let r = simulate("tests/simulate/OrificeJunction.mo");
    let (ps, pt, k1, k2, g) = (100e5, 1e5, 2e-7f64, 1e-7f64, 1e-11);
    // K1 sqrt(ps - p) = K2 sqrt(p - pt) + G (p - pt), by bisection.
    let f = |p: f64| k1 * (ps - p).sqrt() - k2 * (p - pt).sqrt() - g * (p - pt);
    let (mut lo, mut hi) = (pt, ps);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    let p_j = *r.column("p_j").last().unwrap();
    assert!(
        (p_j - lo).abs() / lo < 1e-9,
        "p_j = {p_j}, algebraic solution {lo}"
    );
    let (q1, q2, q3) = (r.column("q1")[0], r.column("q2")[0], r.column("q3")[0]);
    assert!(
        (q1 - q2 - q3).abs() < 1e-12 * q1,
        "junction balance {q1} {q2} {q3}"
    );
}

#[test]
fn a_failed_assert_stops_the_run_at_the_crossing_and_keeps_the_rows() {
    let mut report = Report::new();
    let flat = report
        .flatten("tests/simulate/Assert.mo", None, &LibraryOptions::default())
        .unwrap();
    let mut csv = Vec::new();
    let outcome = report
        .simulate(flat, &SimulateOptions::default(), &mut csv)
        .unwrap();
    let failure = outcome
        .failure
        .as_ref()
        .map(hydrosim::diagnostics::run_failure_text)
        .expect("the assert must stop the run");
    assert_eq!(failure.code, "E0535", "{failure:?}");
    assert!(
        failure.message.contains("pressure above p_max"),
        "{failure:?}"
    );
    // p = 1e5 + 1e5 t reaches p_max = 2e5 at t = 1.
    assert!(
        (outcome.stats.end_time - 1.0).abs() < 1e-6,
        "stopped at {}",
        outcome.stats.end_time
    );
    let rows = String::from_utf8(csv).unwrap().lines().count();
    assert!(rows > 10, "rows kept: {rows}");
}

#[test]
fn a_relay_that_switches_its_own_input_is_reported_as_chattering() {
    let mut report = Report::new();
    let flat = report
        .flatten(
            "tests/simulate/Chatter.mo",
            None,
            &LibraryOptions::default(),
        )
        .unwrap();
    let outcome = report
        .simulate(flat, &SimulateOptions::default(), &mut std::io::sink())
        .unwrap();
    let failure = outcome
        .failure
        .as_ref()
        .map(hydrosim::diagnostics::run_failure_text)
        .expect("chattering must stop the run");
    assert_eq!(failure.code, "E0534", "{failure:?}");
    assert!(
        failure.message.contains("chattering") && failure.message.contains("`p < 100000`"),
        "{failure:?}"
    );
    assert!(
        (outcome.stats.end_time - 0.5).abs() < 1e-6,
        "stopped at {}",
        outcome.stats.end_time
    );
}

#[test]
fn declaration_equations_of_unknowns_are_equations() {
    let r = simulate("tests/simulate/Bindings.mo");
    let (t, x, v, s) = (r.time(), r.column("x"), r.column("v"), r.column("s"));
    for i in 0..t.len() {
        let exact = (-3.0 * t[i]).exp();
        assert!(
            (x[i] - exact).abs() < 1e-5,
            "x({}) = {} vs {exact}",
            t[i],
            x[i]
        );
        assert_eq!(v[i], -3.0 * x[i]);
    }
    let last_before = t.iter().rposition(|t| *t < 0.5).unwrap();
    assert_eq!(s[last_before], 1.0);
    assert_eq!(*s.last().unwrap(), 2.0);
}

#[test]
fn user_functions_with_algorithms_and_recursion_are_evaluated_in_equations() {
    let r = simulate("tests/simulate/Functions.mo");
    let (t, v, q, y) = (r.time(), r.column("V"), r.column("q"), r.column("y"));
    for i in 0..t.len() {
        let exact_q = 1e-5 * t[i] * t[i] * 1e5;
        assert!((q[i] - exact_q).abs() < 1e-12, "q({}) = {}", t[i], q[i]);
        let exact_v = 1e-5 * 1e5 * t[i].powi(3) / 3.0;
        assert!(
            (v[i] - exact_v).abs() < 1e-6,
            "V({}) = {} vs {exact_v}",
            t[i],
            v[i]
        );
        assert!(
            (y[i] - (-t[i]).exp()).abs() < 1e-14,
            "y({}) = {}",
            t[i],
            y[i]
        );
    }
}

#[test]
fn a_parameter_computed_by_a_function_follows_set() {
    for (sets, d) in [(vec![], 1e-3), (vec![("d".to_string(), 2e-3)], 2e-3)] {
        let opts = SimulateOptions {
            sets,
            ..SimulateOptions::default()
        };
        let r = simulate_with("tests/simulate/ParameterFunction.mo", &opts);
        let rate = 1e6 * std::f64::consts::PI * d * d / 4.0;
        for (t, p) in r.time().iter().zip(r.column("p")) {
            let exact = 1e5 * (-rate * t).exp();
            assert!(
                (p - exact).abs() < 1e-6 * 1e5,
                "d = {d}: p({t}) = {p} vs {exact}"
            );
        }
    }
}
