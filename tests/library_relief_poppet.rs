//! `HydroSim.Valves.ReliefValvePoppet` against the physics of a direct-acting poppet valve.
//!
//! Every expected number is derived here from the valve's force balance with its default
//! parameters (written out in `Poppet`), never taken from an earlier run: the steady
//! pressure override under a slow flow ramp, no flow below cracking, the small-signal
//! frequency of a poppet held at a constant pressure difference, and the Routh stability
//! limit of the valve on an inlet volume (settles above it, chatters below it).

use std::f64::consts::PI;

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

/// Bulk modulus of the default oil (`Fluids.Oil`).
const E_OIL: f64 = 1.4e9;
/// Tank pressure of the circuits (absolute).
const P_TANK: f64 = 1e5;

/// The defaults of `ReliefValvePoppet` and the laws derived from them.
struct Poppet {
    p_crack: f64,
    /// Seat area pi d^2/4 (d = 5 mm).
    a: f64,
    k: f64,
    m: f64,
    c: f64,
    c_stop: f64,
    /// Flow gain C_d pi d sin(alpha) sqrt(2/rho).
    k_x: f64,
    /// Flow force per lift and pressure 2 C_d pi d sin(alpha) cos(alpha).
    k_f: f64,
}

impl Poppet {
    fn defaults() -> Poppet {
        let (d, alpha, c_d, rho) = (5e-3, PI / 4.0, 0.7, 870.0f64);
        Poppet {
            p_crack: 100e5,
            a: PI / 4.0 * d * d,
            k: 5e4,
            m: 5e-3,
            c: 150.0,
            c_stop: 1e7,
            k_x: c_d * PI * d * alpha.sin() * (2.0 / rho).sqrt(),
            k_f: 2.0 * c_d * PI * d * alpha.sin() * alpha.cos(),
        }
    }

    /// Steady lift off the seat: A dp = k (x_pre + x) + K_f x dp, k x_pre = A p_crack.
    fn lift(&self, dp: f64) -> f64 {
        self.a * (dp - self.p_crack) / (self.k + self.k_f * dp)
    }

    /// Steady flow q = K_x x sqrt(dp) (dp far above the regularisation band).
    fn flow(&self, dp: f64) -> f64 {
        self.k_x * self.lift(dp) * dp.sqrt()
    }

    /// The pressure difference at which the open valve passes `q` (q rises with dp).
    fn dp_at(&self, q: f64) -> f64 {
        let (mut lo, mut hi) = (self.p_crack, 3.0 * self.p_crack);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.flow(mid) < q {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// Routh margin of the valve on an inlet volume v fed by q, linearised at the steady
    /// point: (m s^2 + c s + k_e)(C s + K_c) + A_e K_q = 0 is stable iff
    /// (m K_c + c C)(k_e C + c K_c) - m C (k_e K_c + A_e K_q) > 0.
    fn routh_margin(&self, c: f64, q: f64, v: f64) -> f64 {
        let dp = self.dp_at(q);
        let x = self.lift(dp);
        let (k_e, a_e) = (self.k + self.k_f * dp, self.a - self.k_f * x);
        let (k_q, k_c) = (self.k_x * dp.sqrt(), self.k_x * x / (2.0 * dp.sqrt()));
        let cap = v / E_OIL;
        (self.m * k_c + c * cap) * (k_e * cap + c * k_c) - self.m * cap * (k_e * k_c + a_e * k_q)
    }

    /// The damping at which the Routh margin changes sign (the margin rises with c).
    fn critical_damping(&self, q: f64, v: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, 1e4);
        assert!(self.routh_margin(lo, q, v) < 0.0 && self.routh_margin(hi, q, v) > 0.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.routh_margin(mid, q, v) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

impl Results {
    fn at(&self, name: &str, t: f64) -> f64 {
        self.column(name)[self.row_at(t)]
    }

    /// The instants (linearly interpolated) at which `name` rises through `level`.
    fn rising_crossings(&self, name: &str, level: f64) -> Vec<f64> {
        let (t, v) = (self.time(), self.column(name));
        (1..t.len())
            .filter(|&i| v[i - 1] < level && v[i] >= level)
            .map(|i| t[i - 1] + (t[i] - t[i - 1]) * (level - v[i - 1]) / (v[i] - v[i - 1]))
            .collect()
    }

    /// The output instants at which the poppet lands on its seat (x passes from > 0 to <= 0).
    fn seat_impacts(&self) -> Vec<f64> {
        let (t, x) = (self.time(), self.column("relief.x"));
        (1..t.len())
            .filter(|&i| x[i - 1] > 0.0 && x[i] <= 0.0)
            .map(|i| t[i])
            .collect()
    }
}

/// Flattens the model `class` (from `text` when given, else from the embedded library),
/// simulates it to `stop` and checks that the run got there.
fn simulate(text: Option<&str>, class: &str, stop: f64) -> Results {
    let opts = run::stop_at(stop);
    match text {
        Some(text) => {
            let file = run::ModelFile::new(text, class);
            run::run_to(&file.path, Some(class), &opts, stop)
        }
        None => run::run_to(class, None, &opts, stop),
    }
}

#[test]
fn poppet_relief_valve_holds_its_setting_under_a_slow_flow_ramp() {
    let v = Poppet::defaults();
    let r = simulate(None, "HydroSim.Examples.ReliefValvePoppetRamp", 2.0);
    // The pump flow is 20 l/min * t/2 s; quasi-static, the inlet pressure is the steady
    // characteristic dp(q) of the force balance. Tolerance: 1 % of the override dp - p_crack.
    for t in [0.5, 1.0, 2.0] {
        let q = 20.0 / 60000.0 * t / 2.0;
        let want = v.dp_at(q);
        let got = r.at("volume.p", t) - P_TANK;
        assert!(
            (got - want).abs() < 0.01 * (want - v.p_crack),
            "t = {t}, q = {} l/min: dp = {} bar, steady force balance {} bar",
            q * 60000.0,
            got / 1e5,
            want / 1e5
        );
        assert!((r.at("relief.x", t) - v.lift(want)).abs() < 0.01 * v.lift(want));
    }
    // The static valve on the same ramp: smoothstep((dp - p_set)/dp_band) K sqrt(dp) = q,
    // K = 20 l/min / sqrt(5 bar), p_set = 100 bar, dp_band = 5 bar.
    let k = 20.0 / 60000.0 / 5e5f64.sqrt();
    let smoothstep = |x: f64| {
        let x = x.clamp(0.0, 1.0);
        x * x * (3.0 - 2.0 * x)
    };
    for t in [0.5, 1.0, 2.0] {
        let q = 20.0 / 60000.0 * t / 2.0;
        let (mut lo, mut hi) = (100e5, 105e5);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if smoothstep((mid - 100e5) / 5e5) * k * mid.sqrt() < q {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let got = r.at("volume2.p", t) - P_TANK;
        assert!(
            (got - lo).abs() < 0.01 * (lo - 100e5),
            "static valve, t = {t}: dp = {} bar, characteristic {} bar",
            got / 1e5,
            lo / 1e5
        );
    }
    // Below cracking no flow at all; above it the flow is the valve's own law.
    let (dp, q) = (r.column("relief.dp"), r.column("relief.q"));
    let closed = (0..dp.len()).filter(|&i| dp[i] < v.p_crack).count();
    assert!(closed > 50, "only {closed} rows below cracking");
    for i in 0..dp.len() {
        if dp[i] < v.p_crack {
            assert_eq!(q[i], 0.0, "row {i}: dp = {} bar", dp[i] / 1e5);
        } else if q[i] > 0.0 {
            assert!(dp[i] > v.p_crack);
        }
    }
}

#[test]
fn poppet_relief_valve_below_cracking_is_pressed_into_its_seat_and_passes_nothing() {
    // Held at dp = 99 bar: at rest A dp - k (x_pre + x) - c_stop x = 0, so
    // x = A (dp - p_crack)/(k + c_stop) < 0 and the opening clamp(x, 0, x_max) is 0.
    let v = Poppet::defaults();
    let text = "model Below\n  HydroSim.Sources.PressureSource supply(p = 100e5);\n  \
                HydroSim.Valves.ReliefValvePoppet relief;\n  HydroSim.Sources.Tank tank(p = 1e5);\n\
                equation\n  connect(supply.port, relief.port_a);\n  connect(relief.port_b, tank.port);\n\
                end Below;\n";
    let r = simulate(Some(text), "Below", 0.05);
    let dp = 99e5;
    let want = v.a * (dp - v.p_crack) / (v.k + v.c_stop);
    assert!(
        (r.last("relief.x") - want).abs() < 1e-3 * want.abs(),
        "x = {}, static seat penetration {want}",
        r.last("relief.x")
    );
    assert!(r.column("relief.q").iter().all(|&q| q == 0.0));
}

/// A poppet between two pressure sources at dp, lightly damped (c = 5 N s/m): from the seat
/// it rings about its steady lift as a linear oscillator of stiffness k + K_f dp.
fn blocked_poppet(dp: f64) -> Results {
    let text = format!(
        "model Blocked\n  HydroSim.Sources.PressureSource supply(p = {});\n  \
         HydroSim.Valves.ReliefValvePoppet relief(c = 5);\n  HydroSim.Sources.Tank tank(p = 1e5);\n\
         equation\n  connect(supply.port, relief.port_a);\n  connect(relief.port_b, tank.port);\n  \
         annotation(experiment(Interval = 1e-6, Tolerance = 1e-9));\nend Blocked;\n",
        dp + P_TANK
    );
    simulate(Some(&text), "Blocked", 0.01)
}

#[test]
fn blocked_poppet_rings_at_the_natural_frequency_of_spring_and_flow_force_stiffness() {
    let v = Poppet::defaults();
    let c = 5.0;
    for dp in [104e5, 150e5] {
        let r = blocked_poppet(dp);
        // m x'' + c x' + (k + K_f dp) x = A (dp - p_crack): w_d = sqrt(k_e/m - (c/2m)^2).
        let k_e = v.k + v.k_f * dp;
        let w_d = (k_e / v.m - (c / (2.0 * v.m)).powi(2)).sqrt();
        let x_eq = v.lift(dp);
        let ups = r.rising_crossings("relief.x", x_eq);
        assert!(ups.len() >= 5, "dp = {dp}: {} crossings", ups.len());
        let period = (ups[4] - ups[0]) / 4.0;
        assert!(
            (period * w_d / (2.0 * PI) - 1.0).abs() < 0.01,
            "dp = {} bar: period {period} s, analytic {} s",
            dp / 1e5,
            2.0 * PI / w_d
        );
        // First overshoot of a step from rest: x_eq (1 + exp(-zeta pi / sqrt(1 - zeta^2))).
        let zeta = c / (2.0 * (k_e * v.m).sqrt());
        let peak = x_eq * (1.0 + (-zeta * PI / (1.0 - zeta * zeta).sqrt()).exp());
        let got = r
            .column("relief.x")
            .iter()
            .copied()
            .fold(f64::MIN, f64::max);
        assert!(
            (got - peak).abs() < 0.01 * peak,
            "peak {got}, analytic {peak}"
        );
    }
    // The flow force stiffens the poppet: the two frequencies differ as sqrt(k_e) does.
    let ratio = ((v.k + v.k_f * 150e5) / (v.k + v.k_f * 104e5)).sqrt();
    assert!(ratio > 1.1, "ratio {ratio}");
}

/// The step of `ReliefValvePoppetStep` (10 l/min into 10 cm3 from 1 bar) with damping `c`.
fn flow_step(c: f64) -> Results {
    let text = format!(
        "model Step\n  extends HydroSim.Examples.ReliefValvePoppetStep(relief(c = {c}));\nend Step;\n"
    );
    simulate(Some(&text), "Step", 0.05)
}

#[test]
fn poppet_relief_valve_settles_above_the_routh_damping_and_chatters_below_it() {
    let v = Poppet::defaults();
    let (q, vol) = (10.0 / 60000.0, 1e-5);
    let c_crit = v.critical_damping(q, vol);
    assert!(
        v.c > c_crit,
        "default c {} below the Routh limit {c_crit}",
        v.c
    );
    let settled = v.dp_at(q) + P_TANK;
    let runs = [
        (
            v.c,
            simulate(None, "HydroSim.Examples.ReliefValvePoppetStep", 0.05),
        ),
        (1.5 * c_crit, flow_step(1.5 * c_crit)),
    ];
    for (c, r) in runs {
        // Finitely many seat impacts, all in the first 20 ms, then the steady point.
        let impacts = r.seat_impacts();
        assert!(
            impacts.iter().all(|&t| t < 0.02),
            "c = {c}: impacts at {impacts:?}"
        );
        assert!(
            (r.last("volume.p") - settled).abs() < 1e-3 * (settled - v.p_crack - P_TANK),
            "c = {c}: p = {} bar, steady {} bar",
            r.last("volume.p") / 1e5,
            settled / 1e5
        );
    }
    // Below the limit the linearised valve is unstable: the poppet keeps hitting its seat
    // (a limit cycle, chatter) to the end of the run.
    let r = flow_step(0.5 * c_crit);
    let late = r.seat_impacts().into_iter().filter(|&t| t > 0.03).count();
    assert!(
        late >= 5,
        "c = {}: {late} impacts after 30 ms",
        0.5 * c_crit
    );
}

#[test]
fn pump_lifts_the_load_through_the_4_3_valve_and_the_relief_valve_takes_the_flow_at_the_end_stop() {
    let v = Poppet::defaults();
    let r = simulate(None, "HydroSim.Examples.PumpValveCylinder", 1.2);
    // Pump: q_P = eta_v D w (5 cm3/rev, 1500 rev/min, eta_v = 0.95). Valve edges: K = Q_N/sqrt(dp_N).
    let q_p = 0.95 * 5e-6 / (2.0 * PI) * 1500.0 / 60.0 * 2.0 * PI;
    let k = 10.0 / 60000.0 / 5e5f64.sqrt();
    let (a1, a2) = (
        PI / 4.0 * 0.032f64.powi(2),
        PI / 4.0 * (0.032f64.powi(2) - 0.020f64.powi(2)),
    );
    // Extending with the relief valve closed: all of q_P enters chamber A, v = q_P/A_1;
    // p_B = p_T + (A_2 v/K)^2, p_A A_1 = m g + d v + p_B A_2, p_P = p_A + (q_P/K)^2.
    let vel = q_p / a1;
    let p_b = P_TANK + (a2 * vel / k).powi(2);
    let p_a = (100.0 * 9.81 + 2e4 * vel + p_b * a2) / a1;
    let p_p = p_a + (q_p / k).powi(2);
    for t in [0.3, 0.5] {
        assert!(
            (r.at("cylinder.v", t) / vel - 1.0).abs() < 1e-5,
            "t = {t}: v = {}, q_P/A_1 = {vel}",
            r.at("cylinder.v", t)
        );
        assert!(
            (r.at("pumpLine.p", t) / p_p - 1.0).abs() < 1e-5,
            "t = {t}: p_P = {}, force balance {p_p}",
            r.at("pumpLine.p", t)
        );
        assert_eq!(r.at("relief.q", t), 0.0, "relief valve open at t = {t}");
    }
    // On the end stop (stroke 0.1 m, reached after about 0.1/v = 0.68 s) the relief valve
    // passes the whole pump flow at its steady characteristic.
    assert!(r.last("cylinder.x") > 0.1 && r.last("cylinder.v").abs() < 1e-9);
    assert!((r.last("relief.q") / q_p - 1.0).abs() < 1e-6);
    let want = v.dp_at(q_p) + P_TANK;
    assert!(
        (r.last("pumpLine.p") - want).abs() < 1e-4 * (want - v.p_crack - P_TANK),
        "p_P = {} bar, poppet characteristic {} bar",
        r.last("pumpLine.p") / 1e5,
        want / 1e5
    );
}
