//! The HBC030 linear drive of `HBC030.Experiments.SineTracking` written by hand: the same
//! equations as the flat model (`hydrosim flatten HBC030.Experiments.SineTracking`), with
//! the shipped parameter values, as an [`OdeModel`] with an exact Jacobian (forward-mode
//! dual numbers through the one right-hand side), so it runs on the same driver, solver,
//! method and tolerances as the compiled model. States: energy W, spools s_P and s_T,
//! pressure p_0 of node 0, pressure p_A of node A, load position x and velocity v. Discrete
//! state: the PWM period's duty ratio, start and on-time, and the stick-slip mode. The wave
//! line's two delays keep (time, value, slope) histories recorded at accepted steps and
//! answer by cubic Hermite interpolation, as the runtime does.

use std::f64::consts::PI;

use hydrosim::solve::{EventAction, EventCause, OdeModel};

use super::dual::{Dual, Num};

/// The shipped parameter values (flat model of `HBC030.Experiments.SineTracking`).
pub struct Params {
    p_s: f64,
    p_t: f64,
    e: f64,
    k_sv: f64,
    dp_tr_sv: f64,
    t_sw: f64,
    t_track: f64,
    overlap: f64,
    k_cv: f64,
    dp_tr_cv: f64,
    dp_open: f64,
    v_0: f64,
    z: f64,
    r: f64,
    pub delay: f64,
    v_a: f64,
    p_0g: f64,
    kappa: f64,
    v_oil: f64,
    v_g_min: f64,
    p_full: f64,
    a_1: f64,
    a_2: f64,
    v_0a: f64,
    stroke: f64,
    c_stop: f64,
    d_stop: f64,
    m: f64,
    g: f64,
    d_v: f64,
    d_c: f64,
    r_h: f64,
    v_stribeck: f64,
    k_p: f64,
    period: f64,
    pub x_start: f64,
    amplitude: f64,
    f: f64,
    /// A diagnostic variant, not the shipped model: the check valves open by the C2
    /// smootherstep `x^3 (10 - 15 x + 6 x^2)` instead of the C1 smoothstep (`HAND_C2=1`).
    pub c2: bool,
}

impl Params {
    pub fn shipped() -> Params {
        let (rho, nu, e) = (870.0, 1.5e-5, 1.4e9);
        let (l, d) = (1.15, 0.003);
        let c = f64::sqrt(e / rho);
        let area = PI / 4.0 * d * d;
        let dp_n = 5e5;
        let (v_a, p_0g, kappa) = (4e-5, 4e6, 1.4);
        Params {
            p_s: 100e5,
            p_t: 8e5,
            e,
            k_sv: 10.0 / 60000.0 / f64::sqrt(dp_n),
            dp_tr_sv: 0.01 * dp_n,
            t_sw: 1e-3,
            t_track: 0.01 * 1e-3,
            overlap: 0.5,
            k_cv: 20.0 / 60000.0 / f64::sqrt(dp_n),
            dp_tr_cv: 0.01 * dp_n,
            dp_open: 1e4,
            v_0: 5e-7,
            z: rho * c / area,
            r: 128.0 * rho * nu * l / (PI * d.powi(4)),
            delay: l / c,
            v_a,
            p_0g,
            kappa,
            v_oil: 1e-5,
            v_g_min: 0.1 * v_a,
            p_full: p_0g * 10f64.powf(kappa),
            a_1: PI / 4.0 * 0.032f64.powi(2),
            a_2: PI / 4.0 * (0.032f64.powi(2) - 0.02f64.powi(2)),
            v_0a: 1e-9,
            stroke: 0.2,
            c_stop: 1e8,
            d_stop: 1e5,
            m: 20.0,
            g: 9.81,
            d_v: 200.0,
            d_c: 100.0,
            r_h: 400.0,
            v_stribeck: 0.01,
            k_p: 100.0,
            period: 0.01,
            x_start: 0.1,
            amplitude: 0.05,
            f: 0.33,
            c2: false,
        }
    }

    fn p_hold(&self) -> f64 {
        (self.p_s * self.a_2 + self.m * self.g) / self.a_1
    }
}

/// `sign(dp) sqrt(|dp|)`, the odd cubic below `dp_tr` (`HydroSim.Restrictions.regRoot`).
fn reg_root<T: Num>(dp: T, dp_tr: f64) -> T {
    if dp.val().abs() >= dp_tr {
        if dp.val() >= 0.0 {
            dp.sqrt()
        } else {
            -(-dp).sqrt()
        }
    } else {
        let x = dp * (1.0 / dp_tr);
        x * (T::from(5.0) - x * x) * (dp_tr.sqrt() / 4.0)
    }
}

fn clamp<T: Num>(v: T, lo: f64, hi: f64) -> T {
    if v.val() < lo {
        T::from(lo)
    } else if v.val() > hi {
        T::from(hi)
    } else {
        v
    }
}

/// One delay's history.
#[derive(Default)]
struct History {
    t: Vec<f64>,
    v: Vec<f64>,
    slope: Vec<f64>,
}

impl History {
    /// The input at `tq` and its slope: the first record before it, else Hermite.
    fn at(&self, tq: f64) -> (f64, f64) {
        let n = self.t.len();
        if n == 0 || tq <= self.t[0] {
            return (self.v.first().copied().unwrap_or(0.0), 0.0);
        }
        if tq >= self.t[n - 1] {
            return (self.v[n - 1], 0.0);
        }
        let b = self.t.partition_point(|&t| t <= tq);
        let a = b - 1;
        let h = self.t[b] - self.t[a];
        let s = (tq - self.t[a]) / h;
        let (y0, y1, m0, m1) = (self.v[a], self.v[b], self.slope[a] * h, self.slope[b] * h);
        let (s2, s3) = (s * s, s * s * s);
        let value = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * y1
            + (s3 - s2) * m1;
        let d = (6.0 * s2 - 6.0 * s) * y0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * y1
            + (3.0 * s2 - 2.0 * s) * m1;
        (value, d / h)
    }

    fn push(&mut self, t: f64, v: f64, slope: f64) {
        if self.t.last().is_some_and(|&last| last >= t) {
            self.t.pop();
            self.v.pop();
            self.slope.pop();
        }
        self.t.push(t);
        self.v.push(v);
        self.slope.push(slope);
    }
}

pub struct HandHbc {
    pub p: Params,
    kappa_s: f64,
    t_on: f64,
    d_on: f64,
    /// The commanded valve is open (from the period's start to its on-time).
    on: bool,
    mode: f64,
    /// Delay of `p_A + (Z - R/2) q_b` (gives c_a) and of `p_0 + (Z - R/2) q_a` (c_b).
    hist: [History; 2],
    start_inputs: Option<[f64; 2]>,
}

impl HandHbc {
    pub fn new() -> HandHbc {
        HandHbc {
            p: Params::shipped(),
            kappa_s: 0.0,
            t_on: 0.0,
            d_on: 0.0,
            on: false,
            mode: 0.0,
            hist: Default::default(),
            start_inputs: None,
        }
    }

    /// The wave line's characteristics c_a, c_b at `t` and their slopes.
    fn characteristics(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        let tq = t - self.p.delay;
        match self.start_inputs {
            Some(start) if tq <= self.hist[0].t.first().copied().unwrap_or(f64::INFINITY) => {
                (start, [0.0; 2])
            }
            _ => {
                let (a, da) = self.hist[0].at(tq);
                let (b, db) = self.hist[1].at(tq);
                ([a, b], [da, db])
            }
        }
    }

    fn commands(&self, t: f64) -> (f64, f64) {
        let _ = t;
        let on = self.on;
        let y_p = if self.kappa_s > 0.0 && on { 1.0 } else { 0.0 };
        let y_t = if self.kappa_s < 0.0 && on { 1.0 } else { 0.0 };
        (y_p, y_t)
    }

    fn f_load<T: Num>(&self, x: &[T]) -> T {
        let p = &self.p;
        let (p_a, s, v) = (x[4], x[5], x[6]);
        let f_hyd = p_a * p.a_1 - T::from(p.p_s * p.a_2);
        let mut f_stop = T::from(0.0);
        if s.val() < 0.0 {
            let f = -(s * p.c_stop) - v * p.d_stop;
            f_stop = if f.val() > 0.0 { f } else { T::from(0.0) };
        }
        if s.val() > p.stroke {
            let f = -((s - T::from(p.stroke)) * p.c_stop) - v * p.d_stop;
            f_stop = f_stop + if f.val() < 0.0 { f } else { T::from(0.0) };
        }
        f_hyd + f_stop - T::from(p.m * p.g)
    }

    fn spool<T: Num>(&self, command: f64, s: T) -> T {
        let rate = 1.0 / self.p.t_sw;
        clamp((T::from(command) - s) * (1.0 / self.p.t_track), -rate, rate)
    }

    fn check_valve<T: Num>(&self, dp: T) -> T {
        let x = clamp(dp * (1.0 / self.p.dp_open), 0.0, 1.0);
        let a = if self.p.c2 {
            x * x * x * (T::from(10.0) - x * 15.0 + x * x * 6.0)
        } else {
            x * x * (T::from(3.0) - x * 2.0)
        };
        a * self.p.k_cv * reg_root(dp, self.p.dp_tr_cv)
    }

    fn switching_valve<T: Num>(&self, s: T, dp: T) -> T {
        let o = self.p.overlap;
        let a = (s - T::from(o)) * (1.0 / (1.0 - o));
        let a = if a.val() > 0.0 { a } else { T::from(0.0) };
        a * self.p.k_sv * reg_root(dp, self.p.dp_tr_sv)
    }

    /// Capacitance of node A: accumulator gas and oil, hose and chamber oil.
    fn capacitance_a<T: Num>(&self, p_a: T, s: T) -> T {
        let p = &self.p;
        let (gas, v_g) = if p_a.val() >= p.p_full {
            (T::from(0.0), T::from(p.v_g_min))
        } else if p_a.val() > p.p_0g {
            let v_g = (T::from(p.p_0g) / p_a).powf(1.0 / p.kappa) * p.v_a;
            (v_g / (p_a * p.kappa), v_g)
        } else {
            (T::from(0.0), T::from(p.v_a))
        };
        let oil = (T::from(p.v_a) - v_g) * (1.0 / p.e) + T::from(p.v_oil / p.e);
        gas + oil + (T::from(p.v_0a) + s * p.a_1) * (1.0 / p.e)
    }

    /// The right-hand side, generic over plain values and dual numbers.
    fn eval<T: Num>(&self, t: f64, x: &[T], dx: &mut [T]) {
        let p = &self.p;
        let ([c_a, c_b], _) = self.characteristics(t);
        let (y_p, y_t) = self.commands(t);
        let (w_sp, w_st, p_0, p_a, s, v) = (x[1], x[2], x[3], x[4], x[5], x[6]);
        let zr = p.z + p.r / 2.0;
        let q_a = (p_0 - T::from(c_a)) * (1.0 / zr);
        let q_b = (p_a - T::from(c_b)) * (1.0 / zr);
        let q_p = self.switching_valve(w_sp, T::from(p.p_s) - p_0);
        let q_t = self.switching_valve(w_st, p_0 - T::from(p.p_t));
        let q_cp = self.check_valve(p_0 - T::from(p.p_s));
        let q_ct = self.check_valve(T::from(p.p_t) - p_0);
        dx[0] = (q_p - q_cp - v * p.a_2) * p.p_s;
        dx[1] = self.spool(y_p, w_sp);
        dx[2] = self.spool(y_t, w_st);
        dx[3] = (q_p - q_t - q_cp + q_ct - q_a) * (p.e / p.v_0);
        dx[4] = (-q_b - v * p.a_1) / self.capacitance_a(p_a, s);
        dx[5] = v;
        let f_load = self.f_load(x);
        let f_f = if self.mode == 0.0 {
            f_load
        } else {
            let e = (v * (1.0 / p.v_stribeck)).sq().neg_exp();
            v * p.d_v + (e * (p.r_h - p.d_c) + T::from(p.d_c)) * self.mode
        };
        dx[6] = (f_load - f_f) * (1.0 / p.m);
    }

    /// The two delay inputs at `(t, x)` and their time derivatives.
    fn delay_inputs(&self, t: f64, x: &[f64]) -> ([f64; 2], [f64; 2]) {
        let p = &self.p;
        let mut dx = [0.0; 7];
        self.eval(t, x, &mut dx);
        let ([c_a, c_b], [dc_a, dc_b]) = self.characteristics(t);
        let zr = p.z + p.r / 2.0;
        let k = p.z - p.r / 2.0;
        let (q_a, q_b) = ((x[3] - c_a) / zr, (x[4] - c_b) / zr);
        let (dq_a, dq_b) = ((dx[3] - dc_a) / zr, (dx[4] - dc_b) / zr);
        (
            [x[4] + k * q_b, x[3] + k * q_a],
            [dx[4] + k * dq_b, dx[3] + k * dq_a],
        )
    }

    /// The delays' inputs at the start, where each line end reads the other's input of
    /// the same instant: the linear loop `c_a = p_A + k (p_A - c_b)/zr`,
    /// `c_b = p_0 + k (p_0 - c_a)/zr` solved.
    fn start_inputs(&self, x: &[f64]) -> [f64; 2] {
        let p = &self.p;
        let r = (p.z - p.r / 2.0) / (p.z + p.r / 2.0);
        let (p_0, p_a) = (x[3], x[4]);
        [(p_a - r * p_0) / (1.0 - r), (p_0 - r * p_a) / (1.0 - r)]
    }

    fn reference(&self, t: f64) -> f64 {
        self.p.x_start + self.p.amplitude * (2.0 * PI * self.p.f * t).sin()
    }
}

impl OdeModel for HandHbc {
    fn n_states(&self) -> usize {
        7
    }
    fn n_roots(&self) -> usize {
        3
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        let h = self.p.p_hold();
        x.copy_from_slice(&[0.0, 0.0, 0.0, h, h, self.p.x_start, 0.0]);
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.eval(t, x, dx)
    }
    fn jvp(&self, t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
        let xd: Vec<Dual> = x.iter().zip(v).map(|(&a, &b)| Dual(a, b)).collect();
        let mut dd = [Dual(0.0, 0.0); 7];
        self.eval(t, &xd, &mut dd);
        jv.iter_mut().zip(&dd).for_each(|(j, d)| *j = d.1);
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        let rows: [&[usize]; 7] = [
            &[1, 3, 6],
            &[1],
            &[2],
            &[1, 2, 3],
            &[4, 5, 6],
            &[6],
            &[4, 5, 6],
        ];
        let mut p = Vec::new();
        for (r, cols) in rows.iter().enumerate() {
            p.extend(cols.iter().map(|&c| (r, c)));
        }
        p
    }
    fn roots(&self, _t: f64, x: &[f64], g: &mut [f64]) {
        let f = self.f_load(x);
        g.copy_from_slice(&[f - self.p.r_h, f + self.p.r_h, x[6]]);
    }
    fn next_time_event(&self, after: f64) -> Option<f64> {
        let k = (after / self.p.period).floor() + 1.0;
        let sample = k * self.p.period;
        let off = self.t_on + self.d_on;
        Some(if self.on && off > after && off < sample {
            off
        } else {
            sample
        })
    }
    fn event(&mut self, t: f64, x: &mut [f64], cause: EventCause) -> EventAction {
        if cause == EventCause::Initial {
            self.start_inputs = Some(self.start_inputs(x));
        }
        if self.on && t >= self.t_on + self.d_on {
            self.on = false;
        }
        let k = (t / self.p.period).round();
        if (t - k * self.p.period).abs() < 1e-12 || cause == EventCause::Initial {
            let kappa = (self.p.k_p * (self.reference(t) - x[5])).clamp(-1.0, 1.0);
            self.kappa_s = kappa;
            self.t_on = t;
            let full = kappa.abs() > 1.0 - 1e-9;
            self.d_on = if full {
                2.0 * self.p.period
            } else {
                kappa.abs() * self.p.period
            };
            self.on = self.d_on > 0.0;
        }
        let f = self.f_load(x);
        let r_h = self.p.r_h;
        if self.mode == 0.0 && f > r_h {
            self.mode = 1.0;
        } else if self.mode == 0.0 && f < -r_h {
            self.mode = -1.0;
        } else if (self.mode == 1.0 && x[6] < 0.0) || (self.mode == -1.0 && x[6] > 0.0) {
            self.mode = 0.0;
            x[6] = 0.0;
        }
        EventAction::Continue
    }
    fn max_step(&self) -> Option<f64> {
        Some(self.p.delay)
    }
    fn accepted_step(&mut self, t: f64, x: &[f64]) {
        let (v, slope) = self.delay_inputs(t, x);
        for i in 0..2 {
            self.hist[i].push(t, v[i], slope[i]);
        }
    }
    fn state_nominal(&self, i: usize) -> f64 {
        [1.0, 1.0, 1.0, 1e5, 1e5, 1.0, 1.0][i]
    }
    fn n_outputs(&self) -> usize {
        2
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out.copy_from_slice(&[x[4], x[5]]);
    }
}
