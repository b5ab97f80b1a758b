//! A sweep that compiles its model once and re-runs it with each point's values: the same
//! numbers as separate `simulate --set` runs (bit for bit: the tape computes the folded
//! constants with the same operations at run time), a swept parameter read by a dependent
//! parameter, a start value and an event's threshold, a point whose dependent parameter has
//! no value, and the fallback when the structure fixes a value (a sample interval): a model
//! per value of that parameter, or per point.

use super::*;

#[path = "../common/results.rs"]
mod results;
use results::Results;

/// `u` is swept; `k` and `x0` are computed from it, `x0` is a start value, `k / 2` the
/// threshold of a state event, `sqrt(u)` fails for a negative `u`.
const TUNED: &str = r#"model Tuned "a lag to k = 2 sqrt(u) from x0 = u/4, and a switch at k/2"
  parameter Real tau(unit = "s") = 1;
  parameter Real u = 2;
  parameter Real k = 2 * sqrt(u);
  parameter Real x0 = u / 4;
  Real x(start = x0, fixed = true);
  Real y;
equation
  tau * der(x) = k - x;
  y = if x > k / 2 then 1 else 0;
  annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
end Tuned;
"#;

const SAMPLED: &str = r#"model Sampled "counts the instants of sample(0, T); x grows at rate"
  parameter Real T = 0.1;
  parameter Real rate = 1;
  discrete Integer n(start = 0, fixed = true);
  Real x(start = 0, fixed = true);
equation
  when sample(0, T) then
    n = pre(n) + 1;
  end when;
  der(x) = rate;
  annotation(experiment(StopTime = 1, Interval = 0.01));
end Sampled;
"#;

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `simulate FILE --set ...` of the whole result table.
fn simulate(s: &Scratch, file: &str, sets: &[(&str, f64)]) -> Output {
    let mut args = vec!["simulate".to_string(), file.to_string()];
    for (name, value) in sets {
        args.extend(["--set".to_string(), format!("{name}={value}")]);
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    s.run(&args)
}

#[test]
fn a_sweep_compiled_once_gives_the_numbers_of_separate_simulate_runs() {
    let s = Scratch::new("once");
    s.write("Tuned.mo", TUNED);
    let out = s.run(&[
        "sweep",
        "Tuned.mo",
        "--param",
        "u=1,4,9",
        "--param",
        "tau=0.25,2",
        "--measure",
        "x=final(x)",
        "--measure",
        "y=max(y)",
        "--out",
        "once.csv",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("sweep: compiled once ("),
        "{}",
        stderr(&out)
    );
    let (header, rows) = table(&s.read("once.csv"));
    assert_eq!(rows.len(), 6);
    for row in &rows {
        let (u, tau) = (cell(&header, row, "u"), cell(&header, row, "tau"));
        let single = simulate(&s, "Tuned.mo", &[("u", u), ("tau", tau)]);
        assert!(single.status.success(), "{}", stderr(&single));
        let single = Results::from_csv(&String::from_utf8_lossy(&single.stdout));
        let y_max = single.column("y").into_iter().fold(f64::MIN, f64::max);
        // Bit for bit: the same operations, folded at compile time or run from the tape.
        assert_eq!(
            cell(&header, row, "x"),
            single.last("x"),
            "u = {u}, tau = {tau}"
        );
        assert_eq!(cell(&header, row, "y"), y_max, "u = {u}, tau = {tau}");
        // And the physics: x = k + (x0 - k) exp(-t/tau), with k and x0 of this point's u.
        let (k, x0) = (2.0 * u.sqrt(), u / 4.0);
        let x = k + (x0 - k) * (-1.0 / tau).exp();
        assert_close(cell(&header, row, "x"), x, 1e-6, "final(x)");
        // x passes k/2 (from x0 < k/2) within the run only for the short time constant.
        let crosses = x > k / 2.0;
        assert_eq!(cell(&header, row, "y"), f64::from(u8::from(crosses)));
    }
}

#[test]
fn a_point_whose_dependent_parameter_has_no_value_fails_naming_it() {
    let s = Scratch::new("once-nan");
    s.write("Tuned.mo", TUNED);
    let out = s.run(&[
        "sweep",
        "Tuned.mo",
        "--param",
        "u=1,-1",
        "--measure",
        "x=final(x)",
        "--out",
        "nan.csv",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stderr(&out).contains("compiled once"), "{}", stderr(&out));
    let (header, rows) = table(&s.read("nan.csv"));
    assert_eq!(text_cell(&header, &rows[0], "status"), "ok");
    assert_eq!(text_cell(&header, &rows[1], "status"), "failed");
    // k = 2 sqrt(-1) is recomputed for the point and found NaN before the run (lowering
    // folds it into a NaN constant instead, so `simulate --set u=-1` fails at t = 0).
    let error = text_cell(&header, &rows[1], "error");
    assert!(
        error.starts_with("error[E0503]: the value of parameter `k` cannot be computed"),
        "{error}"
    );
    assert!(error.ends_with("(at Tuned.mo:4:18)"), "{error}");
    assert!(!simulate(&s, "Tuned.mo", &[("u", -1.0)]).status.success());
}

#[test]
fn a_swept_sample_interval_falls_back_to_compiling_each_point() {
    let s = Scratch::new("per-point");
    s.write("Sampled.mo", SAMPLED);
    let out = s.run(&[
        "sweep",
        "Sampled.mo",
        "--param",
        "T=0.3,0.45",
        "--measure",
        "n=final(n)",
        "--out",
        "n.csv",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains(
            "sweep: compiled per point: the interval of a sample() reads a swept parameter"
        ),
        "{}",
        stderr(&out)
    );
    let (header, rows) = table(&s.read("n.csv"));
    for row in &rows {
        let t = cell(&header, row, "T");
        // Instants 0, T, 2T, ... up to the stop time 1 s, each counted once.
        let instants = (1.0 / t).floor() + 1.0;
        assert_eq!(cell(&header, row, "n"), instants, "T = {t}");
    }
}

#[test]
fn a_sample_interval_swept_with_a_rate_compiles_once_per_interval() {
    let s = Scratch::new("per-value");
    s.write("Sampled.mo", SAMPLED);
    let out = s.run(&[
        "sweep",
        "Sampled.mo",
        "--param",
        "T=0.3,0.45",
        "--param",
        "rate=1:3:3",
        "--measure",
        "n=final(n)",
        "--measure",
        "x=final(x)",
        "--out",
        "nx.csv",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains(
            "sweep: compiled once per value of `T` (2 models), the other parameters re-run with their values: `T`: the interval of a sample() reads a swept parameter"
        ),
        "{}",
        stderr(&out)
    );
    let (header, rows) = table(&s.read("nx.csv"));
    assert_eq!(rows.len(), 6);
    for row in &rows {
        let (t, rate) = (cell(&header, row, "T"), cell(&header, row, "rate"));
        assert_eq!(cell(&header, row, "n"), (1.0 / t).floor() + 1.0, "T = {t}");
        // x = rate * t at t = 1 s.
        assert_close(cell(&header, row, "x"), rate, 1e-9, "final(x)");
    }
}

/// The CSV of a whole run of `compiled` (a compiled model of `t`), all variables.
fn run_compiled(
    t: &hydrosim::pipeline::TunableModel,
    compiled: hydrosim::runtime::CompiledModel,
) -> Vec<u8> {
    let (mut out, options) = (Vec::new(), hydrosim::pipeline::SimulateOptions::default());
    let flat = &t.flat;
    hydrosim::pipeline::simulate_compiled(flat, &t.analysis, compiled, &options, &mut out)
        .expect("runs");
    out
}

/// The CSV of `simulate --set` of `sets`, through the library.
fn run_folded(flat: &hydrosim::flat::FlatModel, sets: &[(&str, f64)]) -> Vec<u8> {
    let options = hydrosim::pipeline::SimulateOptions {
        sets: sets.iter().map(|(n, x)| (n.to_string(), *x)).collect(),
        ..Default::default()
    };
    let mut out = Vec::new();
    hydrosim::pipeline::simulate(flat.clone(), &options, &mut out).expect("runs");
    out
}

fn instructions(c: &hydrosim::runtime::CompiledModel) -> Vec<usize> {
    let segments = c.segments.iter().map(|s| s.tape.len());
    segments
        .chain([c.discrete.len(), c.initial.len()])
        .collect()
}

#[test]
fn the_retuned_model_writes_the_bytes_of_the_folded_one() {
    let s = Scratch::new("bytes");
    s.write("Tuned.mo", TUNED);
    let mut report = hydrosim::diagnostics::Report::new();
    let path = s.path("Tuned.mo").display().to_string();
    let flat = report
        .flatten(&path, None, &Default::default())
        .expect("flattens");
    // Nothing swept: the tunable compilation is the folded one, tape for tape.
    let folded = hydrosim::pipeline::compile_tunable(flat.clone(), &[], &[]).expect("compiles");
    let analysis = hydrosim::pipeline::analyse(&flat).expect("analyses");
    let plain = hydrosim::pipeline::compile(&flat, &analysis).expect("compiles");
    assert_eq!(instructions(&folded.compiled), instructions(&plain));
    assert!(folded.compiled.tuning.tunable.is_empty() && folded.compiled.tuning.tape.is_empty());
    assert_eq!(
        run_compiled(&folded, folded.compiled.clone()),
        run_folded(&flat, &[])
    );
    // `u` swept (so k and x0 follow it): compiled at u = 2, run at u = 2 and at u = 5, every
    // row of every column the same bytes as the model folded at that value.
    let sets = [("u".to_string(), 2.0)];
    let tuned = hydrosim::pipeline::compile_tunable(flat.clone(), &sets, &["u".into()]);
    let tuned = tuned.expect("compiles");
    assert_eq!(tuned.compiled.tuning.dependents.len(), 2, "k and x0");
    for u in [2.0, 5.0] {
        let mut compiled = tuned.compiled.clone();
        compiled.retune(&[(tuned.swept[0], u)]).expect("retunes");
        let want = run_folded(&flat, &[("u", u)]);
        assert!(want.len() > 1000, "a whole run");
        assert!(run_compiled(&tuned, compiled) == want, "u = {u}");
    }
}
