//! `hydrosim sweep` end to end, through the binary: grids of models with analytic answers
//! (an orifice, a first-order lag, a sine), failed points kept with their error, the same
//! bytes whatever `--jobs`, and bad arguments as errors with codes (snapshotted). `once`:
//! the model compiled once and re-run with each point's values.

use std::path::PathBuf;
use std::process::{Command, Output};

#[path = "sweep/once.rs"]
mod once;

/// A scratch directory; the binary runs inside it, so messages show relative paths.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let dir =
            std::env::temp_dir().join(format!("hydrosim-sweep-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }

    fn write(&self, rel: &str, text: &str) {
        std::fs::write(self.0.join(rel), text).unwrap();
    }

    fn read(&self, rel: &str) -> String {
        std::fs::read_to_string(self.0.join(rel)).unwrap()
    }

    fn run(&self, args: &[&str]) -> Output {
        Command::new(env!("CARGO_BIN_EXE_hydrosim"))
            .args(args)
            .current_dir(&self.0)
            .output()
            .unwrap()
    }

    fn path(&self, rel: &str) -> PathBuf {
        self.0.join(rel)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

const ORIFICE: &str = r#"model Orifice "a constant flow through an orifice into a volume"
  parameter Real dp(unit = "Pa") = 1e5;
  parameter Real Cd = 0.6;
  parameter Real A(unit = "m2") = 1e-5;
  parameter Real rho(unit = "kg/m3") = 850;
  Real q(unit = "m3/s");
  Real V(unit = "m3", start = 0, fixed = true);
equation
  q = Cd * A * sqrt(2 * dp / rho);
  der(V) = q;
  annotation(experiment(StopTime = 1, Interval = 0.01));
end Orifice;
"#;

const LAG: &str = r#"model Lag "first-order lag: x -> u with time constant tau"
  parameter Real tau(unit = "s") = 1;
  parameter Real u = 2;
  Real x(start = 0, fixed = true);
equation
  tau * der(x) = u - x;
  annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
end Lag;
"#;

const SINE: &str = r#"model Sine
  parameter Real f(unit = "Hz") = 1;
  Real y;
  Real x(start = 0, fixed = true);
equation
  y = sin(2 * 3.141592653589793 * f * time) ^ 2;
  der(x) = y;
  annotation(experiment(StopTime = 3.25, Interval = 0.005, Tolerance = 1e-8));
end Sine;
"#;

const STRUCTURAL: &str = r#"model Chain
  parameter Integer n = 3;
  parameter Real k = 1;
  Real x[n](each start = 1, each fixed = true);
equation
  for i in 1:n loop
    der(x[i]) = -k * x[i];
  end for;
end Chain;
"#;

/// The table: header names and rows of cells (text).
fn table(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines.map(split_row).collect();
    (header, rows)
}

/// Cells of a row; a quoted cell may hold commas.
fn split_row(line: &str) -> Vec<String> {
    let (mut cells, mut cell, mut quoted) = (Vec::new(), String::new(), false);
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => cells.push(std::mem::take(&mut cell)),
            _ => cell.push(c),
        }
    }
    cells.push(cell);
    cells
}

fn cell(header: &[String], row: &[String], name: &str) -> f64 {
    let i = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no {name}"));
    row[i]
        .parse()
        .unwrap_or_else(|_| panic!("{name} = `{}` is not a number", row[i]))
}

fn text_cell<'r>(header: &[String], row: &'r [String], name: &str) -> &'r str {
    &row[header.iter().position(|h| h == name).unwrap()]
}

fn assert_close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: {got} vs {want} (relative error {:e})",
        (got - want).abs() / want.abs()
    );
}

#[test]
fn an_orifice_grid_matches_the_orifice_law_at_every_point() {
    let s = Scratch::new("orifice");
    s.write("Orifice.mo", ORIFICE);
    let out = s.run(&[
        "sweep",
        "Orifice.mo",
        "--param",
        "dp=1e5:4e5:4",
        "--param",
        "rho=800,900",
        "--measure",
        "q=mean(q)",
        "--measure",
        "V=final(V)",
        "--measure",
        "Vmean=mean(V)",
        "--measure",
        "qspan=max(q) - min(q)",
        "--out",
        "sweep.csv",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (header, rows) = table(&s.read("sweep.csv"));
    assert_eq!(
        header,
        [
            "point", "dp", "rho", "q", "V", "Vmean", "qspan", "status", "error", "wall_s"
        ]
    );
    assert_eq!(rows.len(), 8);
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(cell(&header, row, "point"), k as f64);
        assert_eq!(text_cell(&header, row, "status"), "ok");
        let (dp, rho) = (cell(&header, row, "dp"), cell(&header, row, "rho"));
        // The first parameter varies slowest.
        assert_eq!(dp, 1e5 * (1 + k / 2) as f64);
        assert_eq!(rho, if k % 2 == 0 { 800.0 } else { 900.0 });
        let q = 0.6 * 1e-5 * (2.0 * dp / rho).sqrt();
        assert_close(cell(&header, row, "q"), q, 1e-12, "mean(q)");
        // V = q t: its final value at t = 1 and its mean q/2 (trapezoids are exact on a line).
        assert_close(cell(&header, row, "V"), q, 1e-9, "final(V)");
        assert_close(cell(&header, row, "Vmean"), q / 2.0, 1e-9, "mean(V)");
        assert_eq!(cell(&header, row, "qspan"), 0.0);
        assert!(cell(&header, row, "wall_s") > 0.0);
    }
    let units = s.read("sweep.units.csv");
    for line in [
        "dp,Pa,parameter",
        "rho,kg/m3,parameter",
        "q,m3/s,measure",
        "V,m3,measure",
    ] {
        assert!(units.lines().any(|l| l == line), "{line} not in\n{units}");
    }
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("sweep: 8 points (0 failed)"), "{stderr}");
    // No progress bar when stderr is not a terminal.
    assert!(!stderr.contains('\r'), "{stderr:?}");
}

#[test]
fn a_first_order_lag_reaches_its_analytic_value_at_every_time_constant() {
    let s = Scratch::new("lag");
    s.write("Lag.mo", LAG);
    let out = s.run(&[
        "sweep",
        "Lag.mo",
        "--param",
        "tau=0.1:1:10",
        "--measure",
        "x1=final(x)",
        "--measure",
        "xmean=mean(x)",
        "--out",
        "lag.csv",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (header, rows) = table(&s.read("lag.csv"));
    assert_eq!(rows.len(), 10);
    for row in &rows {
        let tau = cell(&header, row, "tau");
        // x = u (1 - exp(-t/tau)); mean over 0..1 = u (1 - tau (1 - exp(-1/tau))).
        let x1 = 2.0 * (1.0 - (-1.0 / tau).exp());
        assert_close(cell(&header, row, "x1"), x1, 1e-6, "final(x)");
        let mean = 2.0 * (1.0 - tau * (1.0 - (-1.0 / tau).exp()));
        // The trapezoidal rule over the 0.01 s rows: error <= dt^2/12 max|x''| = dt^2 u / (12 tau^2).
        let bound = 1e-4 * 2.0 / (12.0 * tau * tau) + 1e-6;
        let got = cell(&header, row, "xmean");
        assert!(
            (got - mean).abs() <= bound,
            "mean(x) at tau = {tau}: {got} vs {mean}"
        );
    }
}

#[test]
fn a_failed_point_is_kept_with_its_error() {
    let s = Scratch::new("failed");
    s.write("Orifice.mo", ORIFICE);
    let out = s.run(&[
        "sweep",
        "Orifice.mo",
        "--param",
        "dp=1e5,-1e5,4e5",
        "--measure",
        "q=mean(q)",
        "--out",
        "sweep.csv",
        "--jobs",
        "2",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (header, rows) = table(&s.read("sweep.csv"));
    assert_eq!(rows.len(), 3);
    let failed = &rows[1];
    assert_eq!(text_cell(&header, failed, "status"), "failed");
    assert_eq!(text_cell(&header, failed, "q"), "");
    // sqrt(2 dp/rho) of a negative swept dp (tunable: computed at run time): outside the
    // domain from the start; the error names its code, the call and the equation's place.
    let error = text_cell(&header, failed, "error");
    assert!(
        error.starts_with("error[E0532]: the simulation failed at t = 0: `sqrt`"),
        "{error}"
    );
    assert!(error.ends_with("(at Orifice.mo:9:3)"), "{error}");
    for ok in [&rows[0], &rows[2]] {
        assert_eq!(text_cell(&header, ok, "status"), "ok");
        assert_eq!(text_cell(&header, ok, "error"), "");
        let q = 0.6 * 1e-5 * (2.0 * cell(&header, ok, "dp") / 850.0).sqrt();
        assert_close(cell(&header, ok, "q"), q, 1e-12, "mean(q)");
    }
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("3 points (1 failed)"), "{stderr}");
}

#[test]
fn one_job_and_two_jobs_write_the_same_bytes() {
    let s = Scratch::new("jobs");
    s.write("Lag.mo", LAG);
    s.write("Orifice.mo", ORIFICE);
    // The orifice's grid has failed points (dp < 0) among the good ones.
    let cases = [
        (
            "Lag.mo",
            "tau=0.05:2:12",
            "m=max(x) + mean(x)",
            "f=final(x)",
        ),
        (
            "Orifice.mo",
            "dp=-2e5:2e5:9",
            "m=max(V) + mean(q)",
            "f=final(V)",
        ),
    ];
    for (model, param, m, f) in cases {
        let mut tables = Vec::new();
        for jobs in ["1", "2"] {
            let name = format!("{jobs}.csv");
            let out = s.run(&[
                "sweep",
                model,
                "--param",
                param,
                "--measure",
                m,
                "--measure",
                f,
                "--jobs",
                jobs,
                "--no-timing",
                "--out",
                &name,
            ]);
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            tables.push(s.read(&name));
        }
        assert_eq!(tables[0], tables[1], "{model}");
        assert!(!tables[0].lines().next().unwrap().contains("wall_s"));
    }
}

#[test]
fn the_mean_of_a_squared_sine_over_the_last_periods_is_one_half() {
    let s = Scratch::new("sine");
    s.write("Sine.mo", SINE);
    let out = s.run(&[
        "sweep",
        "Sine.mo",
        "--param",
        "f=1,2,4",
        "--periodic",
        "1",
        "--periods",
        "2",
        "--measure",
        "ms=mean(y)",
        "--measure",
        "lo=min(y)",
        "--measure",
        "hi=max(y)",
        "--measure",
        "dx=integral(y)",
        "--out",
        "sine.csv",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (header, rows) = table(&s.read("sine.csv"));
    for row in &rows {
        let f = cell(&header, row, "f");
        // The window 1.25 .. 3.25 s starts between peaks: it is whole periods all the same.
        let ms = cell(&header, row, "ms");
        assert!((ms - 0.5).abs() < 1e-9, "mean(sin^2) at f = {f}: {ms}");
        assert!(
            (cell(&header, row, "dx") - 1.0).abs() < 2e-9,
            "integral at f = {f}"
        );
        // Extremes of the rows: the samples nearest a peak or a zero are at most dt/2 away.
        let off = (std::f64::consts::PI * f * 0.005).sin().powi(2);
        let (lo, hi) = (cell(&header, row, "lo"), cell(&header, row, "hi"));
        assert!((0.0..=off + 1e-12).contains(&lo), "min at f = {f}: {lo}");
        assert!(
            (1.0 - off - 1e-12..=1.0).contains(&hi),
            "max at f = {f}: {hi}"
        );
    }
    assert!(
        s.read("sine.units.csv")
            .lines()
            .any(|l| l == "dx,s,measure")
    );
}

/// Runs a sweep that must fail with `code`, and snapshots what it prints.
fn refused(s: &Scratch, args: &[&str], snapshot: &str) {
    let code = &snapshot[..5];
    let out = s.run(args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(
        stderr.starts_with(&format!("error[{code}]")),
        "{args:?}: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    insta::assert_snapshot!(snapshot, stderr);
    assert!(!s.path("x.csv").exists(), "{args:?} wrote a table");
}

#[test]
fn bad_arguments_are_errors_with_codes() {
    let s = Scratch::new("bad");
    s.write("Orifice.mo", ORIFICE);
    s.write("Chain.mo", STRUCTURAL);
    let base = |extra: &[&'static str]| {
        let mut args = vec!["sweep", "Orifice.mo", "--out", "x.csv"];
        args.extend_from_slice(extra);
        args
    };
    refused(&s, &base(&["--param", "dp=1e5:2e5"]), "E0601");
    refused(&s, &base(&["--param", "dpp=1:2:3"]), "E0602");
    refused(
        &s,
        &["sweep", "Chain.mo", "--param", "n=2,3", "--out", "x.csv"],
        "E0602-structural",
    );
    refused(
        &s,
        &base(&["--param", "dp=1,2", "--measure", "q=avg(q)"]),
        "E0603",
    );
    refused(
        &s,
        &base(&["--param", "dp=1,2", "--measure", "q=mean(qq)"]),
        "E0604",
    );
    refused(
        &s,
        &base(&[
            "--param",
            "dp=1,2",
            "--measure",
            "q=mean(q)",
            "--periodic",
            "0.3",
            "--periods",
            "4",
        ]),
        "E0605",
    );
    // Values that are not numbers, and N that is not a count: the same code.
    for bad in ["dp=a:2:3", "dp=1:2:-1", "dp=", "dp"] {
        let out = s.run(&base(&["--param", bad]));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.starts_with("error[E0601]"), "{bad}: {stderr}");
    }
    // A model that does not exist: the driver's error, exit code 1.
    let out = s.run(&["sweep", "Missing.mo", "--param", "dp=1,2", "--out", "x.csv"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).starts_with("error[E0"));
}

#[test]
fn a_structural_parameter_that_equations_also_read_is_swept_through_them() {
    // `k` is read by the equations: sweeping it works, and x = exp(-k t).
    let s = Scratch::new("k");
    s.write("Chain.mo", STRUCTURAL);
    let out = s.run(&[
        "sweep",
        "Chain.mo",
        "--param",
        "k=1,2",
        "--measure",
        "x=final(x[3])",
        "--out",
        "k.csv",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (header, rows) = table(&s.read("k.csv"));
    for row in &rows {
        let k = cell(&header, row, "k");
        assert_close(cell(&header, row, "x"), (-k).exp(), 1e-4, "final(x[3])");
    }
}
