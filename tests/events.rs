//! The event semantics matrix: every case is a small model in tests/events/ with its exact
//! expected values and instants (derived here, from the model's equations), run with every
//! integration method. A case fails when its construct breaks: each asserts the values the
//! construct produces, not only that the run ended.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;
use std::f64::consts::PI;

const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

/// One run's result table.
struct Run {
    names: Vec<String>,
    rows: Vec<(f64, Vec<f64>)>,
    method: Method,
    /// Accepted steps of the integrator.
    steps: usize,
}

impl Run {
    fn col(&self, name: &str) -> usize {
        let i = self.names.iter().position(|n| n == name);
        i.unwrap_or_else(|| panic!("no column {name}: {:?}", self.names))
    }

    /// The values of `name` in every row at time `t` (within 1e-12): one at a grid point,
    /// two (left and right limit) at an event.
    fn at(&self, t: f64, name: &str) -> Vec<f64> {
        let c = self.col(name);
        let near = |r: &&(f64, Vec<f64>)| (r.0 - t).abs() <= 1e-12 * t.abs().max(1.0);
        self.rows.iter().filter(near).map(|r| r.1[c]).collect()
    }

    fn last(&self, name: &str) -> f64 {
        self.rows.last().expect("rows").1[self.col(name)]
    }

    /// The instants at which `name` changes value (from one row to the next).
    fn changes(&self, name: &str) -> Vec<f64> {
        let c = self.col(name);
        let w = self.rows.windows(2);
        w.filter(|w| w[0].1[c] != w[1].1[c])
            .map(|w| w[1].0)
            .collect()
    }

    /// (time, value) of every row.
    fn series(&self, name: &str) -> Vec<(f64, f64)> {
        let c = self.col(name);
        self.rows.iter().map(|r| (r.0, r.1[c])).collect()
    }
}

fn path(case: &str) -> String {
    format!("tests/events/{case}.mo")
}

/// Simulates `case` with `method` (and `--set` values); the run must reach its stop time
/// without a failure and without being terminated.
fn run_with(case: &str, method: Method, sets: &[(&str, f64)]) -> Run {
    let mut report = Report::new();
    let flat = report.flatten(&path(case), None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let stop = flat.experiment.stop_time.unwrap_or(1.0);
    let opts = SimulateOptions {
        method,
        sets: sets.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        ..SimulateOptions::default()
    };
    let mut csv = Vec::new();
    let outcome = report.simulate(flat, &opts, &mut csv);
    let outcome = outcome.unwrap_or_else(|| panic!("{}", report.render()));
    let label = format!("{case} with {method:?}");
    assert!(outcome.failure.is_none(), "{label}: {}", report.render());
    assert!(outcome.stats.terminated.is_none(), "{label}: terminated");
    assert_eq!(outcome.stats.end_time, stop, "{label}: ended early");
    let text = String::from_utf8(csv).expect("utf-8");
    let mut lines = text.lines();
    let header = lines.next().expect("header");
    let names: Vec<String> = header.split(',').skip(1).map(str::to_string).collect();
    let rows = lines
        .map(|l| {
            let mut v = l.split(',').map(|x| x.parse::<f64>().expect("number"));
            (v.next().expect("time"), v.collect())
        })
        .collect();
    Run {
        names,
        rows,
        method,
        steps: outcome.stats.steps,
    }
}

/// Runs `check` on the results of `case` with every method.
fn each_method(case: &str, check: impl Fn(&Run)) {
    for method in METHODS {
        check(&run_with(case, method, &[]));
    }
}

fn assert_instants(got: &[f64], want: &[f64], tol: f64, what: &str, r: &Run) {
    assert_eq!(
        got.len(),
        want.len(),
        "{what} ({:?}): {got:?} vs {want:?}",
        r.method
    );
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g - w).abs() <= tol,
            "{what} ({:?}): at {g}, expected {w}",
            r.method
        );
    }
}

#[test]
fn sample_with_an_offset_fires_at_every_instant() {
    each_method("SampleCounter", |r| {
        for k in 1..=5 {
            let t = 0.005 + (k - 1) as f64 * 0.01;
            let n = r.at(t, "n");
            assert_eq!(
                n,
                vec![(k - 1) as f64, k as f64],
                "n at {t} ({:?})",
                r.method
            );
        }
        assert_eq!(r.last("n"), 5.0);
    });
}

#[test]
fn sample_times_computed_by_the_initialization_fire_at_their_instants() {
    each_method("SampleFromInitialization", |r| {
        let want: Vec<f64> = (0..7).map(|k| 0.35 + k as f64 * 0.1).collect();
        assert_instants(&r.changes("n"), &want, 1e-9, "n", r);
        assert_eq!(r.last("n"), 7.0, "n at the end ({:?})", r.method);
        assert_eq!(
            r.last("m"),
            3.0,
            "m at the end: 0, 0.4, 0.8 ({:?})",
            r.method
        );
        assert_eq!(r.at(0.4, "m"), vec![1.0, 2.0], "m at 0.4 ({:?})", r.method);
    });
}

#[test]
fn sample_assigns_time_without_any_relation_on_time() {
    each_method("SampleTime", |r| {
        for k in 1..=5 {
            let t = k as f64 * 0.01;
            let tons = r.at(t, "tOn");
            assert_eq!(tons.len(), 2, "rows at {t} ({:?})", r.method);
            assert!((tons[1] - t).abs() < 1e-15, "tOn after {t}: {tons:?}");
        }
        // der(x) = 0.001 + tOn with tOn = 0.01*k on [0.01k, 0.01(k+1)): 0.1 + 0.001*0.05 +
        // 0.01*0.01*(0 + 1 + 2 + 3 + 4)
        let x_end = 0.1 + 0.001 * 0.05 + 0.0001 * 10.0;
        let x = r.at(0.05, "x");
        assert!(
            (x[0] - x_end).abs() < 1e-12,
            "x(0.05) = {x:?}, exact {x_end}"
        );
    });
}

#[test]
fn pre_in_a_sample_clause_that_fires_at_the_start_counts_once_per_instant() {
    each_method("PreAtStart", |r| {
        assert_eq!(r.rows[0].1[r.col("c")], 1.0, "c at the start");
        for k in 1..=5 {
            let t = k as f64 * 0.01;
            let c = r.at(t, "c");
            assert_eq!(
                c,
                vec![k as f64, k as f64 + 1.0],
                "c at {t} ({:?})",
                r.method
            );
        }
        assert_eq!(r.last("c"), 6.0);
    });
}

#[test]
fn two_samples_with_different_periods_count_independently() {
    let a_at = |t: f64| (t / 0.01 + 1e-9).floor() + 1.0;
    let b_at = |t: f64| {
        if t < 0.002 - 1e-12 {
            0.0
        } else {
            ((t - 0.002) / 0.015 + 1e-9).floor() + 1.0
        }
    };
    // x = integral of a - b: exact sum over the pieces between the instants of both samples
    let mut cuts: Vec<f64> = (0..=10).map(|k| k as f64 * 0.01).collect();
    cuts.extend((0..7).map(|k| 0.002 + k as f64 * 0.015));
    cuts.sort_by(f64::total_cmp);
    let x_end: f64 = cuts
        .windows(2)
        .map(|w| (a_at(w[0]) - b_at(w[0])) * (w[1] - w[0]))
        .sum();
    each_method("TwoSamples", |r| {
        let b_instants: Vec<f64> = (0..7).map(|k| 0.002 + k as f64 * 0.015).collect();
        assert_instants(&r.changes("b"), &b_instants, 1e-12, "b increments", r);
        let a_instants: Vec<f64> = (1..=10).map(|k| k as f64 * 0.01).collect();
        assert_instants(&r.changes("a"), &a_instants, 1e-12, "a increments", r);
        assert_eq!((r.last("a"), r.last("b")), (11.0, 7.0));
        let x = r.last("x");
        assert!((x - x_end).abs() < 1e-10, "x(0.1) = {x}, exact {x_end}");
    });
}

#[test]
fn elsewhen_gives_priority_to_the_first_branch_and_vector_conditions_fire_on_any() {
    each_method("ElsewhenPriority", |r| {
        assert_eq!(r.last("first"), 11.0, "0, 0.01, ..., 0.1 ({:?})", r.method);
        assert_eq!(
            r.last("second"),
            0.0,
            "every instant of sample(0, 0.02) is taken"
        );
        let third: Vec<f64> = (0..5).map(|k| 0.005 + k as f64 * 0.02).collect();
        assert_instants(&r.changes("third"), &third, 1e-12, "third branch", r);
        // time >= 0.033 (a time event), then x >= 0.071 with x = t (a state event)
        assert_instants(
            &r.changes("any"),
            &[0.033, 0.071],
            1e-9,
            "vector condition",
            r,
        );
        assert_eq!(r.last("any"), 2.0);
    });
}

#[test]
fn edge_change_and_pre_of_a_boolean_follow_its_relation() {
    // x = sin(2 pi t)/(2 pi) > 0.1 from t1 to 1/2 - t1, each period
    let t1 = (0.2 * PI).asin() / (2.0 * PI);
    let flips = [t1, 0.5 - t1, 1.0 + t1, 1.5 - t1];
    // The instants carry the global error of x (Tolerance = 1e-8 is local): measured up to
    // 5e-7 s with BDF and 1.1e-6 s with TR-BDF2 after two periods.
    let tol = 2e-6;
    each_method("EdgeChange", |r| {
        assert_instants(&r.changes("high"), &flips, tol, "high", r);
        assert_instants(&r.changes("rises"), &[flips[0], flips[2]], tol, "edge", r);
        assert_instants(&r.changes("changes"), &flips, tol, "change", r);
        assert!((r.last("tRise") - flips[2]).abs() < tol, "tRise");
        // pre(high) at the last change (a fall) was true
        assert_eq!(r.last("wasHigh"), 1.0);
    });
}

#[test]
fn initial_acts_at_the_start_and_terminal_at_the_end() {
    each_method("InitialTerminal", |r| {
        assert_eq!(r.rows[0].1[r.col("x0")], 4.0, "x0 = 2*x at the start");
        let x_end = 2.0 * (-1.0f64).exp();
        let at_stop = r.at(1.0, "xEnd");
        assert_eq!(
            at_stop.len(),
            2,
            "terminal adds a row at stop ({:?})",
            r.method
        );
        assert_eq!(at_stop[0], 0.0, "xEnd before terminal()");
        assert!(
            (at_stop[1] - x_end).abs() < 1e-6,
            "xEnd = {at_stop:?}, exact {x_end}"
        );
        assert_eq!(r.changes("xEnd").len(), 1, "terminal() acts once");
    });
}

#[test]
fn relations_on_time_switch_at_their_exact_instants() {
    each_method("TimeRelations", |r| {
        let mut flips: Vec<f64> = Vec::new();
        for k in 0..5 {
            if k > 0 {
                flips.push(k as f64 * 0.1);
            }
            flips.push(k as f64 * 0.1 + 0.03);
        }
        flips.push(0.5);
        assert_instants(&r.changes("on"), &flips, 1e-12, "on = time - tOn < 0.03", r);
        // z = max(0, t - 0.25), w = 5 * 0.03 at t = 0.5
        assert!(
            (r.last("z") - 0.25).abs() < 1e-10,
            "z(0.5) = {}",
            r.last("z")
        );
        let w = r.at(0.5, "w")[0];
        assert!((w - 0.15).abs() < 1e-10, "w(0.5) = {w}");
    });
}

#[test]
fn state_events_inside_nested_if_expressions_are_located() {
    each_method("NestedIf", |r| {
        assert_instants(&r.changes("y"), &[0.5, 0.7], 1e-9, "y", r);
        // z(1) = 1*(0.7 - 0.5) + 2*(1 - 0.7)
        assert!((r.last("z") - 0.8).abs() < 1e-8, "z(1) = {}", r.last("z"));
    });
}

#[test]
fn reinit_after_a_state_event_and_an_integer_counter_in_a_derivative() {
    each_method("Sawtooth", |r| {
        assert_instants(&r.changes("n"), &[1.0, 2.0, 3.0], 1e-7, "n", r);
        for k in 1..=3 {
            let x = r.at(r.changes("n")[k - 1], "x");
            assert!((x[1] - 1.0).abs() < 1e-12, "x after reinit: {x:?}");
        }
        // z = integral of n: 0 + 1 + 2 + 3*0.5
        assert!((r.last("z") - 4.5).abs() < 1e-6, "z(3.5) = {}", r.last("z"));
        assert!((r.last("x") - 0.5).abs() < 1e-6, "x(3.5) = {}", r.last("x"));
    });
}

/// The stick-slip case's exact solution: breakaway where 600 sin(2 pi t) = 400, then
/// v' = 30 sin(2 pi t) - 5 until v returns to 0.
struct Slip {
    t_break: f64,
}

impl Slip {
    fn v(&self, t: f64) -> f64 {
        let w = 2.0 * PI;
        30.0 / w * ((w * self.t_break).cos() - (w * t).cos()) - 5.0 * (t - self.t_break)
    }

    fn x(&self, t: f64) -> f64 {
        let (w, tb) = (2.0 * PI, self.t_break);
        let s = t - tb;
        30.0 / w * ((w * tb).cos() * s - ((w * t).sin() - (w * tb).sin()) / w) - 2.5 * s * s
    }

    /// The first time after the breakaway where v = 0 (v rises, then falls through 0).
    fn t_stick(&self) -> f64 {
        let (mut lo, mut hi) = (self.t_break + 0.25, self.t_break + 0.9);
        assert!(self.v(lo) > 0.0 && self.v(hi) < 0.0);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if self.v(mid) > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        lo
    }
}

#[test]
fn stick_slip_with_pre_in_the_elsewhen_breaks_away_and_sticks_again() {
    let slip = Slip {
        t_break: (2.0f64 / 3.0).asin() / (2.0 * PI),
    };
    let ts = slip.t_stick();
    let flips = [slip.t_break, ts, 1.0 + slip.t_break, 1.0 + ts];
    let x_slip = slip.x(ts);
    each_method("StickSlip", |r| {
        assert_instants(&r.changes("stuck"), &flips, 1e-5, "stuck", r);
        // stuck between the slips: x holds the slip distance, v is 0
        let x1 = r.at(1.0, "x")[0];
        assert!(
            (x1 - x_slip).abs() < 1e-5 * x_slip,
            "x(1) = {x1}, exact {x_slip}"
        );
        assert_eq!(r.at(1.0, "v"), vec![0.0]);
        let x2 = r.last("x");
        assert!((x2 - 2.0 * x_slip).abs() < 1e-5 * x_slip, "x(2) = {x2}");
    });
}

#[test]
fn pre_guards_in_when_and_elsewhen_make_a_relay_with_hysteresis() {
    each_method("PreGuards", |r| {
        assert_instants(&r.changes("on"), &[0.3, 0.5, 0.7, 0.9, 1.1], 1e-7, "on", r);
        assert!((r.last("x") - 0.2).abs() < 1e-7, "x(1.2) = {}", r.last("x"));
    });
}

#[test]
fn a_delay_line_at_rest_starts_at_rest() {
    each_method("DelayAtRest", |r| {
        for name in ["p0", "pA", "pL"] {
            for (t, p) in r.series(name) {
                assert!(
                    (p - 60e5).abs() < 1e-3,
                    "{name}({t}) = {p} ({:?})",
                    r.method
                );
            }
        }
        for name in ["q0", "qL"] {
            for (t, q) in r.series(name) {
                assert!(q.abs() < 1e-15, "{name}({t}) = {q} ({:?})", r.method);
            }
        }
    });
}

/// pm of the series check valve and orifice: equal laws in series halve the drop.
fn loop_pm(pin: f64) -> f64 {
    if pin > 10e5 { 0.5 * (pin + 10e5) } else { 10e5 }
}

fn assert_loop(r: &Run, pm_of: impl Fn(f64) -> f64, what: &str) {
    let (pin, pm) = (r.series("pin"), r.series("pm"));
    assert!(r.rows.len() > 2000, "{what}: {} rows", r.rows.len());
    for ((t, pin), (_, pm)) in pin.iter().zip(&pm) {
        let exact = pm_of(*pin);
        assert!(
            (pm - exact).abs() < 0.01,
            "{what} ({:?}) at {t}: pm = {pm}, exact {exact}",
            r.method
        );
    }
}

#[test]
fn a_check_valve_in_series_with_an_orifice_follows_its_algebraic_solution() {
    // phase 0 starts at the switching point, 0.25 inside the open and 0.75 inside the
    // closed region
    for phase in [0.0, 0.25, 0.75] {
        for method in METHODS {
            let r = run_with("LoopCV", method, &[("phase", phase)]);
            assert_loop(&r, loop_pm, &format!("LoopCV phase {phase}"));
            assert!(r.changes("q").len() > 100, "q follows pin");
        }
    }
}

#[test]
fn two_check_valves_and_an_orifice_without_a_volume_switch_between_branches() {
    // forward: pin -> pm -> tank; backward (pin < 10 bar): tank -> pm -> pin; equal laws
    // halve the drop either way
    for phase in [0.25, 0.75] {
        for method in METHODS {
            let r = run_with("LoopCV3", method, &[("phase", phase)]);
            assert_loop(
                &r,
                |pin| 0.5 * (pin + 10e5),
                &format!("LoopCV3 phase {phase}"),
            );
            let back = r.series("qBack");
            assert!(back.iter().any(|(_, q)| *q > 1e-5), "the back valve opens");
        }
    }
}

#[test]
fn a_pwm_valve_in_series_with_an_orifice_jumps_at_each_edge() {
    let (ps, pt) = (100e5, 2e5);
    each_method("PwmSeries", |r| {
        for k in 0..10 {
            let on = k as f64 * 0.01;
            let off = on + 0.003;
            let at_on = r.at(on, "pm");
            let at_off = r.at(off, "pm");
            let open = 0.5 * (ps + pt);
            assert!(
                (at_on.last().unwrap() - open).abs() < 1e-3,
                "pm after {on}: {at_on:?}"
            );
            assert_eq!(at_off.len(), 2, "an event at {off}");
            assert!((at_off[0] - open).abs() < 1e-3 && (at_off[1] - pt).abs() < 1e-3);
        }
    });
}

/// Runs `case` expecting a run failure with `code` at time `t`.
fn assert_fails(case: &str, code: &str, t: f64) {
    for method in METHODS {
        let mut report = Report::new();
        let flat = report.flatten(&path(case), None, &LibraryOptions::default());
        let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
        let opts = SimulateOptions {
            method,
            ..SimulateOptions::default()
        };
        let outcome = report.simulate(flat, &opts, &mut Vec::new()).expect("runs");
        let failure = outcome.failure.expect("the run must fail");
        assert_eq!(failure.code(), code, "{case}: {failure:?}");
        assert!(
            (failure.t - t).abs() < 1e-9,
            "{case}: failed at {}",
            failure.t
        );
        assert!(outcome.stats.end_time < 1.0, "{case}: the run stops");
    }
}

#[test]
fn an_event_that_never_settles_is_an_error_naming_the_variable() {
    assert_fails("NotSettling", "E0538", 0.5);
    let mut report = Report::new();
    let flat = report.flatten(&path("NotSettling"), None, &LibraryOptions::default());
    let outcome = report.simulate(flat.unwrap(), &SimulateOptions::default(), &mut Vec::new());
    let failure = outcome.unwrap().failure.unwrap();
    let message = hydrosim::diagnostics::run_failure_text(&failure).message;
    assert!(message.contains("`b`"), "{message}");
}

#[test]
fn a_loop_whose_relations_cycle_is_an_error() {
    assert_fails("NoLoopSolution", "E0540", 0.0);
}

/// The plain HBC rig of the events issue (../shared/repro/HBCSine.mo: signed 100 Hz PWM on
/// two switching valves with stroke ramps, the 0.5 cm^3 node with check valves, the line by
/// delay(), the accumulator of eq. (1), stick-slip by when/elsewhen/reinit, a P-controller on
/// a 0.33 Hz sine) over its 3 s, with every method: each must stay physical and track, and
/// the three must agree with each other (the bound: p_A within 1 bar, x within 1 mm
/// at every output point after 0.1 s). It diverged 1.5 ms after the first valve opening
/// (p0 = -5.9e9 Pa, the piston at 936 km, exit 0) before the event fixes; ESDIRK34 drifted
/// 3.3 bar from BDF while the delay history was interpolated without the inputs' slopes.
/// Tens of seconds per method.
#[test]
fn the_plain_hbc_rig_tracks_its_sine_stays_physical_and_agrees_across_methods() {
    let runs: Vec<Run> = METHODS
        .iter()
        .map(|m| run_with("HBCSine", *m, &[]))
        .collect();
    for r in &runs {
        plain_hbc_rig_is_physical_and_tracks(r);
    }
    // the first row within 1e-9 s of a grid point (an event there moves its row)
    let first = |r: &Run, t: f64, name: &str| {
        let c = r.col(name);
        r.rows
            .iter()
            .find(|row| (row.0 - t).abs() < 1e-9)
            .map(|row| row.1[c])
    };
    for r in &runs[1..] {
        let (mut dp, mut dx) = (0.0_f64, 0.0_f64);
        for k in 100..=3000 {
            let t = k as f64 * 1e-3;
            for (name, worst) in [("pA", &mut dp), ("x", &mut dx)] {
                let (a, b) = (first(&runs[0], t, name), first(r, t, name));
                let (a, b) = (a.expect("a BDF row"), b.expect("a row"));
                *worst = worst.max((a - b).abs());
            }
        }
        // measured: ESDIRK34 0.16 bar, 0.07 mm; TR-BDF2 0.10 bar, 0.05 mm (BDF at 1e-6
        // against BDF at 1e-8: 0.023 bar, 0.010 mm)
        assert!(
            dp < 1e5,
            "{:?} against BDF: p_A differs by {} bar",
            r.method,
            dp / 1e5
        );
        assert!(
            dx < 1e-3,
            "{:?} against BDF: x differs by {} mm",
            r.method,
            dx * 1e3
        );
    }
}

fn plain_hbc_rig_is_physical_and_tracks(r: &Run) {
    let p_s = 100e5;
    for name in ["p0", "pA", "pL"] {
        for (t, p) in r.series(name) {
            assert!(
                (0.0..=2.0 * p_s).contains(&p),
                "{name}({t}) = {p} Pa ({:?})",
                r.method
            );
        }
    }
    for (t, x) in r.series("x") {
        assert!((x - 0.1).abs() < 0.1, "x({t}) = {x} m ({:?})", r.method);
    }
    // the PWM samples every 10 ms: 300 periods, 301 instants with the start and the stop
    let periods = r.changes("tOn").len();
    assert_eq!(periods, 300, "samples after the start ({:?})", r.method);
    // it tracks: the position follows 0.1 + 0.05 sin(2 pi 0.33 t) within 2 cm after 0.5 s
    // (a P-controller with stick-slip: measured 13.3 mm with BDF at Tolerance 1e-6)
    let worst = r
        .series("x")
        .iter()
        .zip(r.series("xref"))
        .filter(|((t, _), _)| *t > 0.5)
        .map(|((_, x), (_, xref))| (x - xref).abs())
        .fold(0.0, f64::max);
    assert!(worst < 0.02, "tracking error {worst} m ({:?})", r.method);
}

/// A delay line's history is interpolated to the integrators' own order (cubic Hermite
/// with the inputs' exact slopes): the line gives back the oscillator state `a` of one delay
/// time earlier, as the same run reported it then, and `sin(w (t - T))` for a sine of time
/// (its slope comes through the time tangent). With the monotone (PCHIP) interpolation of
/// the records alone, the error was 1.4e-4 (BDF), 5.1e-5 (ESDIRK34), 2.7e-6 (TR-BDF2) at
/// Tolerance 1e-8; measured now: at most 3.7e-9.
#[test]
fn a_delay_line_gives_back_its_input_one_delay_time_later() {
    each_method("DelayedSine", |r| {
        let (w, delay) = (2.0 * PI, 0.3);
        let (mut state, mut sine) = (0.0_f64, 0.0_f64);
        for k in 30..=300 {
            let t = k as f64 * 0.01;
            let y = r.at(t, "y")[0];
            let earlier = r.at(t - delay, "a")[0];
            state = state.max((y - earlier).abs());
            sine = sine.max((r.at(t, "ys")[0] - (w * (t - delay)).sin()).abs());
        }
        assert!(state < 1e-7, "{:?}: y - a(t - T) up to {state}", r.method);
        assert!(sine < 1e-7, "{:?}: ys - sin up to {sine}", r.method);
    });
}

#[test]
fn a_relation_on_time_minus_a_sampled_time_switches_with_the_sample_at_one_instant() {
    each_method("SampleAndRelation", |r| {
        // the window ends exactly where the next sample restarts it: `on` never drops
        assert!(
            r.changes("on").is_empty(),
            "on: {:?} ({:?})",
            r.changes("on"),
            r.method
        );
        let w = r.last("w");
        assert!((w - 0.5).abs() < 1e-10, "w(0.5) = {w}");
    });
}

#[test]
fn the_equations_of_a_when_branch_hold_together_in_any_order() {
    each_method("WhenEquations", |r| {
        for k in 0..=3 {
            let t = k as f64 * 0.1;
            let u = 1.0 + t;
            let (a, b, c) = (r.at(t, "a"), r.at(t, "b"), r.at(t, "c"));
            let (a, b, c) = (*a.last().unwrap(), *b.last().unwrap(), *c.last().unwrap());
            assert!(
                (a - u).abs() < 1e-12 && (b - 2.0 * u).abs() < 1e-12,
                "{t}: {a} {b}"
            );
            assert!(
                (c - 3.0 * u).abs() < 1e-12,
                "c at {t}: {c} ({:?})",
                r.method
            );
        }
    });
}

#[test]
fn a_jump_through_a_delay_arrives_exactly_one_delay_time_later() {
    each_method("DelayJump", |r| {
        let arrival = r.changes("y");
        assert_instants(&arrival, &[0.15], 1e-12, "y", r);
        // x = max(0, t - 0.15): nothing of the jump is integrated before it arrives
        let x = r.at(arrival[0], "x");
        assert!(
            x.iter().all(|x| x.abs() < 1e-12),
            "x at the arrival: {x:?} ({:?})",
            r.method
        );
        let x_end = r.last("x");
        assert!((x_end - 0.15).abs() < 1e-9, "x(0.3) = {x_end}");
    });
}

#[test]
fn a_delay_of_a_signal_that_changes_only_at_events_does_not_bound_the_steps() {
    each_method("DelayOfEvents", |r| {
        // k jumps at 0.1 j (j = 1..10); y = k(t - 1e-4) at 0.1 j + 1e-4 (the last after stop)
        let arrivals: Vec<f64> = (1..=9).map(|j| 0.1 * j as f64 + 1e-4).collect();
        assert_instants(&r.changes("y"), &arrivals, 1e-12, "y", r);
        for (j, t) in arrivals.iter().enumerate() {
            assert_eq!(r.at(*t, "y"), vec![j as f64, (j + 1) as f64], "y at {t}");
        }
        // high = k >= 3 goes true at 0.3 and comes out of its delay at 0.3001
        assert_instants(&r.changes("b"), &[0.3 + 1e-4], 1e-12, "b", r);
        // x(1) = sum over j of (1 - (0.1 j + 1e-4)) = 4.5 - 9e-4
        let x = r.last("x");
        assert!((x - 4.4991).abs() < 1e-9, "x(1) = {x} ({:?})", r.method);
        // The steps run from event to event: bounded by the 0.1 ms delay they would be 10,000.
        assert!(r.steps < 1000, "{} steps ({:?})", r.steps, r.method);
    });
}

#[test]
fn a_delay_of_a_continuous_signal_bounds_the_steps_by_its_delay_time() {
    each_method("DelayOfSine", |r| {
        // x(1) = integral from 0.01 to 1 of sin(10 (t - 0.01)) = (1 - cos(9.9)) / 10
        let x = r.last("x");
        let exact = (1.0 - 9.9f64.cos()) / 10.0;
        assert!(
            (x - exact).abs() < 1e-4,
            "x(1) = {x}, exact {exact} ({:?})",
            r.method
        );
        assert!(r.steps >= 99, "{} steps ({:?})", r.steps, r.method);
    });
}

#[test]
fn sample_instants_are_exact_when_a_delay_bounds_the_steps() {
    each_method("SampleUnderMaxStep", |r| {
        // Steps of at most 1 ms: summed, they put 2 s at 1.99999999999989; the sample
        // fires at 2 s itself, and `ti = time` stores it bit for bit.
        for k in 1..=5 {
            let t = k as f64;
            assert_eq!(r.at(t, "n"), vec![k as f64, (k + 1) as f64], "n at {t}");
            let ti = r.at(t + 0.5, "ti");
            assert!(
                ti.iter().all(|v| *v == t),
                "ti at {}: {ti:?} ({:?})",
                t + 0.5,
                r.method
            );
        }
    });
}
