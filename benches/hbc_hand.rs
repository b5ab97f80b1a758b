//! The compiled HBC model against the same model written by hand:
//! `cargo bench --bench hbc_hand` (`STOP=seconds`, default 0.5; `METHOD=bdf|esdirk34|
//! tr-bdf2`; `RUNS=n`, best of, default 1).
//!
//! Both run `HBC030.Experiments.SineTracking` (its tolerance and output interval) on the
//! same driver (`hydrosim::solve::integrate`), solver, method and tolerances: the shipped
//! model as compiled by hydrosim (`SimModel`), and `hbc_hand/model.rs`, the same equations
//! written directly in Rust with an exact Jacobian by dual numbers. Prints for each the
//! steps and evaluations, the integration wall time and the wall time per right-hand side,
//! and the CPU time of the thread (`CLOCK_THREAD_CPUTIME_ID`: on a shared machine the wall
//! time also counts the other processes' turns), the ratios hydrosim / hand-written in both,
//! the cost of one right-hand side alone (at the final state, CPU time), and the largest differences of p_A and x between the two runs on the output grid
//! (the models are the same equations; their runs differ by what the tolerance allows).
//! Up to 0.5 s the bench fails if they disagree by more than 1 bar or 0.2 mm, or their step
//! counts by more than 10 %: then the hand-written model is no longer the shipped one.
//! Over the whole 6 s the two runs drift apart (measured: 11 bar, 5.4 mm; the steps still
//! within 3 %): the stick-slip load amplifies differences at the tolerance's level.
//!
//! `HAND_ONLY=1` runs the hand-written model alone (for quick experiments with the
//! driver); `HAND_C2=1` gives it C2 check-valve openings (a diagnostic of what the C1
//! regularisations cost in steps, not the shipped model; the agreement checks are skipped).

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::hint::black_box;
use std::rc::Rc;
use std::time::{Duration, Instant};

#[path = "hbc_hand/dual.rs"]
mod dual;
#[path = "hbc_hand/model.rs"]
mod model;

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{self, LibraryOptions, SimulateOptions};
use hydrosim::runtime::SimModel;
use hydrosim::solve::{self, Method, OdeModel, ResultSink, SolverOptions, Stats};
use model::HandHbc;

/// Keeps two columns of every row: (p_A, x) by time (the first row at an instant).
struct Pick {
    columns: [usize; 2],
    rows: BTreeMap<i64, [f64; 2]>,
}

impl ResultSink for Pick {
    fn row(&mut self, t: f64, v: &[f64]) -> std::io::Result<()> {
        let key = (t * 1e9).round() as i64;
        let [a, b] = self.columns;
        self.rows.entry(key).or_insert([v[a], v[b]]);
        Ok(())
    }
}

fn env<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn method() -> Method {
    match std::env::var("METHOD").as_deref() {
        Ok("esdirk34") => Method::Esdirk34,
        Ok("tr-bdf2") => Method::TrBdf2,
        _ => Method::Bdf,
    }
}

/// The CPU time this thread has run (`CLOCK_THREAD_CPUTIME_ID`).
fn thread_cpu() -> Duration {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec for the call to write.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    assert_eq!(rc, 0, "clock_gettime");
    Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
}

/// Wall and CPU time of one run.
#[derive(Clone, Copy)]
struct Cost {
    wall: Duration,
    cpu: Duration,
}

/// Best of `RUNS` runs (by CPU time) of a fresh model; its model is kept for the RHS timing.
fn timed<M: OdeModel>(
    make: impl Fn() -> (M, [usize; 2]),
    opts: &SolverOptions,
) -> (Stats, Cost, Pick, Rc<RefCell<M>>) {
    let mut best = None;
    for _ in 0..env("RUNS", 1usize) {
        let (m, columns) = make();
        let model = Rc::new(RefCell::new(m));
        let mut sink = Pick {
            columns,
            rows: BTreeMap::new(),
        };
        let (clock, cpu) = (Instant::now(), thread_cpu());
        let stats = solve::integrate_shared(model.clone(), opts, &mut sink).expect("the run");
        let cost = Cost {
            wall: clock.elapsed(),
            cpu: thread_cpu() - cpu,
        };
        if best
            .as_ref()
            .is_none_or(|b: &(Stats, Cost, Pick, _)| cost.cpu < b.1.cpu)
        {
            best = Some((stats, cost, sink, model));
        }
    }
    best.unwrap()
}

/// CPU nanoseconds per right-hand side at the model's final state.
fn rhs_ns<M: OdeModel>(model: &M, t: f64, x: &[f64]) -> f64 {
    let mut dx = vec![0.0; x.len()];
    let calls = 20_000;
    let cpu = thread_cpu();
    for _ in 0..calls {
        model.rhs(black_box(t), black_box(x), &mut dx);
        black_box(&dx);
    }
    (thread_cpu() - cpu).as_secs_f64() * 1e9 / calls as f64
}

fn line(name: &str, s: &Stats, c: Cost) {
    let per_rhs = |d: Duration| d.as_secs_f64() * 1e6 / s.rhs_evals as f64;
    println!(
        "  {name:<12} steps {:>7} (rejected {:>6}), rhs {:>7}, jvp {:>6}, jac {:>5}, LU {:>6}, \
         wall {:>9.1} ms, per rhs {:>7.2} us, CPU {:>8.1} ms, per rhs {:>6.2} us",
        s.steps,
        s.rejected_steps,
        s.rhs_evals,
        s.jvp_evals,
        s.jac_evals,
        s.linear_setups,
        c.wall.as_secs_f64() * 1e3,
        per_rhs(c.wall),
        c.cpu.as_secs_f64() * 1e3,
        per_rhs(c.cpu),
    );
}

fn max_diff(a: &Pick, b: &Pick, k: usize) -> (f64, usize) {
    let mut worst = 0.0f64;
    let mut n = 0;
    for (t, va) in &a.rows {
        if let Some(vb) = b.rows.get(t) {
            worst = worst.max((va[k] - vb[k]).abs());
            n += 1;
        }
    }
    (worst, n)
}

fn main() {
    let mut report = Report::new();
    let target = "HBC030.Experiments.SineTracking";
    let flat = report.flatten(target, None, &LibraryOptions::default());
    assert!(!report.has_errors(), "{}", report.render());
    let flat = flat.unwrap();
    let so = SimulateOptions {
        stop: Some(env("STOP", 0.5)),
        method: method(),
        ..SimulateOptions::default()
    };
    let opts = pipeline::solver_options(&flat, &so).unwrap();
    let compiled = || {
        let analysis = pipeline::analyse(&flat).unwrap();
        let m = SimModel::new(pipeline::compile(&flat, &analysis).unwrap(), opts.start);
        let names = m.column_names();
        let col = |n: &str| names.iter().position(|c| c == n).expect(n);
        let columns = [col("drive.cylinder.p_A"), col("drive.load.s")];
        (m, columns)
    };
    let hand = || {
        let mut m = HandHbc::new();
        m.p.c2 = std::env::var("HAND_C2").is_ok();
        (m, [0, 1])
    };
    if std::env::var("HAND_ONLY").is_ok() {
        let (s_r, w_r, _, _) = timed(hand, &opts);
        return line("by hand", &s_r, w_r);
    }
    let (s_h, w_h, rows_h, m_h) = timed(compiled, &opts);
    let (s_r, w_r, rows_r, m_r) = timed(hand, &opts);
    println!(
        "{target}, {:?}, 0 .. {} s, rtol {:e}, best of {} runs",
        opts.method,
        opts.stop,
        opts.rtol,
        env("RUNS", 1usize)
    );
    line("hydrosim", &s_h, w_h);
    line("by hand", &s_r, w_r);
    let per = |s: &Stats, d: Duration| d.as_secs_f64() / s.rhs_evals as f64;
    println!(
        "  ratio hydrosim / by hand: wall {:.1}, wall per rhs {:.1}, CPU {:.1}, CPU per rhs {:.1}",
        w_h.wall.as_secs_f64() / w_r.wall.as_secs_f64(),
        per(&s_h, w_h.wall) / per(&s_r, w_r.wall),
        w_h.cpu.as_secs_f64() / w_r.cpu.as_secs_f64(),
        per(&s_h, w_h.cpu) / per(&s_r, w_r.cpu),
    );
    let blocks: Vec<usize> = (m_h.borrow().sys.borrow().model.segments.iter())
        .map(|s| s.tear_slots.len())
        .filter(|&k| k > 0)
        .collect();
    println!(
        "  hydrosim's segments: {}, torn blocks (tearing variables): {blocks:?}",
        m_h.borrow().sys.borrow().model.segments.len()
    );
    let x = [0.0, 0.5, 0.1, 60e5, 63.4e5, 0.1, 0.01];
    let t = opts.stop;
    let (ns_h, ns_r) = (rhs_ns(&*m_h.borrow(), t, &x), rhs_ns(&*m_r.borrow(), t, &x));
    println!(
        "  one rhs alone: hydrosim {ns_h:.0} ns, by hand {ns_r:.0} ns, ratio {:.1}",
        ns_h / ns_r
    );
    let mut worst = [0.0; 2];
    for (k, name) in ["p_A", "x"].iter().enumerate() {
        let (d, n) = max_diff(&rows_h, &rows_r, k);
        println!("  max |{name}(hydrosim) - {name}(by hand)| over {n} rows: {d:.4e}");
        worst[k] = d;
    }
    if std::env::var("HAND_C2").is_err() && opts.stop <= 0.5 {
        let steps = s_h.steps as f64 / s_r.steps as f64;
        assert!(worst[0] < 1e5 && worst[1] < 2e-4, "the two models disagree");
        assert!(
            (0.9..1.1).contains(&steps),
            "step counts differ: {steps:.3}"
        );
    }
}
