//! `--set` of a structural parameter, one whose value fixed the model's structure when it was
//! instantiated (an array size, the branch of an if-equation), is an error naming the
//! parameter and what it fixed; `--set` of an ordinary parameter of the same model still
//! takes effect (checked against the analytic solution).

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

const TANKS: &str = "model Tanks
  parameter Integer n = 3;
  parameter Real k = 2;
  Real x[n](each start = 1, each fixed = true);
equation
  der(x) = -k * x;
  annotation(experiment(StopTime = 1));
end Tanks;
";

const SWITCH: &str = "model Switch
  parameter Real gain = 1;
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  if gain > 0 then
    der(x) = -k * x;
  else
    der(x) = k * x;
  end if;
  annotation(experiment(StopTime = 1));
end Switch;
";

/// Simulates `text` with `--set name=value`: the CSV (or `None`) and the rendered report.
fn simulate_with(file: &str, text: &str, name: &str, value: f64) -> (Option<String>, String) {
    let dir = std::env::temp_dir().join(format!("hydrosim-set-{}-{file}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(file);
    std::fs::write(&path, text).unwrap();
    let mut report = Report::new();
    let flat = report
        .flatten(path.to_str().unwrap(), None, &LibraryOptions::default())
        .unwrap_or_else(|| panic!("{}", report.render()));
    let options = SimulateOptions {
        sets: vec![(name.to_string(), value)],
        ..SimulateOptions::default()
    };
    let mut csv = Vec::new();
    let outcome = report.simulate(flat, &options, &mut csv);
    std::fs::remove_dir_all(&dir).unwrap();
    let csv = outcome.map(|_| String::from_utf8(csv).unwrap());
    (csv, report.render())
}

/// The last value of `column`.
fn last(csv: &str, column: &str) -> f64 {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = header
        .iter()
        .position(|h| h.trim_matches('"') == column)
        .unwrap_or_else(|| panic!("no column {column} in {header:?}"));
    let row = lines.last().unwrap();
    row.split(',').nth(at).unwrap().parse().unwrap()
}

#[test]
fn setting_an_array_size_is_an_error_naming_the_parameter() {
    let (csv, rendered) = simulate_with("Tanks.mo", TANKS, "n", 5.0);
    assert!(csv.is_none(), "the run must not start: {rendered}");
    assert!(rendered.contains("error[E0523]"), "{rendered}");
    assert!(
        rendered.contains("`n` is a structural parameter: its value fixed an array size"),
        "{rendered}"
    );
    // An ordinary parameter of the same model: x = exp(-k t), k = 3.
    let (csv, rendered) = simulate_with("Tanks.mo", TANKS, "k", 3.0);
    let csv = csv.unwrap_or_else(|| panic!("{rendered}"));
    let x = last(&csv, "x[3]");
    let exact = (-3.0f64).exp();
    assert!(
        (x - exact).abs() < 1e-4 * exact,
        "x[3](1) = {x}, exact {exact}"
    );
}

#[test]
fn setting_an_if_equation_condition_is_an_error_naming_the_parameter() {
    let (csv, rendered) = simulate_with("Switch.mo", SWITCH, "gain", -1.0);
    assert!(csv.is_none(), "the run must not start: {rendered}");
    assert!(rendered.contains("error[E0523]"), "{rendered}");
    assert!(
        rendered.contains("`gain` is a structural parameter: its value fixed a condition"),
        "{rendered}"
    );
    let (csv, rendered) = simulate_with("Switch.mo", SWITCH, "k", 2.0);
    let csv = csv.unwrap_or_else(|| panic!("{rendered}"));
    let x = last(&csv, "x");
    let exact = (-2.0f64).exp();
    assert!(
        (x - exact).abs() < 1e-4 * exact,
        "x(1) = {x}, exact {exact}"
    );
}

#[test]
fn a_parameter_in_a_condition_that_is_decided_at_run_time_can_be_set() {
    // gain = -1 makes the first condition false and the second reads `time`, so the
    // if-equation stays an if-equation of the run and `gain` an ordinary parameter: set to
    // 1 it selects the first branch, x = exp(-t) (the model as written gives exp(t)).
    let text = SWITCH.replace("gain = 1", "gain = -1").replace(
        "  else\n    der(x) = k * x;",
        "  elseif time > 2 then\n    der(x) = 0;\n  else\n    der(x) = k * x;",
    );
    assert!(text.contains("elseif time > 2"), "{text}");
    let (csv, rendered) = simulate_with("Switch.mo", &text, "gain", 1.0);
    let csv = csv.unwrap_or_else(|| panic!("{rendered}"));
    let x = last(&csv, "x");
    let exact = (-1f64).exp();
    assert!(
        (x - exact).abs() < 1e-4 * exact,
        "x(1) = {x}, exact {exact}"
    );
}
