//! A sweep that compiles its model once and re-runs it with each point's values: the same
//! numbers as separate `simulate --set` runs (bit for bit: the tape computes the folded
//! constants with the same operations at run time), a swept parameter read by a dependent
//! parameter, a start value and an event's threshold, a point whose dependent parameter has
//! no value, and the fallback to compiling per point when the structure fixes a value (a
//! sample interval).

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

const SAMPLED: &str = r#"model Sampled "counts the instants of sample(0, T)"
  parameter Real T = 0.1;
  discrete Integer n(start = 0, fixed = true);
  Real x(start = 0, fixed = true);
equation
  when sample(0, T) then
    n = pre(n) + 1;
  end when;
  der(x) = 1;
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
