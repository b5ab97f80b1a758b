//! The integrator driver (`hydrosim::solve`) against analytic solutions, with hand-written
//! models: accuracy per method, time and state events, dense vs sparse, and clean errors.

use std::cell::RefCell;
use std::io;
use std::rc::Rc;

use hydrosim::solve::{
    EventAction, EventCause, LinearAlgebra, MemorySink, Method, OdeModel, ResultSink, SolveError,
    SolverOptions, integrate, integrate_shared,
};

const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

fn opts(method: Method, stop: f64, interval: f64) -> SolverOptions {
    SolverOptions {
        method,
        ..SolverOptions::new(0.0, stop, interval)
    }
}

/// x' = -k x, the output is x.
struct Decay {
    k: f64,
}

impl OdeModel for Decay {
    fn n_states(&self) -> usize {
        1
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        x[0] = 1.0;
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = -self.k * x[0];
    }
    fn jvp(&self, _t: f64, _x: &[f64], v: &[f64], jv: &mut [f64]) {
        jv[0] = -self.k * v[0];
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![(0, 0)]
    }
    fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    fn next_time_event(&self, _after: f64) -> Option<f64> {
        None
    }
    fn event(&mut self, _t: f64, _x: &mut [f64], _c: EventCause) -> EventAction {
        EventAction::Continue
    }
    fn n_outputs(&self) -> usize {
        1
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out[0] = x[0];
    }
}

#[test]
fn exponential_decay_matches_exp_for_each_method() {
    for method in METHODS {
        let mut sink = MemorySink::default();
        let stats = integrate(Decay { k: 2.0 }, &opts(method, 3.0, 0.1), &mut sink).unwrap();
        assert_eq!(sink.rows.len(), 31);
        assert_eq!(sink.rows.last().unwrap().0, 3.0);
        let worst = sink
            .rows
            .iter()
            .map(|(t, v)| (v[0] - (-2.0 * t).exp()).abs())
            .fold(0.0, f64::max);
        println!(
            "decay {method:?}: max error {worst:e}, {} steps",
            stats.steps
        );
        assert!(worst < 2e-5, "{method:?}: max error {worst:e}");
    }
}

/// x'' = -w^2 x as (x, v); outputs are x and v.
struct Oscillator {
    w: f64,
}

impl OdeModel for Oscillator {
    fn n_states(&self) -> usize {
        2
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        x.copy_from_slice(&[1.0, 0.0]);
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = x[1];
        dx[1] = -self.w * self.w * x[0];
    }
    fn jvp(&self, _t: f64, _x: &[f64], v: &[f64], jv: &mut [f64]) {
        jv[0] = v[1];
        jv[1] = -self.w * self.w * v[0];
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![(0, 1), (1, 0)]
    }
    fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    fn next_time_event(&self, _after: f64) -> Option<f64> {
        None
    }
    fn event(&mut self, _t: f64, _x: &mut [f64], _c: EventCause) -> EventAction {
        EventAction::Continue
    }
    fn n_outputs(&self) -> usize {
        2
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out.copy_from_slice(x);
    }
}

#[test]
fn harmonic_oscillator_keeps_amplitude_frequency_and_phase_over_20_periods() {
    let w = 2.0 * std::f64::consts::PI;
    for method in METHODS {
        let mut sink = MemorySink::default();
        let stats = integrate(Oscillator { w }, &opts(method, 20.0, 0.01), &mut sink).unwrap();
        let worst = sink
            .rows
            .iter()
            .map(|(_, v)| ((v[0] * v[0] + v[1] * v[1] / (w * w)).sqrt() - 1.0).abs())
            .fold(0.0, f64::max);
        println!(
            "oscillator {method:?}: amplitude drift {worst:e}, {} steps",
            stats.steps
        );
        assert!(worst < 0.01, "{method:?}: amplitude drift {worst:e}");
        // The amplitude alone passes a solution at the wrong frequency or phase: the analytic
        // solution is x = cos(w t), v = -w sin(w t), row by row over the 20 periods.
        let deviation = sink
            .rows
            .iter()
            .map(|(t, v)| {
                (v[0] - (w * t).cos())
                    .abs()
                    .max((v[1] / w + (w * t).sin()).abs())
            })
            .fold(0.0, f64::max);
        println!("oscillator {method:?}: max deviation from cos(w t) {deviation:e}");
        assert!(
            deviation < 0.01,
            "{method:?}: max deviation from cos(w t), -sin(w t) {deviation:e}"
        );
        // Frequency: the upward zero crossings of x are at (k + 3/4) periods (period 1 s).
        let rows = &sink.rows;
        let crossings: Vec<f64> = (1..rows.len())
            .filter(|&i| rows[i - 1].1[0] < 0.0 && rows[i].1[0] >= 0.0)
            .map(|i| {
                let ((t0, a), (t1, b)) =
                    ((rows[i - 1].0, rows[i - 1].1[0]), (rows[i].0, rows[i].1[0]));
                t0 + (t1 - t0) * (-a) / (b - a)
            })
            .collect();
        assert_eq!(crossings.len(), 20, "{method:?}: {crossings:?}");
        for (k, c) in crossings.iter().enumerate() {
            assert!(
                (c - (k as f64 + 0.75)).abs() < 1e-3,
                "{method:?}: upward crossing {k} at {c}, analytic {}",
                k as f64 + 0.75
            );
        }
    }
}

/// A ball dropped from `h0`; the root h = 0 reverses v with restitution `e`.
struct Ball {
    g: f64,
    e: f64,
    impacts: Rc<RefCell<Vec<f64>>>,
}

impl OdeModel for Ball {
    fn n_states(&self) -> usize {
        2
    }
    fn n_roots(&self) -> usize {
        1
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        x.copy_from_slice(&[1.0, 0.0]);
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = x[1];
        dx[1] = -self.g;
    }
    fn jvp(&self, _t: f64, _x: &[f64], v: &[f64], jv: &mut [f64]) {
        jv[0] = v[1];
        jv[1] = 0.0;
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![(0, 1)]
    }
    fn roots(&self, _t: f64, x: &[f64], g: &mut [f64]) {
        g[0] = x[0];
    }
    fn next_time_event(&self, _after: f64) -> Option<f64> {
        None
    }
    fn event(&mut self, t: f64, x: &mut [f64], cause: EventCause) -> EventAction {
        // only the downward crossing is an impact; h rising back through 0 is not
        if cause == (EventCause::State { roots: vec![0] }) && x[1] < 0.0 {
            self.impacts.borrow_mut().push(t);
            x[1] *= -self.e;
        }
        EventAction::Continue
    }
    fn n_outputs(&self) -> usize {
        2
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out.copy_from_slice(x);
    }
}

#[test]
fn bouncing_ball_impact_times_match_analytic() {
    let (g, e, h0): (f64, f64, f64) = (9.81, 0.8, 1.0);
    let t1 = (2.0 * h0 / g).sqrt();
    let v1 = g * t1;
    let mut expected = vec![t1];
    for k in 1..4 {
        let last = *expected.last().unwrap();
        expected.push(last + 2.0 * e.powi(k) * v1 / g);
    }
    for method in METHODS {
        let impacts = Rc::new(RefCell::new(vec![]));
        let ball = Ball {
            g,
            e,
            impacts: impacts.clone(),
        };
        let mut sink = MemorySink::default();
        let stats = integrate(ball, &opts(method, 3.0, 0.01), &mut sink).unwrap();
        let found = impacts.borrow().clone();
        println!(
            "ball {method:?}: impacts {found:?}, {} state events",
            stats.state_events
        );
        assert!(found.len() >= 4, "{method:?}: {found:?}");
        for (f, x) in found.iter().zip(&expected) {
            assert!(
                (f - x).abs() < 1e-6,
                "{method:?}: impact at {f}, expected {x}"
            );
        }
        // the rows at each impact: left limit falling, right limit rising
        let i = sink.rows.iter().position(|(t, _)| *t == found[0]).unwrap();
        assert_eq!(sink.rows[i + 1].0, found[0]);
        assert!(sink.rows[i].1[1] < 0.0 && sink.rows[i + 1].1[1] > 0.0);
    }
}

/// A volume fed by a 100 Hz PWM valve: p' = b*u - a*p, u switched by time events.
struct Pwm {
    a: f64,
    b: f64,
    /// Switching times, on at even indices, off at odd ones.
    schedule: Vec<f64>,
    u: f64,
}

const PERIOD: f64 = 0.01;
const DUTY: f64 = 0.3;

impl Pwm {
    fn new(stop: f64) -> Self {
        let n = (stop / PERIOD).round() as usize;
        let schedule = (0..=n)
            .flat_map(|k| [k as f64 * PERIOD, (k as f64 + DUTY) * PERIOD])
            .filter(|&t| t <= stop)
            .collect();
        Self {
            a: 200.0,
            b: 200.0 * 100.0,
            schedule,
            u: 0.0,
        }
    }

    /// The exact solution at `t` from p(0) = 0, piece by piece.
    fn exact(&self, t: f64) -> f64 {
        let (mut p, mut t0, mut u) = (0.0, 0.0, 1.0);
        for &ts in self.schedule.iter().skip(1) {
            let t1 = ts.min(t);
            let eq = self.b * u / self.a;
            p = eq + (p - eq) * (-self.a * (t1 - t0)).exp();
            if ts >= t {
                return p;
            }
            (t0, u) = (ts, 1.0 - u);
        }
        let eq = self.b * u / self.a;
        eq + (p - eq) * (-self.a * (t - t0)).exp()
    }
}

impl OdeModel for Pwm {
    fn n_states(&self) -> usize {
        1
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        x[0] = 0.0;
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = self.b * self.u - self.a * x[0];
    }
    fn jvp(&self, _t: f64, _x: &[f64], v: &[f64], jv: &mut [f64]) {
        jv[0] = -self.a * v[0];
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![(0, 0)]
    }
    fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    fn next_time_event(&self, after: f64) -> Option<f64> {
        self.schedule.iter().copied().find(|&t| t > after)
    }
    fn event(&mut self, t: f64, _x: &mut [f64], _c: EventCause) -> EventAction {
        let i = self
            .schedule
            .iter()
            .position(|&s| (s - t).abs() < 1e-12)
            .unwrap();
        self.u = if i % 2 == 0 { 1.0 } else { 0.0 };
        EventAction::Continue
    }
    fn state_nominal(&self, _i: usize) -> f64 {
        100.0
    }
    fn n_outputs(&self) -> usize {
        2
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out.copy_from_slice(&[x[0], self.u]);
    }
}

/// Times that appear in two consecutive rows: the event instants.
fn event_instants(rows: &[(f64, Vec<f64>)]) -> Vec<f64> {
    rows.windows(2)
        .filter(|w| w[0].0 == w[1].0)
        .map(|w| w[0].0)
        .collect()
}

#[test]
fn pwm_switching_instants_and_trajectory_are_exact() {
    let stop = 0.1;
    for method in METHODS {
        let model = Pwm::new(stop);
        let schedule = model.schedule.clone();
        let mut sink = MemorySink::default();
        let stats = integrate(model, &opts(method, stop, 0.001), &mut sink).unwrap();
        let instants = event_instants(&sink.rows);
        // every switching time after the start, the one at stop included, is an event with
        // two rows
        let inner: Vec<f64> = schedule
            .iter()
            .copied()
            .filter(|&t| t > 0.0 && t <= stop + 1e-12)
            .collect();
        assert_eq!(instants.len(), inner.len(), "{method:?}: {instants:?}");
        for (got, want) in instants.iter().zip(&inner) {
            assert!(
                (got - want).abs() < 1e-9,
                "{method:?}: event at {got}, expected {want}"
            );
        }
        for w in sink.rows.windows(2).filter(|w| w[0].0 == w[1].0) {
            assert_ne!(
                w[0].1[1], w[1].1[1],
                "{method:?}: u must switch at {}",
                w[0].0
            );
        }
        let exact = Pwm::new(stop);
        let worst = sink
            .rows
            .iter()
            .map(|(t, v)| (v[0] - exact.exact(*t)).abs() / 100.0)
            .fold(0.0, f64::max);
        println!(
            "pwm {method:?}: max rel error {worst:e}, {} steps",
            stats.steps
        );
        assert!(worst < 5e-5, "{method:?}: max relative error {worst:e}");
        assert_eq!(stats.time_events, inner.len());
    }
}

/// x0' = -x0, xi' = -xi + max(x(i-1), 0): the exact solution from x0 = (1, 0, ...) is
/// xi = t^i e^-t / i!. The JVP branches on x, so probing it with NaN at the start (where
/// x(i-1) = 0) would miss every coupling; the model's own pattern must be used.
struct Chain {
    n: usize,
}

impl OdeModel for Chain {
    fn n_states(&self) -> usize {
        self.n
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        x.fill(0.0);
        x[0] = 1.0;
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = -x[0];
        for i in 1..self.n {
            dx[i] = -x[i] + x[i - 1].max(0.0);
        }
    }
    fn jvp(&self, _t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
        jv[0] = -v[0];
        for i in 1..self.n {
            jv[i] = -v[i] + if x[i - 1] > 0.0 { v[i - 1] } else { 0.0 };
        }
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        (0..self.n)
            .map(|i| (i, i))
            .chain((1..self.n).map(|i| (i, i - 1)))
            .collect()
    }
    fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    fn next_time_event(&self, _after: f64) -> Option<f64> {
        None
    }
    fn event(&mut self, _t: f64, _x: &mut [f64], _c: EventCause) -> EventAction {
        EventAction::Continue
    }
    fn n_outputs(&self) -> usize {
        self.n
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out.copy_from_slice(x);
    }
}

fn poisson(i: usize, t: f64) -> f64 {
    (1..=i).fold((-t).exp(), |acc, k| acc * t / k as f64)
}

#[test]
fn dense_and_sparse_agree_on_a_60_state_chain() {
    let mut results = vec![];
    for linear in [LinearAlgebra::Dense, LinearAlgebra::Sparse] {
        let o = SolverOptions {
            linear,
            ..opts(Method::Bdf, 10.0, 0.5)
        };
        let mut sink = MemorySink::default();
        let stats = integrate(Chain { n: 60 }, &o, &mut sink).unwrap();
        assert_eq!(stats.linear, Some(linear));
        assert!(stats.jac_evals > 0);
        let worst = sink
            .rows
            .iter()
            .flat_map(|(t, v)| {
                v.iter()
                    .enumerate()
                    .map(move |(i, x)| (x - poisson(i, *t)).abs())
            })
            .fold(0.0, f64::max);
        println!("chain {linear:?}: max error {worst:e}, {stats:?}");
        assert!(worst < 1e-5, "{linear:?}: max error {worst:e}");
        results.push(sink.rows);
    }
    for (d, s) in results[0].iter().zip(&results[1]) {
        assert_eq!(d.0, s.0);
        for (a, b) in d.1.iter().zip(&s.1) {
            assert!(
                (a - b).abs() < 1e-9,
                "dense {a} vs sparse {b} at t = {}",
                d.0
            );
        }
    }
    let auto = SolverOptions {
        linear: LinearAlgebra::Auto,
        ..opts(Method::Bdf, 1.0, 0.5)
    };
    let stats = integrate(Chain { n: 60 }, &auto, &mut MemorySink::default()).unwrap();
    assert_eq!(stats.linear, Some(LinearAlgebra::Sparse));
}

/// x' = -x, but NaN from t = 0.5 on.
struct Poisoned;

impl OdeModel for Poisoned {
    fn n_states(&self) -> usize {
        1
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        x[0] = 1.0;
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = if t >= 0.5 { f64::NAN } else { -x[0] };
    }
    fn jvp(&self, _t: f64, _x: &[f64], v: &[f64], jv: &mut [f64]) {
        jv[0] = -v[0];
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![(0, 0)]
    }
    fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    fn next_time_event(&self, _after: f64) -> Option<f64> {
        None
    }
    fn event(&mut self, _t: f64, _x: &mut [f64], _c: EventCause) -> EventAction {
        EventAction::Continue
    }
    fn n_outputs(&self) -> usize {
        1
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out[0] = x[0];
    }
}

#[test]
fn nan_from_rhs_is_an_error_with_the_time() {
    for method in METHODS {
        let failure = integrate(
            Poisoned,
            &opts(method, 1.0, 0.1),
            &mut MemorySink::default(),
        )
        .unwrap_err();
        println!("{method:?}: {failure}");
        match failure.error {
            SolveError::NonFinite {
                t,
                index: 0,
                in_rhs: true,
                ..
            } => {
                assert!((0.5..1.0).contains(&t), "{method:?}: t = {t}")
            }
            other => panic!("{method:?}: expected NonFinite, got {other:?}"),
        }
    }
}

struct FailingSink {
    left: usize,
}

impl ResultSink for FailingSink {
    fn row(&mut self, _t: f64, _values: &[f64]) -> io::Result<()> {
        if self.left == 0 {
            return Err(io::Error::other("disk full"));
        }
        self.left -= 1;
        Ok(())
    }
}

#[test]
fn failing_sink_gives_an_output_error() {
    let mut sink = FailingSink { left: 3 };
    let failure = integrate(Decay { k: 1.0 }, &opts(Method::Bdf, 1.0, 0.1), &mut sink).unwrap_err();
    match failure.error {
        SolveError::Output { t, error } => {
            assert!((t - 0.3).abs() < 1e-12, "t = {t}");
            assert_eq!(error.to_string(), "disk full");
        }
        other => panic!("expected Output, got {other:?}"),
    }
    assert_eq!(failure.stats.rows, 3);
}

#[test]
fn max_steps_exceeded_is_a_clear_error() {
    let w = 2.0 * std::f64::consts::PI;
    let o = SolverOptions {
        max_steps: 50,
        ..opts(Method::Bdf, 20.0, 0.1)
    };
    let failure = integrate(Oscillator { w }, &o, &mut MemorySink::default()).unwrap_err();
    println!("{failure}");
    assert!(matches!(
        failure.error,
        SolveError::TooManySteps { steps: 50, .. }
    ));
    assert!(failure.to_string().contains("maximum number of steps (50)"));
    assert_eq!(failure.stats.steps, 50);
}

/// x' = u with u = -1 above 0.5 and +1 below: an ideal relay that chatters at x = 0.5.
struct Relay {
    u: f64,
}

impl OdeModel for Relay {
    fn n_states(&self) -> usize {
        1
    }
    fn n_roots(&self) -> usize {
        1
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        x[0] = 0.0;
    }
    fn rhs(&self, _t: f64, _x: &[f64], dx: &mut [f64]) {
        dx[0] = self.u;
    }
    fn jvp(&self, _t: f64, _x: &[f64], _v: &[f64], jv: &mut [f64]) {
        jv[0] = 0.0;
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![]
    }
    fn roots(&self, _t: f64, x: &[f64], g: &mut [f64]) {
        g[0] = x[0] - 0.5;
    }
    fn next_time_event(&self, _after: f64) -> Option<f64> {
        None
    }
    fn event(&mut self, _t: f64, x: &mut [f64], _c: EventCause) -> EventAction {
        self.u = if x[0] > 0.5 { -1.0 } else { 1.0 };
        EventAction::Continue
    }
    fn n_outputs(&self) -> usize {
        1
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out[0] = x[0];
    }
}

#[test]
fn chattering_relay_is_an_error_naming_the_root() {
    let o = SolverOptions {
        max_events_in_window: 100,
        event_window: Some(1e-3),
        ..opts(Method::Bdf, 1.0, 0.1)
    };
    let failure = integrate(Relay { u: 1.0 }, &o, &mut MemorySink::default()).unwrap_err();
    println!("{failure}");
    match failure.error {
        SolveError::Chattering {
            t,
            roots,
            events: 101,
            ..
        } => {
            assert_eq!(roots, vec![0]);
            assert!((0.5..0.51).contains(&t), "t = {t}");
        }
        other => panic!("expected Chattering, got {other:?}"),
    }
}

/// Decay that ends the run at its first time event, and records its accepted steps.
struct Stopper {
    steps: Vec<f64>,
}

impl OdeModel for Stopper {
    fn n_states(&self) -> usize {
        1
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, _t: f64, x: &mut [f64]) {
        x[0] = 1.0;
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = -x[0];
    }
    fn jvp(&self, _t: f64, _x: &[f64], v: &[f64], jv: &mut [f64]) {
        jv[0] = -v[0];
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![(0, 0)]
    }
    fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    fn next_time_event(&self, after: f64) -> Option<f64> {
        (after < 0.35).then_some(0.35)
    }
    fn event(&mut self, _t: f64, _x: &mut [f64], cause: EventCause) -> EventAction {
        match cause {
            EventCause::Time => EventAction::Terminate {
                message: "done".into(),
            },
            _ => EventAction::Continue,
        }
    }
    fn max_step(&self) -> Option<f64> {
        Some(0.01)
    }
    fn accepted_step(&mut self, t: f64, _x: &[f64]) {
        self.steps.push(t);
    }
    fn n_outputs(&self) -> usize {
        1
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out[0] = x[0];
    }
}

#[test]
fn terminate_ends_cleanly_and_max_step_is_respected() {
    for method in METHODS {
        let model = Rc::new(RefCell::new(Stopper { steps: vec![] }));
        let mut sink = MemorySink::default();
        let stats = integrate_shared(model.clone(), &opts(method, 1.0, 0.1), &mut sink).unwrap();
        assert_eq!(stats.terminated.as_deref(), Some("done"));
        assert_eq!(stats.end_time, 0.35);
        let (t, v) = sink.rows.last().unwrap();
        assert_eq!(*t, 0.35);
        assert!((v[0] - (-0.35f64).exp()).abs() < 1e-5);
        let steps = &model.borrow().steps;
        let widest = steps.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        assert!(widest <= 0.01 + 1e-12, "{method:?}: a step of {widest}");
        assert!(stats.steps >= 35, "{method:?}: {} steps", stats.steps);
    }
}

#[test]
fn invalid_options_are_rejected() {
    let o = SolverOptions {
        interval: 0.0,
        ..opts(Method::Bdf, 1.0, 0.1)
    };
    let failure = integrate(Decay { k: 1.0 }, &o, &mut MemorySink::default()).unwrap_err();
    assert!(matches!(failure.error, SolveError::InvalidOptions { .. }));
}

/// The PWM volume over 1 s (200 switching instants after the start, the last at stop):
/// each method keeps the
/// accuracy of the short run over all of them, and takes each as one time event. Prints the
/// cost (the timed comparison is `cargo bench --bench simulate`).
#[test]
fn pwm_over_one_second_stays_exact_for_each_method() {
    let stop = 1.0;
    for method in METHODS {
        let model = Pwm::new(stop);
        let inner = model
            .schedule
            .iter()
            .filter(|&&t| t > 0.0 && t <= stop + 1e-12)
            .count();
        let exact = Pwm::new(stop);
        let mut sink = MemorySink::default();
        let stats = integrate(model, &opts(method, stop, 0.001), &mut sink).unwrap();
        assert_eq!(stats.end_time, stop, "{method:?}");
        assert_eq!(stats.time_events, inner, "{method:?}");
        assert_eq!(event_instants(&sink.rows).len(), inner, "{method:?}");
        let worst = sink
            .rows
            .iter()
            .map(|(t, v)| (v[0] - exact.exact(*t)).abs() / 100.0)
            .fold(0.0, f64::max);
        assert!(worst < 5e-5, "{method:?}: max relative error {worst:e}");
        println!(
            "PWM 1 s {method:?}: steps {} rejected {} rhs {} jvp {} jac {} setups {} wall {:?}",
            stats.steps,
            stats.rejected_steps,
            stats.rhs_evals,
            stats.jvp_evals,
            stats.jac_evals,
            stats.linear_setups,
            stats.wall
        );
        println!("PWM 1 s {method:?}: max relative error {worst:e}");
    }
}
