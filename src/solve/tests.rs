//! Driver tests that need no analytic solution: models without states (time events, roots
//! at visited times, through the language too), the deadline, the interrupt flag and the
//! progress hook, the step statistics. Reads only what the tests build; writes temporary files for the language.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use super::*;

/// No states: `level` toggles at every quarter second (time events), and the root
/// `t - t_cross` counts a crossing. Records every hook call.
#[derive(Default)]
struct Switcher {
    level: f64,
    crossings: usize,
    t_cross: f64,
    steps: Vec<f64>,
    causes: Vec<(f64, EventCause)>,
}

impl OdeModel for Switcher {
    fn n_states(&self) -> usize {
        0
    }
    fn n_roots(&self) -> usize {
        1
    }
    fn initial_state(&self, _t: f64, _x: &mut [f64]) {}
    fn rhs(&self, _t: f64, _x: &[f64], _dx: &mut [f64]) {}
    fn jvp(&self, _t: f64, _x: &[f64], _v: &[f64], _jv: &mut [f64]) {}
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![]
    }
    fn roots(&self, t: f64, _x: &[f64], g: &mut [f64]) {
        g[0] = t - self.t_cross;
    }
    fn next_time_event(&self, after: f64) -> Option<f64> {
        Some((after * 4.0).floor() / 4.0 + 0.25)
    }
    fn event(&mut self, t: f64, _x: &mut [f64], cause: EventCause) -> EventAction {
        match cause {
            EventCause::Time => self.level = 1.0 - self.level,
            EventCause::State { .. } => self.crossings += 1,
            EventCause::Initial | EventCause::Terminal => {}
        }
        self.causes.push((t, cause));
        EventAction::Continue
    }
    fn accepted_step(&mut self, t: f64, _x: &[f64]) {
        self.steps.push(t);
    }
    fn n_outputs(&self) -> usize {
        2
    }
    fn outputs(&self, _t: f64, _x: &[f64], out: &mut [f64]) {
        out[0] = self.level;
        out[1] = self.crossings as f64;
    }
}

fn switcher(t_cross: f64) -> Rc<RefCell<Switcher>> {
    Rc::new(RefCell::new(Switcher {
        t_cross,
        ..Switcher::default()
    }))
}

#[test]
fn zero_state_model_steps_over_grid_and_time_events() {
    let model = switcher(0.33);
    let mut sink = MemorySink::default();
    let opts = SolverOptions::new(0.0, 1.0, 0.1);
    let stats = integrate_shared(model.clone(), &opts, &mut sink).unwrap();
    let m = model.borrow();
    // time events at 0.25, 0.5, 0.75 and at stop; the root crossing at 0.33 is located there
    // (the system is evaluated between visits: no state to interpolate)
    let times: Vec<f64> = m.causes.iter().map(|c| c.0).collect();
    assert_eq!(times.len(), 6, "{times:?}");
    assert_eq!(times[..2], [0.0, 0.25]);
    assert!(
        (times[2] - 0.33).abs() < 1e-11 && times[2] >= 0.33,
        "{times:?}"
    );
    assert_eq!(times[3..], [0.5, 0.75, 1.0]);
    assert_eq!(m.causes[2].1, EventCause::State { roots: vec![0] });
    assert_eq!((stats.time_events, stats.state_events), (4, 1));
    // 11 grid rows, two rows per event, minus the grid rows 0.5 and 1.0 the events stand for
    assert_eq!(sink.rows.len(), 11 + 2 * 5 - 2);
    assert_eq!(stats.rows, sink.rows.len());
    assert_eq!(sink.rows.last().unwrap().0, 1.0);
    assert_eq!(stats.end_time, 1.0);
    let at = |t: f64| {
        sink.rows
            .iter()
            .filter(|r| r.0 == t)
            .map(|r| r.1.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(at(0.25), vec![vec![0.0, 0.0], vec![1.0, 0.0]]);
    assert_eq!(at(times[2]), vec![vec![1.0, 0.0], vec![1.0, 1.0]]);
    assert_eq!(at(0.4), vec![vec![1.0, 1.0]]);
    // the level flips at stop too: left and right limit
    assert_eq!(at(1.0), vec![vec![1.0, 1.0], vec![0.0, 1.0]]);
    // the step hook: in time order, at every visit
    assert!(m.steps.windows(2).all(|w| w[0] <= w[1]), "{:?}", m.steps);
    assert!(m.steps.contains(&0.25) && m.steps.contains(&0.9));
}

/// No states, a time event every `period`; a long run for the run-control tests.
struct Ticker;

impl OdeModel for Ticker {
    fn n_states(&self) -> usize {
        0
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, _t: f64, _x: &mut [f64]) {}
    fn rhs(&self, _t: f64, _x: &[f64], _dx: &mut [f64]) {}
    fn jvp(&self, _t: f64, _x: &[f64], _v: &[f64], _jv: &mut [f64]) {}
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        vec![]
    }
    fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    fn next_time_event(&self, _after: f64) -> Option<f64> {
        None
    }
    fn event(&mut self, _t: f64, _x: &mut [f64], _c: EventCause) -> EventAction {
        EventAction::Continue
    }
    fn max_step(&self) -> Option<f64> {
        Some(0.5)
    }
    fn n_outputs(&self) -> usize {
        1
    }
    fn outputs(&self, t: f64, _x: &[f64], out: &mut [f64]) {
        out[0] = t;
    }
}

#[test]
fn zero_state_model_respects_the_max_step() {
    let mut sink = MemorySink::default();
    let stats = integrate(Ticker, &SolverOptions::new(0.0, 2.0, 2.0), &mut sink).unwrap();
    assert_eq!(stats.steps, 4);
    assert_eq!(sink.rows.len(), 2);
}

/// x' = v, v' = -x: an oscillator; with rtol 1e-12 over 1e9 s it runs for days.
struct Oscillator;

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
        dx[1] = -x[0];
    }
    fn jvp(&self, _t: f64, _x: &[f64], v: &[f64], jv: &mut [f64]) {
        jv[0] = v[1];
        jv[1] = -v[0];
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
        1
    }
    fn outputs(&self, _t: f64, x: &[f64], out: &mut [f64]) {
        out[0] = x[0];
    }
}

fn long_run() -> SolverOptions {
    SolverOptions {
        rtol: 1e-12,
        atol: 1e-12,
        max_steps: usize::MAX,
        ..SolverOptions::new(0.0, 1e9, 0.5)
    }
}

#[test]
fn a_deadline_ends_a_long_run_with_timeout_and_keeps_the_rows() {
    for zero_states in [false, true] {
        let opts = SolverOptions {
            deadline: Some(Instant::now() + Duration::from_millis(200)),
            ..long_run()
        };
        let mut sink = MemorySink::default();
        let started = Instant::now();
        let failure = if zero_states {
            integrate(Ticker, &opts, &mut sink)
        } else {
            integrate(Oscillator, &opts, &mut sink)
        }
        .unwrap_err();
        let wall = started.elapsed();
        let SolveError::Timeout { t } = failure.error else {
            panic!("not a timeout: {}", failure.error);
        };
        assert!(t > 0.0 && t == failure.stats.end_time, "t = {t}");
        assert!(sink.rows.len() > 1 && failure.stats.rows == sink.rows.len());
        assert!(wall < Duration::from_secs(2), "took {wall:?}");
        assert!(failure.error.to_string().contains("time limit"));
    }
}

#[test]
fn an_interrupt_set_before_the_run_stops_it_at_the_start() {
    let flag = Arc::new(AtomicBool::new(true));
    let opts = SolverOptions {
        interrupt: Some(flag.clone()),
        ..long_run()
    };
    for zero_states in [false, true] {
        let mut sink = MemorySink::default();
        let failure = if zero_states {
            integrate(Ticker, &opts, &mut sink)
        } else {
            integrate(Oscillator, &opts, &mut sink)
        }
        .unwrap_err();
        assert!(matches!(failure.error, SolveError::Interrupted { t: 0.0 }));
        assert_eq!(sink.rows.len(), 1, "the initial row stays");
    }
    // a clear flag changes nothing
    flag.store(false, Ordering::Relaxed);
    let opts = SolverOptions::new(0.0, 1.0, 0.1);
    let opts = SolverOptions {
        interrupt: Some(flag),
        ..opts
    };
    assert!(integrate(Oscillator, &opts, &mut MemorySink::default()).is_ok());
}

/// Records progress calls.
#[derive(Default)]
struct Recorder {
    updates: Mutex<Vec<(f64, f64, f64)>>,
    finished: Mutex<Option<f64>>,
}

impl Progress for Recorder {
    fn update(&self, start: f64, t: f64, stop: f64) {
        self.updates.lock().unwrap().push((start, t, stop));
    }
    fn finish(&self, t: f64) {
        *self.finished.lock().unwrap() = Some(t);
    }
}

#[test]
fn progress_hears_increasing_times_and_the_end() {
    let recorder = Arc::new(Recorder::default());
    let hook: Arc<dyn Progress> = recorder.clone();
    let opts = SolverOptions {
        progress: Some(hook),
        ..SolverOptions::new(0.0, 10.0, 0.5)
    };
    let copy = opts.clone();
    assert_eq!(opts, copy);
    assert_ne!(opts, SolverOptions::new(0.0, 10.0, 0.5));
    integrate(Oscillator, &opts, &mut MemorySink::default()).unwrap();
    let updates = recorder.updates.lock().unwrap();
    assert!(updates.len() > 10);
    assert!(updates.iter().all(|u| u.0 == 0.0 && u.2 == 10.0));
    assert!(updates.windows(2).all(|w| w[0].1 <= w[1].1));
    assert_eq!(*recorder.finished.lock().unwrap(), Some(10.0));
}

/// A lossless line between algebraic boundaries (method of characteristics): no states,
/// delays only. Steady, p_B = p0 (no losses); the valve closes at t_c, the pressure at it
/// jumps by Z*q0, and after 2T the wave comes back reflected with its sign changed by the
/// reservoir: p_B = p0 + Z q0 on (t_c, t_c + 2T), p0 - Z q0 on (t_c + 2T, t_c + 4T).
const WATER_HAMMER: &str = "model LineNoStates
  parameter Real Z = 1e10;
  parameter Real T = 0.001;
  parameter Real p0 = 50e5;
  parameter Real q0 = 1e-4;
  parameter Real t_c = 0.002;
  Real p_A;
  Real q_A;
  Real p_B;
  Real q_B;
equation
  p_A = p0;
  q_B = if time < t_c then q0 else 0;
  p_B + Z * q_B = delay(p_A + Z * q_A, T);
  p_A - Z * q_A = delay(p_B - Z * q_B, T);
  annotation(experiment(StopTime = 0.006, Interval = 1e-4));
end LineNoStates;
";

fn csv_column(text: &str, name: &str) -> Vec<f64> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let i = header.iter().position(|h| *h == name).unwrap();
    lines
        .map(|l| l.split(',').nth(i).unwrap().parse().unwrap())
        .collect()
}

#[test]
fn a_delay_line_without_states_runs_through_the_language() {
    use crate::diagnostics::Report;
    use crate::pipeline::{LibraryOptions, SimulateOptions};
    let dir = std::env::temp_dir().join(format!("hydrosim-nostates-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("LineNoStates.mo");
    std::fs::write(&path, WATER_HAMMER).unwrap();
    let mut report = Report::new();
    let flat = report.flatten(path.to_str().unwrap(), None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let mut csv = Vec::new();
    let outcome = report.simulate(flat, &SimulateOptions::default(), &mut csv);
    let outcome = outcome.unwrap_or_else(|| panic!("{}", report.render()));
    std::fs::remove_dir_all(&dir).ok();
    assert!(outcome.failure.is_none(), "{:?}", outcome.failure);
    let text = String::from_utf8(csv).unwrap();
    let (t, p_b) = (csv_column(&text, "time"), csv_column(&text, "p_B"));
    assert_eq!(*t.last().unwrap(), 0.006);
    let p = |at: f64| {
        let i = t.iter().rposition(|&s| (s - at).abs() < 1e-9).unwrap();
        p_b[i]
    };
    let (p0, zq) = (50e5, 1e10 * 1e-4);
    assert!((p(0.0015) - p0).abs() < 1.0, "{}", p(0.0015));
    assert!((p(0.003) - (p0 + zq)).abs() < 1.0, "{}", p(0.003));
    assert!((p(0.0045) - (p0 - zq)).abs() < 1.0, "{}", p(0.0045));
}

/// An oscillator whose right-hand side panics from `t = 0.5` on: a panic inside the solver's
/// step (as a defect of diffsol would), for the guard.
struct PanicsAtHalf;

impl OdeModel for PanicsAtHalf {
    fn n_states(&self) -> usize {
        2
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, t: f64, x: &mut [f64]) {
        Oscillator.initial_state(t, x)
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        assert!(t < 0.5, "a defect inside the step at t = {t}");
        Oscillator.rhs(t, x, dx)
    }
    fn jvp(&self, t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
        Oscillator.jvp(t, x, v, jv)
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        Oscillator.jacobian_sparsity()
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
    fn outputs(&self, t: f64, x: &[f64], out: &mut [f64]) {
        Oscillator.outputs(t, x, out)
    }
}

#[test]
fn a_panic_inside_a_step_is_a_failure_with_the_time_and_the_rows_so_far() {
    for method in [Method::Bdf, Method::Esdirk34, Method::TrBdf2] {
        let mut sink = MemorySink::default();
        let opts = SolverOptions {
            method,
            ..SolverOptions::new(0.0, 1.0, 0.1)
        };
        let failure = integrate(PanicsAtHalf, &opts, &mut sink).unwrap_err();
        let SolveError::SolverPanicked { t, message } = &failure.error else {
            panic!("{method:?}: {failure}");
        };
        assert!(
            message.starts_with("a defect inside the step at t = "),
            "{message}"
        );
        assert!(
            message.contains("src/solve/tests.rs"),
            "the place: {message}"
        );
        assert!((0.2..0.5).contains(t), "{method:?}: reached {t}");
        // the rows up to the panic are kept: 0, 0.1, 0.2 and more, none past it
        let times: Vec<f64> = sink.rows.iter().map(|r| r.0).collect();
        assert!(
            times.len() >= 3 && times.iter().all(|t| *t < 0.5),
            "{method:?}: {times:?}"
        );
    }
}

/// The oscillator with a time event at every whole second and a max step of 0.05 s.
struct Ticked;

impl OdeModel for Ticked {
    fn n_states(&self) -> usize {
        2
    }
    fn n_roots(&self) -> usize {
        0
    }
    fn initial_state(&self, t: f64, x: &mut [f64]) {
        Oscillator.initial_state(t, x)
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        Oscillator.rhs(t, x, dx)
    }
    fn jvp(&self, t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
        Oscillator.jvp(t, x, v, jv)
    }
    fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
        Oscillator.jacobian_sparsity()
    }
    fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    fn next_time_event(&self, after: f64) -> Option<f64> {
        Some(after.floor() + 1.0)
    }
    fn event(&mut self, _t: f64, _x: &mut [f64], _c: EventCause) -> EventAction {
        EventAction::Continue
    }
    fn max_step(&self) -> Option<f64> {
        Some(0.05)
    }
    fn n_outputs(&self) -> usize {
        1
    }
    fn outputs(&self, t: f64, x: &[f64], out: &mut [f64]) {
        Oscillator.outputs(t, x, out)
    }
}

#[test]
fn stats_count_restarts_and_the_range_of_chosen_steps() {
    for method in [Method::Bdf, Method::Esdirk34, Method::TrBdf2] {
        let opts = SolverOptions {
            method,
            ..SolverOptions::new(0.0, 5.5, 0.5)
        };
        let stats = integrate(Ticked, &opts, &mut MemorySink::default()).unwrap();
        assert_eq!(stats.time_events, 5, "{method:?}");
        assert_eq!(stats.restarts, 5, "{method:?}");
        assert!(stats.h_min > 0.0 && stats.h_min <= stats.h_max, "{stats:?}");
        assert!(stats.h_max <= 0.05 * (1.0 + 1e-12), "{stats:?}");
        // the steps fit in the run: the shortest one cannot exceed the mean
        assert!(stats.h_min <= 5.5 / stats.steps as f64, "{stats:?}");
    }
    // without events and without a bound, the oscillator's steps grow well past 0.05 s
    let stats = integrate(
        Oscillator,
        &SolverOptions::new(0.0, 5.5, 0.5),
        &mut MemorySink::default(),
    );
    let stats = stats.unwrap();
    assert_eq!(stats.restarts, 0);
    assert!(stats.h_max > 0.05, "{stats:?}");
}
