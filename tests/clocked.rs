//! The synchronous language elements (spec 16): each construct alone in a small model of
//! tests/clocked/, its values at known instants checked with every integration method, and
//! the rules of chapter 16 refused with their codes.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;
use std::f64::consts::PI;

const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

struct Run {
    names: Vec<String>,
    rows: Vec<(f64, Vec<f64>)>,
    method: Method,
}

impl Run {
    fn col(&self, name: &str) -> usize {
        let i = self.names.iter().position(|n| n == name);
        i.unwrap_or_else(|| panic!("no column {name}: {:?}", self.names))
    }

    /// The values of `name` in the rows strictly between `a` and `b`.
    fn between(&self, a: f64, b: f64, name: &str) -> Vec<f64> {
        let c = self.col(name);
        let inside = |r: &&(f64, Vec<f64>)| r.0 > a + 1e-9 && r.0 < b - 1e-9;
        self.rows.iter().filter(inside).map(|r| r.1[c]).collect()
    }

    /// `name` equals `want(k)` everywhere between the instants `t(k)` and `t(k + 1)`.
    fn piecewise(
        &self,
        name: &str,
        ks: usize,
        t: impl Fn(usize) -> f64,
        want: impl Fn(usize) -> f64,
    ) {
        for k in 0..ks {
            let (a, b) = (t(k), t(k + 1));
            let got = self.between(a, b, name);
            assert!(!got.is_empty(), "{name}: no rows in ({a}, {b})");
            for g in got {
                assert!(
                    (g - want(k)).abs() <= 1e-12 * want(k).abs().max(1.0),
                    "{name} in ({a}, {b}) with {:?}: {g}, expected {}",
                    self.method,
                    want(k)
                );
            }
        }
    }
}

fn run(case: &str, method: Method) -> Run {
    let mut report = Report::new();
    let path = format!("tests/clocked/{case}.mo");
    let flat = report.flatten(&path, None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let stop = flat.experiment.stop_time.unwrap_or(1.0);
    let opts = SimulateOptions {
        method,
        ..SimulateOptions::default()
    };
    let mut csv = Vec::new();
    let outcome = report.simulate(flat, &opts, &mut csv);
    let outcome = outcome.unwrap_or_else(|| panic!("{}", report.render()));
    assert!(outcome.failure.is_none(), "{case}: {}", report.render());
    assert_eq!(outcome.stats.end_time, stop, "{case}: ended early");
    let text = String::from_utf8(csv).expect("utf-8");
    let mut lines = text.lines();
    let header = lines.next().expect("header");
    let names = header.split(',').skip(1).map(str::to_string).collect();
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
    }
}

fn each_method(case: &str, check: impl Fn(&Run)) {
    for method in METHODS {
        check(&run(case, method));
    }
}

/// The rendered errors of flattening `case`, which must fail.
fn errors(case: &str) -> String {
    let mut report = Report::new();
    let path = format!("tests/clocked/{case}.mo");
    let flat = report.flatten(&path, None, &LibraryOptions::default());
    assert!(flat.is_none(), "{case} was accepted");
    report.render()
}

#[test]
fn a_counter_on_a_periodic_clock_counts_its_ticks() {
    each_method("Counter", |r| {
        // The k-th tick is at 0.1*k (the first at the start): x = k + 1 from there.
        r.piecewise("x", 5, |k| 0.1 * k as f64, |k| (k + 1) as f64);
        // Clock(1, 10) ticks at the same instants; interval() is its 0.1 s.
        r.piecewise("r", 5, |k| 0.1 * k as f64, |k| 0.5 + 0.1 * (k + 1) as f64);
    });
}

#[test]
fn a_sampled_sine_is_held_between_ticks() {
    each_method("SampleHold", |r| {
        let sine = |k: usize| (2.0 * PI * 0.1 * k as f64).sin();
        r.piecewise("y", 5, |k| 0.1 * k as f64, sine);
        r.piecewise("z", 5, |k| 0.1 * k as f64, sine);
        // s integrates the held staircase: at 0.55 the sum of 0.1*sin over ticks 0..4 plus
        // 0.05 of the fifth.
        let want: f64 = (0..5).map(|k| 0.1 * sine(k)).sum::<f64>() + 0.05 * sine(5);
        let s = r.col("s");
        let last = r.rows.last().expect("rows").1[s];
        assert!(
            (last - want).abs() < 1e-6,
            "s(0.55) = {last}, expected {want}"
        );
    });
}

#[test]
fn sub_clocks_tick_at_their_instants_with_the_latest_values() {
    each_method("SubClocks", |r| {
        let a = |t: f64| (t / 0.1 + 1e-9).floor() + 1.0;
        // subSample(a, 3): ticks at 0, 0.3, 0.6 with a of that same tick.
        r.piecewise("b", 2, |k| 0.3 * k as f64, |k| a(0.3 * k as f64));
        // superSample(a, 2): every 0.05 with a's latest value.
        r.piecewise("c", 12, |k| 0.05 * k as f64, |k| a(0.05 * k as f64));
        // superSample(Clock(0.1), 4) ticks every 0.025.
        r.piecewise("n", 24, |k| 0.025 * k as f64, |k| (k + 1) as f64);
        // shiftSample(Clock(0.1), 1, 4) ticks at 0.025 + 0.1k; firstTick only at the first.
        let shifted = |k: usize| 0.025 + 0.1 * k as f64;
        r.piecewise("m", 5, shifted, |k| (k + 1) as f64);
        r.piecewise("first", 5, shifted, |k| if k == 0 { 1.0 } else { 0.0 });
        // shiftSample(a, 1, 2): at 0.05 + 0.1k, a's latest value (that of 0.1k).
        r.piecewise("s", 5, |k| 0.05 + 0.1 * k as f64, |k| a(0.1 * k as f64));
        // backSample(s, 1, 2): at 0.1k, s's latest value; its start before s's first tick.
        r.piecewise("back", 1, |k| 0.1 * k as f64, |_| -1.0);
        r.piecewise("back", 5, |k| 0.1 * (k + 1) as f64, |k| a(0.1 * k as f64));
    });
}

#[test]
fn two_clocks_on_one_partition_are_refused() {
    let text = errors("TwoClocks");
    assert!(text.contains("E0429"), "{text}");
    assert!(
        text.contains("interval 0.1") && text.contains("interval 0.2"),
        "{text}"
    );
}

#[test]
fn a_clocked_variable_in_a_continuous_equation_is_refused() {
    let text = errors("NoHold");
    assert!(text.contains("E0432"), "{text}");
    assert!(!text.contains("E0405"), "{text}");
}

#[test]
fn previous_of_a_variable_no_clock_reaches_is_refused() {
    let text = errors("NoClock");
    assert!(text.contains("E0433") && text.contains("`x`"), "{text}");
}

#[test]
fn event_and_solver_clocks_are_named_as_not_supported() {
    let text = errors("EventClock");
    assert!(
        text.contains("E0405") && text.contains("event clocks"),
        "{text}"
    );
    let text = errors("SolverClock");
    assert!(
        text.contains("E0405") && text.contains("solverMethod"),
        "{text}"
    );
    assert!(!text.contains("E0432") && !text.contains("E0433"), "{text}");
}
