//! The component library `HydroSim` (stdlib/HydroSim) against physics.
//!
//! Every expected number here is derived in the test from the component's physical law or
//! from an analytic solution of the example circuit (the derivation is written next to it),
//! never taken from an earlier run. Every run must reach its stop time. The last test
//! instantiates every class of the library, which is what `hydrosim check` does, including
//! the locally balanced check.

use std::f64::consts::PI;

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;

/// The integration methods; the event-based examples are run with each.
const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

/// Oil of the rigs (shared/rigs.md), the defaults of `HydroSim.Fluids.Oil`.
const RHO: f64 = 870.0;
const NU: f64 = 15e-6;
const E_OIL: f64 = 1.4e9;

#[path = "common/results.rs"]
mod results;
use results::Results;

impl Results {
    /// The row whose time is closest to `t`.
    fn row_at(&self, t: f64) -> usize {
        let time = self.time();
        (0..time.len())
            .min_by(|&a, &b| (time[a] - t).abs().total_cmp(&(time[b] - t).abs()))
            .unwrap()
    }

    fn at(&self, name: &str, t: f64) -> f64 {
        self.column(name)[self.row_at(t)]
    }

    /// The values of `name` in every row at `t` (within 1e-12 s): one at a grid point, the
    /// left and the right limit at an event.
    fn all_at(&self, name: &str, t: f64) -> Vec<f64> {
        let (time, v) = (self.time(), self.column(name));
        (0..time.len())
            .filter(|&i| (time[i] - t).abs() <= 1e-12)
            .map(|i| v[i])
            .collect()
    }

    /// The instants at which `name` changes value from one row to the next, with the value
    /// after the change.
    fn changes(&self, name: &str) -> Vec<(f64, f64)> {
        let (time, v) = (self.time(), self.column(name));
        (1..time.len())
            .filter(|&i| v[i] != v[i - 1])
            .map(|i| (time[i], v[i]))
            .collect()
    }
}

/// Runs `check` on `class` simulated to `stop` with every method.
fn each_method(class: &str, stop: f64, check: impl Fn(&Results, Method)) {
    for method in METHODS {
        let opts = SimulateOptions {
            method,
            ..SimulateOptions::default()
        };
        check(&simulate_with(class, stop, &opts), method);
    }
}

/// Flattens `class` from the embedded library, simulates it and checks that the run reached
/// `stop` (no failure, the solver's end time and the last row both at `stop`).
fn simulate_with(class: &str, stop: f64, opts: &SimulateOptions) -> Results {
    let mut report = Report::new();
    let flat = report.flatten(class, None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let mut csv = Vec::new();
    let outcome = report
        .simulate(flat, opts, &mut csv)
        .unwrap_or_else(|| panic!("{}", report.render()));
    assert!(outcome.failure.is_none(), "{class}: {:?}", outcome.failure);
    assert!(
        (outcome.stats.end_time - stop).abs() <= 1e-12 * stop.max(1.0),
        "{class} stopped at {} instead of {stop}",
        outcome.stats.end_time
    );
    let r = Results::from_csv(&String::from_utf8(csv).expect("utf-8"));
    let t_last = *r.time().last().expect("rows");
    assert!(
        (t_last - stop).abs() <= 1e-12 * stop.max(1.0),
        "{class}: last row at {t_last}, stop time {stop}"
    );
    r
}

fn simulate(class: &str, stop: f64) -> Results {
    simulate_with(class, stop, &SimulateOptions::default())
}

/// Bisection for the root of `f` in [lo, hi], f(lo) > 0 > f(hi) or the reverse.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let f_lo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn rel(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}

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

fn areas() -> (f64, f64) {
    let (d_p, d_r) = (0.032f64, 0.020f64);
    (PI / 4.0 * d_p * d_p, PI / 4.0 * (d_p * d_p - d_r * d_r))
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
fn a_mass_on_an_inclined_axis_feels_g_sin_of_the_inclination() {
    let r = simulate("HydroSim.Examples.MassOnARamp", 1.0);
    let g_axis = 9.81 * (30.0f64).to_radians().sin();
    for t in [0.25, 0.5, 1.0] {
        let slide = -g_axis * t * t / 2.0;
        assert!(
            rel(r.at("slider.s", t), slide) < 1e-9,
            "t = {t}: {}",
            r.at("slider.s", t)
        );
    }
    // On the spring: s = -(m g_axis/c)(1 - cos w t), checked at every row to the bound of
    // the vertical MassSpring test (the same solver tolerance on a 0.5 mm deflection).
    let (c, m) = (1e4, 1.0f64);
    let (w, s_static) = ((c / m).sqrt(), m * g_axis / c);
    let worst = r
        .time()
        .iter()
        .zip(r.column("held.s"))
        .map(|(t, s)| (s + s_static * (1.0 - (w * t).cos())).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-4 * s_static,
        "max deviation {worst} m, static {s_static} m"
    );
}

#[test]
fn mass_on_a_spring_oscillates_about_the_static_deflection() {
    let r = simulate("HydroSim.Examples.MassSpring", 1.0);
    let (m, c, g) = (1.0f64, 1e4, 9.81);
    let (w, s_static) = ((c / m).sqrt(), m * g / c);
    let worst = r
        .time()
        .iter()
        .zip(r.column("mass.s"))
        .map(|(t, s)| (s + s_static * (1.0 - (w * t).cos())).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-4 * s_static,
        "max deviation {worst} m, static deflection {s_static} m"
    );
}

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

#[test]
fn spring_damper_releases_the_mass_into_the_analytic_damped_oscillation() {
    // m x'' + d x' + c x = 0, x(0) = 10 mm, v(0) = 0 (m = 1 kg, c = 1e4 N/m, d = 20 N s/m).
    let (m, c, d, x0) = (1.0f64, 1e4, 20.0, 0.01);
    let r = simulate("HydroSim.Examples.SpringDamperRelease", 0.2);
    let w0 = (c / m).sqrt();
    let zeta = d / (2.0 * (c * m).sqrt());
    let wd = w0 * (1.0 - zeta * zeta).sqrt();
    let x = |t: f64| {
        x0 * (-zeta * w0 * t).exp()
            * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin())
    };
    let time = r.time();
    for t in [0.01, 0.037, 0.1, 0.2] {
        let i = r.row_at(t);
        let (got, want) = (r.column("body.s")[i], x(time[i]));
        assert!(
            (got - want).abs() < 1e-6 * x0,
            "t = {}: x = {got}, analytic {want}",
            time[i]
        );
    }
}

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

/// Checks the stick phases of a `MassWithStickSlip` named `mass`: in every row where it is
/// stuck the velocity is exactly 0, the position does not move from the row before, and the
/// friction force is the driving force, within +-r_H.
fn assert_stuck_rows(r: &Results, mass: &str, r_h: f64, method: Method) -> usize {
    let col = |n: &str| r.column(&format!("{mass}.{n}"));
    let (stuck, v, s, f_f, f_load) = (col("stuck"), col("v"), col("s"), col("f_F"), col("f_load"));
    let mut rows = 0;
    for i in 1..stuck.len() {
        if stuck[i] == 1.0 && stuck[i - 1] == 1.0 {
            assert_eq!(v[i], 0.0, "{mass}: v at row {i} while stuck");
            // v = 0 makes der(s) = 0 exactly; the dense output of ESDIRK34 between its steps
            // still rounds s by an ulp (measured 5.6e-17 m at s = 0.29 m), BDF and TR-BDF2
            // keep it bit for bit.
            let ulps = if method == Method::Esdirk34 { 4.0 } else { 0.0 };
            assert!(
                (s[i] - s[i - 1]).abs() <= ulps * f64::EPSILON * s[i].abs(),
                "{mass}: s moved at row {i} while stuck ({method:?}): {} -> {}",
                s[i - 1],
                s[i]
            );
            assert_eq!(
                f_f[i], f_load[i],
                "{mass}: friction is not the load at row {i}"
            );
            assert!(
                f_load[i].abs() <= r_h * (1.0 + 1e-8),
                "{mass}: stuck under {}",
                f_load[i]
            );
            rows += 1;
        }
    }
    rows
}

/// Mass m from rest, stuck, under A sin(w t) with a constant Coulomb level c = r_H and no
/// viscous friction: breakaway at sin(w t_b) = c/A, then m v' = A sin(w t) - c, so
/// v = A/(m w) (cos w t_b - cos w t) - c/m (t - t_b) and
/// x = A/(m w) (cos(w t_b) (t - t_b) - (sin w t - sin w t_b)/w) - c/(2m) (t - t_b)^2.
struct CoulombSlip {
    m: f64,
    a: f64,
    w: f64,
    c: f64,
}

impl CoulombSlip {
    fn t_b(&self) -> f64 {
        (self.c / self.a).asin() / self.w
    }
    fn v(&self, t: f64) -> f64 {
        let tb = self.t_b();
        self.a / (self.m * self.w) * ((self.w * tb).cos() - (self.w * t).cos())
            - self.c / self.m * (t - tb)
    }
    fn x(&self, t: f64) -> f64 {
        let (tb, w) = (self.t_b(), self.w);
        let k = self.a / (self.m * w);
        k * ((w * tb).cos() * (t - tb) - ((w * t).sin() - (w * tb).sin()) / w)
            - self.c / (2.0 * self.m) * (t - tb).powi(2)
    }
}

#[test]
fn stick_slip_mass_holds_below_the_stiction_force_and_breaks_away_above_it() {
    each_method(
        "HydroSim.Examples.StickSlipSine",
        2.0,
        stick_slip_sine_checks,
    );
}

fn stick_slip_sine_checks(r: &Results, method: Method) {
    let (r_h, f) = (400.0, 1.0);
    // 0.9 r_H: stuck the whole run, x and v exactly 0, the friction force is the load.
    for n in ["held.s", "held.v"] {
        assert!(r.column(n).iter().all(|&x| x == 0.0), "{n} moved");
    }
    assert!(r.column("held.stuck").iter().all(|&b| b == 1.0));
    assert_eq!(r.column("held.f_F"), r.column("below.y"));
    let peak = r.column("held.f_F").iter().cloned().fold(0.0, f64::max);
    assert!(
        (peak - 0.9 * r_h).abs() < 1e-3 * r_h,
        "largest holding force {peak}"
    );
    // 1.1 r_H: breakaway where 1.1 r_H sin(2 pi f t) = r_H, forward at t_b, backward half a
    // period later, each period; it sticks again in between (|load| <= r_H when v returns to 0).
    let t_b = (1.0f64 / 1.1).asin() / (2.0 * PI * f);
    let modes = r.changes("slides.mode");
    let breakaways: Vec<_> = modes.iter().filter(|m| m.1 != 0.0).collect();
    // Four breakaways and three re-sticks (the fourth slip lasts past the stop time).
    assert_eq!(modes.len(), 7, "mode changes {modes:?}");
    assert_eq!(breakaways.len(), 4);
    for (k, b) in breakaways.iter().enumerate() {
        let want = t_b + k as f64 * 0.5 / f;
        assert!(
            (b.0 - want).abs() < 1e-9,
            "breakaway {k} at {}, exact {want}",
            b.0
        );
        assert_eq!(
            b.1,
            if k % 2 == 0 { 1.0 } else { -1.0 },
            "direction of breakaway {k}"
        );
    }
    // Nothing moves before the first breakaway.
    let first = r.row_at(t_b) - 1;
    assert!(r.column("slides.s")[..first].iter().all(|&x| x == 0.0));
    // The stick band: stuck rows between the slips (and before the first one).
    let rows = assert_stuck_rows(r, "slides", r_h, method);
    assert!(rows > 500, "{rows} stuck rows");
    // The load is mirrored after half a period, so the backward slip undoes the forward
    // one: back at x = 0 (to the integration error) after each period.
    let x_slip = r.at("slides.s", 0.6);
    assert!(x_slip > 0.1, "forward slip {x_slip}");
    // (stuck again on [1.044, 1.18] and on [1.544, 1.68])
    let x = r.at("slides.s", 1.1);
    assert!(
        x.abs() < 1e-5 * x_slip,
        "x(1.1) = {x}, forward slip {x_slip}"
    );
    let x = r.at("slides.s", 1.6);
    assert!(
        (x - x_slip).abs() < 1e-5 * x_slip,
        "x(1.6) = {x}, forward slip {x_slip}"
    );
}

#[test]
fn stick_slip_mass_under_constant_coulomb_friction_follows_the_exact_piecewise_solution() {
    // d_v = 0 and d_c = r_H = 400 N: slipping against a constant force.
    let opts = SimulateOptions {
        sets: vec![("slides.d_v".into(), 0.0), ("slides.d_c".into(), 400.0)],
        ..SimulateOptions::default()
    };
    let r = simulate_with("HydroSim.Examples.StickSlipSine", 2.0, &opts);
    let slip = CoulombSlip {
        m: 20.0,
        a: 440.0,
        w: 2.0 * PI,
        c: 400.0,
    };
    let t_b = slip.t_b();
    let t_s = bisect(|t| slip.v(t), t_b + 0.05, t_b + 0.5);
    assert!(slip.v(t_b + 0.05) > 0.0 && slip.v(t_b + 0.5) < 0.0);
    let x_slip = slip.x(t_s);
    // Stuck at t_s: the load 440 sin(2 pi t_s) must lie in the band for the mass to stay.
    assert!((440.0 * (2.0 * PI * t_s).sin()).abs() <= 400.0);
    let modes = r.changes("slides.mode");
    assert_eq!(modes.len(), 8, "mode changes {modes:?}");
    for k in 0..4 {
        let half = k as f64 * 0.5;
        let dir = if k % 2 == 0 { 1.0 } else { -1.0 };
        let (b, s) = (modes[2 * k], modes[2 * k + 1]);
        assert!(
            (b.0 - (t_b + half)).abs() < 1e-9 && b.1 == dir,
            "breakaway {b:?}"
        );
        assert!(
            (s.0 - (t_s + half)).abs() < 1e-6 && s.1 == 0.0,
            "re-stick {s:?}, exact {}",
            t_s + half
        );
    }
    // The forward slip against the closed form (measured: 8e-9 m with Tolerance 1e-8).
    let (time, x) = (r.time(), r.column("slides.s"));
    let mut n = 0;
    for i in 0..time.len() {
        if time[i] > t_b && time[i] < t_s {
            let want = slip.x(time[i]);
            assert!(
                (x[i] - want).abs() < 1e-7,
                "x({}) = {}, exact {want}",
                time[i],
                x[i]
            );
            n += 1;
        }
    }
    assert!(n > 150, "{n} rows in the slip");
    // Held at the slip distance, then slid back by the mirrored slip.
    for t in [0.5, 0.68] {
        assert!(
            (r.at("slides.s", t) - x_slip).abs() < 1e-7,
            "x({t}), exact {x_slip}"
        );
    }
    assert!(
        r.at("slides.s", 1.0).abs() < 1e-7,
        "x(1) = {}",
        r.at("slides.s", 1.0)
    );
    assert!(assert_stuck_rows(&r, "slides", 400.0, Method::Bdf) > 500);
}

/// Asserts `name` = `want` (relative 1e-9) in every row strictly inside (t0, t1), and that
/// there are rows there.
fn assert_plateau(r: &Results, name: &str, t0: f64, t1: f64, want: f64) {
    let (time, v) = (r.time(), r.column(name));
    let mut n = 0;
    for i in 0..time.len() {
        if time[i] > t0 + 1e-12 && time[i] < t1 - 1e-12 {
            assert!(
                (v[i] - want).abs() <= 1e-9 * want.abs(),
                "{name}({}) = {}, expected {want} on ({t0}, {t1})",
                time[i],
                v[i]
            );
            n += 1;
        }
    }
    assert!(n > 10, "{name}: {n} rows on ({t0}, {t1})");
}

#[test]
fn stick_slip_mass_reverses_at_once_above_the_stiction_force_and_stays_stuck_below_it() {
    let r = simulate("HydroSim.Examples.StickSlipReversal", 0.05);
    let (m, c, v0) = (20.0, 400.0, -0.5);
    for (name, f) in [("reverses", 500.0), ("stops", 300.0)] {
        // Sliding backwards: m v' = F + c, v = v0 + (F + c) t / m, zero at t_0.
        let t0 = -v0 * m / (f + c);
        let x0 = v0 * t0 + 0.5 * (f + c) / m * t0 * t0;
        let modes = r.changes(&format!("{name}.mode"));
        let (s, v) = (
            r.column(&format!("{name}.s")),
            r.column(&format!("{name}.v")),
        );
        let time = r.time();
        let exact = |t: f64| {
            if t <= t0 {
                (v0 * t + 0.5 * (f + c) / m * t * t, v0 + (f + c) / m * t)
            } else if f > c {
                let dt = t - t0;
                (x0 + 0.5 * (f - c) / m * dt * dt, (f - c) / m * dt)
            } else {
                (x0, 0.0)
            }
        };
        // Within the run's Tolerance = 1e-8 (absolute at these magnitudes); measured 1.8e-9
        // at worst.
        for i in 0..time.len() {
            let (xw, vw) = exact(time[i]);
            assert!(
                (s[i] - xw).abs() < 1e-8 && (v[i] - vw).abs() < 1e-8,
                "{name}: s({t}) = {}, v = {}, exact {xw}, {vw}",
                s[i],
                v[i],
                t = time[i]
            );
        }
        assert!(
            (modes[0].0 - t0).abs() < 1e-9,
            "{name}: v = 0 at {:?}, exact {t0}",
            modes[0]
        );
        if f > c {
            // Stuck and broken away again within the event at t_0: mode -1 -> 1.
            assert_eq!(modes.len(), 1, "{name}: {modes:?}");
            assert_eq!(modes[0].1, 1.0);
            assert!(r.column("reverses.stuck").iter().all(|&b| b == 0.0));
        } else {
            assert_eq!(modes, vec![(modes[0].0, 0.0)], "{name}");
            assert!(assert_stuck_rows(&r, name, c, Method::Bdf) > 300);
        }
    }
}

/// A mass at rest with a load above r_H from the very start slips at once (the breakaway
/// condition is already true at t = 0, so only `when initial()` can start the slip). Analytic:
/// m a(0+) = F - r_H (the Stribeck term is r_H at v = 0) and the friction stays between d_c
/// and r_H + d_v v, which bounds v(1 ms); the terminal velocity is (F - d_c)/d_v, reached with the time constant m/d_v = 0.1 s.
#[test]
fn stick_slip_mass_loaded_above_stiction_from_the_start_slips_at_once() {
    each_method("tests/rigs/BreakawayAtStart.mo", 1.0, |r, method| {
        let (f, m, d_v, d_c, r_h) = (500.0, 20.0, 200.0, 100.0, 400.0);
        let v_early = r.at("load.v", 1e-3);
        // Friction between d_c and r_H + d_v v while it speeds up from rest.
        let (lower, upper) = ((f - r_h - d_v * 0.01) / m * 1e-3, (f - d_c) / m * 1e-3);
        assert!(
            v_early > lower && v_early < upper,
            "{method:?}: v(1 ms) = {v_early}, expected in [{lower}, {upper}]"
        );
        let v_end = r.last("load.v");
        let terminal = (f - d_c) / d_v;
        assert!(
            rel(v_end, terminal) < 1e-3,
            "{method:?}: v(1 s) = {v_end}, terminal {terminal}"
        );
    });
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
fn smooth_stribeck_friction_gives_the_viscous_terminal_velocity() {
    let r = simulate("HydroSim.Examples.FrictionSlide", 1.0);
    // F = d_v v + d_c + (r_H - d_c) exp(-(v/v_0)^2): 500 = 200 v + 100 at v = 2 m/s. Once the
    // Stribeck term has gone (v >> v_0, within the first ~0.03 s) m dv/dt = 400 - 200 v, so
    // the remaining gap after 1 s is below 2 exp(-0.97 * 10) = 1.2e-4 m/s.
    let v = r.last("load.v");
    assert!((v - 2.0).abs() < 2e-4, "v = {v}, terminal 2 m/s");
    assert!(v < 2.0, "overshoot {v}");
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

/// A class of the library: its full name and the names of its Real inputs.
struct LibraryClass {
    name: String,
    inputs: Vec<String>,
}

/// Every non-partial model and block declared in the files of stdlib/HydroSim, with its
/// Real inputs (declared as `Interfaces.RealInput x` or inherited from SISO / SI2SO).
fn library_classes() -> Vec<LibraryClass> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("stdlib/HydroSim");
    let mut classes = Vec::new();
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "mo"))
        .collect();
    files.sort();
    for path in files {
        let package = path.file_stem().unwrap().to_str().unwrap().to_string();
        if package == "package" {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let mut current: Option<LibraryClass> = None;
        for line in text.lines() {
            // Classes of a package file are declared at two spaces of indentation, their
            // elements at four.
            if let Some(rest) = line.strip_prefix("  ")
                && !rest.starts_with(' ')
            {
                let mut words = rest.split_whitespace();
                let kind = words.next().unwrap_or_default();
                if matches!(kind, "model" | "block") {
                    let name = words.next().unwrap();
                    current = Some(LibraryClass {
                        name: format!("HydroSim.{package}.{name}"),
                        inputs: Vec::new(),
                    });
                } else if kind == "end"
                    && let Some(class) = current.take()
                {
                    classes.push(class);
                }
                continue;
            }
            let Some(class) = current.as_mut() else {
                continue;
            };
            let t = line.trim_start();
            if t.starts_with("extends Interfaces.SISO") {
                class.inputs.push("u".into());
            } else if t.starts_with("extends Interfaces.SI2SO") {
                class.inputs.extend(["u1".into(), "u2".into()]);
            } else if let Some(rest) = t.strip_prefix("Interfaces.RealInput ") {
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                class.inputs.push(name);
            }
        }
    }
    classes
}

/// Instantiates `model W  CLASS c(inputs = 0); end W;` and returns the errors that are not
/// the expected global imbalance of an open component: every instantiation error except an
/// E0411 whose list of not locally balanced components is empty. (A component alone has free
/// connector potentials, e.g. an unconnected port pressure, so the wrapper is not globally
/// balanced; spec 4.7 asks for local balance, which hydrosim reports per component.)
fn local_balance_errors(
    library: &mut hydrosim::library::Library,
    report: &mut Report,
    class: &str,
    inputs: &[String],
) -> Vec<String> {
    use hydrosim::instantiate::{InstErrorKind, instantiate};
    let bindings: Vec<String> = inputs.iter().map(|i| format!("{i} = 0")).collect();
    let modifier = if bindings.is_empty() {
        String::new()
    } else {
        format!("({})", bindings.join(", "))
    };
    let wrapper = format!("model W\n  {class} c{modifier};\nend W;\n");
    let ids = library.load_source(&format!("<check {class}>"), &wrapper, &mut report.sources);
    assert_eq!(ids.len(), 1, "{wrapper}");
    match instantiate(library, ids[0]) {
        Ok(_) => Vec::new(),
        Err(errors) => errors
            .iter()
            .filter(|e| !matches!(&e.kind, InstErrorKind::Unbalanced { culprits, .. } if culprits.is_empty()))
            .map(|e| format!("{}: {:?}", e.code(), e.kind))
            .collect(),
    }
}

#[test]
fn every_library_class_instantiates_and_is_locally_balanced() {
    use hydrosim::library::{Library, LibraryPath};
    let classes = library_classes();
    assert!(classes.len() >= 50, "only {} classes found", classes.len());
    let mut report = Report::new();
    let mut library = Library::new(LibraryPath::new(&[], None));
    assert!(library.load_top("HydroSim", &mut report.sources).is_some());
    // The check must be able to fail: a block with an equation too few is caught.
    let bad =
        "block Bad\n  input Real u;\n  output Real y;\n  Real z;\nequation\n  y = u;\nend Bad;\n";
    library.load_source("<bad>", bad, &mut report.sources);
    assert!(!local_balance_errors(&mut library, &mut report, "Bad", &["u".into()]).is_empty());
    let mut failures = Vec::new();
    for class in &classes {
        // Instantiated by name, as `hydrosim flatten` and `hydrosim check` do.
        let mut by_name = Report::new();
        by_name.flatten(&class.name, None, &LibraryOptions::default());
        let unexpected: Vec<_> = by_name
            .diagnostics
            .iter()
            .filter(|d| d.code.as_deref() != Some("E0411"))
            .collect();
        if !unexpected.is_empty() {
            failures.push(format!("{}:\n{}", class.name, by_name.render()));
        }
        let errors = local_balance_errors(&mut library, &mut report, &class.name, &class.inputs);
        if !errors.is_empty() {
            failures.push(format!(
                "{} (inputs {:?}): {errors:?}",
                class.name, class.inputs
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The examples are closed circuits: they must be globally balanced as well.
    for class in classes
        .iter()
        .filter(|c| c.name.starts_with("HydroSim.Examples."))
    {
        let mut r = Report::new();
        assert!(
            r.flatten(&class.name, None, &LibraryOptions::default())
                .is_some(),
            "{}",
            r.render()
        );
    }
}

#[test]
fn every_example_is_simulated_by_a_test_and_every_component_is_in_an_example() {
    // Each example of HydroSim.Examples is named by a test file (as the class simulated, or
    // extended by the model a test simulates), so none is left out of CI.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut tests = String::new();
    for entry in std::fs::read_dir(root.join("tests")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "rs") {
            tests.push_str(&std::fs::read_to_string(&path).unwrap());
        }
    }
    let examples: Vec<_> = library_classes()
        .into_iter()
        .filter_map(|c| {
            c.name
                .strip_prefix("HydroSim.Examples.")
                .map(str::to_string)
        })
        .collect();
    assert!(examples.len() >= 40, "{} examples", examples.len());
    let named = |name: &str| {
        let full = format!("HydroSim.Examples.{name}");
        tests.match_indices(&full).any(|(i, _)| {
            let next = tests[i + full.len()..].chars().next();
            next.is_none_or(|c| !(c.is_alphanumeric() || c == '_'))
        })
    };
    let missing: Vec<_> = examples.iter().filter(|e| !named(e)).collect();
    assert!(
        missing.is_empty(),
        "examples no test simulates: {missing:?}"
    );
    // And every component is part of some example, so each one initializes from its
    // defaults and simulates in a closed circuit.
    let circuits = std::fs::read_to_string(root.join("stdlib/HydroSim/Examples.mo")).unwrap();
    let unused: Vec<_> = library_classes()
        .into_iter()
        .filter(|c| !c.name.starts_with("HydroSim.Examples."))
        .filter(|c| {
            let local = c.name.trim_start_matches("HydroSim.");
            !circuits.match_indices(local).any(|(i, _)| {
                let before = circuits[..i].chars().next_back();
                let after = circuits[i + local.len()..].chars().next();
                before.is_some_and(|b| !(b.is_alphanumeric() || b == '_' || b == '.'))
                    && after.is_some_and(|a| a == ' ' || a == '(')
            })
        })
        .map(|c| c.name)
        .collect();
    assert!(unused.is_empty(), "components no example uses: {unused:?}");
}

#[test]
fn every_class_and_parameter_has_a_description_units_and_every_class_documentation() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("stdlib/HydroSim");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "mo") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            let t = line.trim_start();
            let is_class = [
                "model ",
                "block ",
                "record ",
                "function ",
                "connector ",
                "package ",
            ]
            .iter()
            .any(|k| t.starts_with(k) || t.starts_with(&format!("partial {k}")));
            let is_param = t.starts_with("parameter ") || t.starts_with("final parameter ");
            if (is_class || is_param) && !t.contains('"') {
                panic!("{}:{}: no description string: {t}", path.display(), n + 1);
            }
            // Units on every quantity: a plain `Real` declaration must carry a unit (the
            // physical ones use the Units types). Blocks are exempt: their signals are
            // generic, dimensionless by default.
            let declares_real = ["Real ", "parameter Real ", "final parameter Real "]
                .iter()
                .any(|k| t.starts_with(k));
            let in_blocks = path.file_name().is_some_and(|f| f == "Blocks.mo");
            if declares_real && !in_blocks && !t.contains("unit =") {
                panic!("{}:{}: a Real without a unit: {t}", path.display(), n + 1);
            }
        }
        // Every long class definition ends with a Documentation annotation before its `end`.
        let classes = text
            .lines()
            .filter(|l| {
                let t = l.trim_start();
                [
                    "model ",
                    "block ",
                    "record ",
                    "function ",
                    "package ",
                    "partial model ",
                    "partial block ",
                ]
                .iter()
                .any(|k| t.starts_with(k))
                    || (t.starts_with("connector ") && !t.contains('='))
            })
            .count();
        let docs = text.matches("Documentation(info").count();
        assert_eq!(
            docs,
            classes,
            "{}: {docs} Documentation annotations for {classes} classes",
            path.display()
        );
    }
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
fn position_source_excites_a_spring_mass_at_the_analytic_amplitude() {
    // m x'' + c x = c A sin(w t) from rest: x = A c/(c - m w^2)(sin w t - w/w0 sin w0 t).
    let (m, c, a, w) = (10.0, 1e4, 0.01, 4.0 * PI);
    let w0 = f64::sqrt(c / m);
    let r = simulate("HydroSim.Examples.PositionDrive", 1.0);
    for t in [0.1, 0.25, 0.5, 0.75, 1.0] {
        let want = a * c / (c - m * w * w) * ((w * t).sin() - w / w0 * (w0 * t).sin());
        let got = r.at("mass.s", t);
        // Undamped: the phase error of the solver (tolerance 1e-9) accumulates over the
        // five periods, about 1e-6 of the amplitude at the end.
        assert!((got - want).abs() < 1e-5 * a, "t = {t}: {got} vs {want}");
        // The source follows its signal exactly and carries the spring force.
        assert!((r.at("source.flange.s", t) - a * (w * t).sin()).abs() < 1e-12);
    }
}

/// Flattens and simulates the model `class` of a file holding `text`; the report's
/// diagnostics when it does not run.
fn simulate_text(text: &str, class: &str, stop: f64) -> Result<Results, String> {
    let dir = std::env::temp_dir().join(format!("hydrosim-lib-{class}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("{class}.mo"));
    std::fs::write(&file, text).unwrap();
    let mut report = Report::new();
    let path = file.to_str().unwrap();
    let flat = report.flatten(path, Some(class), &LibraryOptions::default());
    let opts = SimulateOptions {
        stop: Some(stop),
        ..SimulateOptions::default()
    };
    let mut csv = Vec::new();
    let outcome = flat.and_then(|f| report.simulate(f, &opts, &mut csv));
    let _ = std::fs::remove_dir_all(dir);
    match outcome {
        Some(o) if o.failure.is_none() => Ok(Results::from_csv(&String::from_utf8(csv).unwrap())),
        _ => Err(report.render()),
    }
}

#[test]
fn a_position_imposed_on_a_mass_takes_the_force_of_newtons_law() {
    // Index 3, reduced: s = A sin(w t) is imposed, so the source pushes with
    // f = m (s'' + g) = m (g - A w^2 sin(w t)). The mass's fixed start values are released:
    // the source determines them.
    let text = "model PositionOnMass\n  HydroSim.Blocks.Sine motion(amplitude = 0.01);\n  \
                HydroSim.Mechanics.Position source;\n  \
                HydroSim.Mechanics.Mass mass(g = 9.81, s(fixed = false), v(fixed = false));\n\
                equation\n  connect(motion.y, source.s_ref);\n  \
                connect(source.flange, mass.flange_a);\nend PositionOnMass;\n";
    let r = simulate_text(text, "PositionOnMass", 1.0).unwrap_or_else(|e| panic!("{e}"));
    let (a, w, m, g) = (0.01, 2.0 * PI, 20.0, 9.81);
    let (t, f) = (r.time(), r.column("mass.flange_a.f"));
    for i in 0..t.len() {
        let want = m * (g - a * w * w * (w * t[i]).sin());
        assert!(
            (f[i] - want).abs() < 1e-9 * m * g,
            "t = {}: {} vs {want}",
            t[i],
            f[i]
        );
        assert!((r.column("source.flange.f")[i] + f[i]).abs() < 1e-12);
    }
}

#[test]
fn a_stick_slip_mass_driven_by_a_position_source_takes_the_friction_of_its_velocity() {
    // s = A sin(w t) imposed on a vertical load (g = 9.81) with the paper's friction: the
    // mass slides at v = A w cos(w t), the friction is the slip law of that velocity,
    // F_F = d_v v + sign(v) (d_c + (r_H - d_c) exp(-(v/v_0)^2)), reversing at v = 0, and the
    // source pushes with f = m (s'' + g) + F_F.
    let text = "model PositionOnStickSlip\n  HydroSim.Blocks.Sine motion(amplitude = 0.01);\n  \
                HydroSim.Mechanics.Position source;\n  \
                HydroSim.Mechanics.MassWithStickSlip mass(g = 9.81, prescribedMotion = true);\n\
                equation\n  connect(motion.y, source.s_ref);\n  \
                connect(source.flange, mass.flange_a);\nend PositionOnStickSlip;\n";
    let r = simulate_text(text, "PositionOnStickSlip", 2.0).unwrap_or_else(|e| panic!("{e}"));
    let (a, w, m, g) = (0.01, 2.0 * PI, 20.0, 9.81);
    let (d_v, d_c, r_h, v_0) = (200.0, 100.0, 400.0, 0.01);
    let (t, f, mode) = (r.time(), r.column("mass.flange_a.f"), r.column("mass.mode"));
    let mut reversals = 0;
    for i in 0..t.len() {
        let v = a * w * (w * t[i]).cos();
        let acc = -a * w * w * (w * t[i]).sin();
        if v.abs() > 1e-9 {
            assert_eq!(mode[i], v.signum(), "t = {}: mode", t[i]);
        } else {
            reversals += 1;
        }
        // At a reversal the event rows carry the mode before and after it.
        let friction = d_v * v + mode[i] * (d_c + (r_h - d_c) * (-(v / v_0).powi(2)).exp());
        let want = m * (acc + g) + friction;
        assert!(
            (f[i] - want).abs() < 1e-9 * r_h,
            "t = {}: {} vs {want}",
            t[i],
            f[i]
        );
    }
    // v = 0 at t = 0.25, 0.75, 1.25, 1.75: two event rows each.
    assert_eq!(reversals, 8, "{reversals} rows at a reversal");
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
