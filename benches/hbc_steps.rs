//! What limits the step size of `HBC030.Experiments.SineTracking`:
//! `cargo bench --bench hbc_steps` (`STOP=seconds`, default 0.5; `METHOD=bdf|esdirk34|tr-bdf2`).
//!
//! Runs the shipped model through the library's own integrator behind a wrapper that
//! watches every accepted step and event (it changes nothing), and prints:
//! (a) the run's statistics and the steps per interval between events, split by the cause
//!     of the event that opened the interval (PWM/time edge or state event);
//! (b) how many steps follow each event before the step size is back to its median, and
//!     the step size distribution;
//! (c) how many steps end on the max-step bound (the wave line's delay time);
//! (d) which state's error estimate limits the step: the same run again with one state's
//!     absolute tolerance 1000x looser at a time (the state whose loosening saves most steps
//!     is the one the error test is held by).

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Instant;

use hydrosim::diagnostics::Report;
use hydrosim::flat::FlatModel;
use hydrosim::pipeline::{self, LibraryOptions, SimulateOptions};
use hydrosim::runtime::SimModel;
use hydrosim::solve::{
    self, EventAction, EventCause, Method, OdeModel, OutputRange, ResultSink, SolverOptions, Stats,
};

/// Discards rows.
struct Null;
impl ResultSink for Null {
    fn row(&mut self, _t: f64, _v: &[f64]) -> std::io::Result<()> {
        Ok(())
    }
}

/// What the wrapper saw: accepted step times, and events (time, is a state event).
#[derive(Default)]
struct Trace {
    steps: Vec<f64>,
    events: Vec<(f64, bool)>,
    /// `TRACE=t0`: every step in [t0, t0 + 10 ms] is printed.
    window: Option<f64>,
}

/// The shipped model, watched; `loosen` multiplies one state's nominal value by 1000.
struct Watched {
    inner: SimModel,
    trace: Rc<RefCell<Trace>>,
    loosen: Option<usize>,
}

impl OdeModel for Watched {
    fn n_states(&self) -> usize {
        self.inner.n_states()
    }
    fn n_roots(&self) -> usize {
        self.inner.n_roots()
    }
    fn initial_state(&self, t: f64, x: &mut [f64]) {
        self.inner.initial_state(t, x)
    }
    fn initialization_failed(&self) -> bool {
        self.inner.initialization_failed()
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.inner.rhs(t, x, dx)
    }
    fn jvp(&self, t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
        self.inner.jvp(t, x, v, jv)
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        self.inner.jacobian_sparsity()
    }
    fn roots(&self, t: f64, x: &[f64], g: &mut [f64]) {
        self.inner.roots(t, x, g)
    }
    fn next_time_event(&self, after: f64) -> Option<f64> {
        self.inner.next_time_event(after)
    }
    fn event(&mut self, t: f64, x: &mut [f64], cause: EventCause) -> EventAction {
        let state = matches!(cause, EventCause::State { .. });
        let mut tr = self.trace.borrow_mut();
        if tr.window.is_some_and(|t0| t >= t0 && t <= t0 + 0.01) {
            println!("    event at {t:.7}: {cause:?}");
        }
        tr.events.push((t, state));
        drop(tr);
        self.inner.event(t, x, cause)
    }
    fn acts_at_terminal(&self) -> bool {
        self.inner.acts_at_terminal()
    }
    fn max_step(&self) -> Option<f64> {
        self.inner.max_step()
    }
    fn accepted_step(&mut self, t: f64, x: &[f64]) {
        let mut tr = self.trace.borrow_mut();
        if let Some(t0) = tr.window.filter(|t0| t >= *t0 && t <= t0 + 0.01) {
            let h = t - tr.steps.last().copied().unwrap_or(t0);
            println!("    {t:.7} h {h:.2e} x {x:.4?}");
        }
        tr.steps.push(t);
        drop(tr);
        self.inner.accepted_step(t, x)
    }
    fn state_nominal(&self, i: usize) -> f64 {
        let k = if self.loosen == Some(i) { 1e3 } else { 1.0 };
        k * self.inner.state_nominal(i)
    }
    fn n_outputs(&self) -> usize {
        self.inner.n_outputs()
    }
    fn outputs(&self, t: f64, x: &[f64], out: &mut [f64]) {
        self.inner.outputs(t, x, out)
    }
    fn output_ranges(&self) -> Vec<OutputRange> {
        self.inner.output_ranges()
    }
}

fn flat() -> FlatModel {
    let mut report = Report::new();
    let target = "HBC030.Experiments.SineTracking";
    let flat = report.flatten(target, None, &LibraryOptions::default());
    assert!(!report.has_errors(), "{}", report.render());
    flat.unwrap()
}

fn method() -> Method {
    match std::env::var("METHOD").as_deref() {
        Ok("esdirk34") => Method::Esdirk34,
        Ok("tr-bdf2") => Method::TrBdf2,
        _ => Method::Bdf,
    }
}

/// One run; returns the statistics, the trace and the state names.
fn run(flat: &FlatModel, loosen: Option<usize>) -> (Stats, Trace, f64) {
    let stop = std::env::var("STOP")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.5);
    let analysis = pipeline::analyse(flat).unwrap();
    let compiled = pipeline::compile(flat, &analysis).unwrap();
    let so = SimulateOptions {
        stop: Some(stop),
        method: method(),
        ..SimulateOptions::default()
    };
    let opts: SolverOptions = pipeline::solver_options(flat, &so).unwrap();
    let window = std::env::var("TRACE").ok().and_then(|v| v.parse().ok());
    let window = window.filter(|_| loosen.is_none());
    let trace = Rc::new(RefCell::new(Trace {
        window,
        ..Trace::default()
    }));
    let model = Watched {
        inner: SimModel::new(compiled, opts.start),
        trace: trace.clone(),
        loosen,
    };
    let h_max = model.max_step().unwrap_or(f64::INFINITY);
    let stats = solve::integrate(model, &opts, &mut Null).expect("the run succeeds");
    let trace = Rc::try_unwrap(trace).ok().unwrap().into_inner();
    (stats, trace, h_max)
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q) as usize]
}

/// Steps per interval between events, by the cause of the event opening it.
fn per_interval(tr: &Trace) -> (Vec<usize>, Vec<usize>) {
    let (mut time, mut state) = (Vec::new(), Vec::new());
    for (k, &(t0, is_state)) in tr.events.iter().enumerate() {
        let t1 = tr.events.get(k + 1).map_or(f64::INFINITY, |e| e.0);
        let n = tr.steps.iter().filter(|&&t| t > t0 && t <= t1).count();
        if is_state { &mut state } else { &mut time }.push(n);
    }
    (time, state)
}

fn summary(name: &str, v: &[usize]) {
    if v.is_empty() {
        return println!("  {name}: none");
    }
    let mut f: Vec<f64> = v.iter().map(|&n| n as f64).collect();
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    let (med, p90, max) = (
        quantile(&mut f, 0.5),
        quantile(&mut f, 0.9),
        quantile(&mut f, 1.0),
    );
    println!(
        "  {name}: {} intervals, steps mean {mean:.0}, median {med}, p90 {p90}, max {max}",
        v.len()
    );
}

/// Step sizes, and how many steps after each event pass before h reaches the median.
fn step_sizes(tr: &Trace, h_max: f64) {
    let mut h: Vec<f64> = tr.steps.windows(2).map(|w| w[1] - w[0]).collect();
    let n = h.len();
    let at_max = h.iter().filter(|&&s| s >= 0.999 * h_max).count();
    let tiny = h.iter().filter(|&&s| s < 1e-7).count();
    let mut sorted = h.clone();
    let med = quantile(&mut sorted, 0.5);
    println!(
        "  h: min {:.2e}, p10 {:.2e}, median {med:.2e}, p90 {:.2e}, max {:.2e} (max_step {h_max:.3e})",
        quantile(&mut sorted, 0.0),
        quantile(&mut sorted, 0.1),
        quantile(&mut sorted, 0.9),
        quantile(&mut sorted, 1.0)
    );
    println!("  steps ending on the max-step bound: {at_max} of {n}; steps below 1e-7 s: {tiny}");
    let mut recover = Vec::new();
    for &(te, _) in &tr.events {
        let first = tr.steps.partition_point(|&t| t <= te);
        let k = h[first.min(n)..].iter().position(|&s| s >= med);
        recover.push(k.unwrap_or(0));
    }
    summary("steps after an event until h >= median", &recover);
    h.clear();
}

fn main() {
    let flat = flat();
    let clock = Instant::now();
    let (stats, trace, h_max) = run(&flat, None);
    let wall = clock.elapsed();
    println!(
        "(a) {:?}, wall {:.0} ms",
        method(),
        wall.as_secs_f64() * 1e3
    );
    println!(
        "  steps {} (rejected {}), Newton {} (failed {}), LU {}, rhs {}, jvp {}, jac {}",
        stats.steps,
        stats.rejected_steps,
        stats.nonlinear_iterations,
        stats.nonlinear_failures,
        stats.linear_setups,
        stats.rhs_evals,
        stats.jvp_evals,
        stats.jac_evals
    );
    println!(
        "  events: {} time, {} state",
        stats.time_events, stats.state_events
    );
    let (time, state) = per_interval(&trace);
    summary("after a time event", &time);
    summary("after a state event", &state);
    println!("(b, c)");
    step_sizes(&trace, h_max);
    if std::env::var("LOOSEN").is_err() {
        return;
    }
    println!("(d) one state's atol x1000: steps (saved)");
    let analysis = pipeline::analyse(&flat).unwrap();
    let names: Vec<String> = analysis
        .sorted
        .states
        .iter()
        .map(|v| flat.variables[v.0 as usize].name.clone())
        .collect();
    for (i, name) in names.iter().enumerate() {
        let (s, _, _) = run(&flat, Some(i));
        let saved = stats.steps as f64 - s.steps as f64;
        println!("  {i} {name:<30} {:>8} ({saved:+.0})", s.steps);
    }
}
