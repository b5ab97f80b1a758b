//! Modelica fidelity (issue 11): small models whose values are computed by hand from the
//! spec, each valid one next to an invalid twin refused with its code. The models are in
//! `tests/fidelity/`; each test runs the `hydrosim` binary as a user would (`simulate`,
//! `check`, `flatten`) and reads its CSV or its error codes.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::hydrosim;

fn path(file: &str) -> String {
    format!("tests/fidelity/{file}")
}

/// The results of `model` of `file` simulated to its stop time (exit 0, no error).
fn simulate(file: &str, model: &str) -> (Results, String) {
    let run = hydrosim(&["simulate", &path(file), "--model", model]);
    assert!(run.ok, "{file} {model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    (Results::from_csv(&run.stdout), run.stderr)
}

/// The error codes `hydrosim flatten` reports for `model` of `file` (it must fail).
fn error_codes(file: &str, model: &str) -> Vec<String> {
    let run = hydrosim(&["flatten", &path(file), "--model", model]);
    assert!(!run.ok, "{file} {model} was accepted:\n{}", run.stdout);
    codes(&run.stderr)
}

fn codes(stderr: &str) -> Vec<String> {
    binary::error_codes(stderr)
}

fn close(actual: f64, expected: f64, tolerance: f64) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{actual} is not within {tolerance} of {expected}"
    );
}

#[test]
fn pwm_with_a_discrete_on_time_has_its_duty_as_average() {
    let (r, _) = simulate("Pwm.mo", "Pwm");
    // 10 periods of 0.1 s, each on for 0.03 s: the integral of u over 1 s is 0.3.
    close(r.last("avg"), 0.3, 1e-9);
    assert_eq!(*r.time().last().unwrap(), 1.0);
    // Mid-period samples: on in the first 30 % of each period, off after.
    for (t, on) in r.time().iter().zip(r.column("on")) {
        let phase = (t * 10.0).fract();
        if (0.005..0.295).contains(&phase) {
            assert_eq!(on, 1.0, "t = {t}");
        } else if (0.305..0.995).contains(&phase) {
            assert_eq!(on, 0.0, "t = {t}");
        }
    }
}

#[test]
fn assertion_level_warning_warns_and_does_not_stop() {
    let (r, stderr) = simulate("PredefinedEnumerations.mo", "Warning");
    assert_eq!(*r.time().last().unwrap(), 1.0);
    close(r.last("x"), (-1.0f64).exp(), 1e-4);
    // x = exp(-t) < 0.5 from t = ln 2 on: warnings, and only from then.
    assert!(
        stderr.contains("warning: assertion failed at t = 0.69"),
        "{stderr}"
    );
    assert!(!stderr.contains("at t = 0.5"), "{stderr}");
}

#[test]
fn assertion_level_error_stops_the_run_at_ln_2() {
    let run = hydrosim(&[
        "simulate",
        &path("PredefinedEnumerations.mo"),
        "--model",
        "Error",
    ]);
    assert!(run.stderr.contains("error[E0535]"), "{}", run.stderr);
    let r = Results::from_csv(&run.stdout);
    close(*r.time().last().unwrap(), 2f64.ln(), 1e-4);
}

#[test]
fn state_select_from_a_parameter_reaches_the_flat_model() {
    let run = hydrosim(&[
        "flatten",
        &path("PredefinedEnumerations.mo"),
        "--model",
        "Warning",
    ]);
    assert!(run.ok, "{}", run.stderr);
    assert!(
        run.stdout
            .contains("Real x(start = 1, fixed = true, stateSelect = StateSelect.prefer)"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("parameter StateSelect s"),
        "{}",
        run.stdout
    );
}

#[test]
fn predefined_enumerations_refuse_wrong_values() {
    let file = "PredefinedEnumerations.mo";
    assert_eq!(error_codes(file, "BadLevel"), ["E0423"]);
    assert_eq!(error_codes(file, "BadStateSelect"), ["E0423"]);
    assert_eq!(error_codes(file, "UnknownLiteral"), ["E0301"]);
}

#[test]
fn small_array_constructors_have_their_values() {
    let (r, _) = simulate("SizeLimit.mo", "Small");
    for i in 1..=3 {
        assert_eq!(r.last(&format!("x[{i}]")), 2.0);
    }
    assert_eq!(r.last("y"), 10.0);
    assert_eq!(r.last("z"), 4.0);
    assert_eq!(r.last("w"), 3.0);
    assert_eq!(r.last("v"), 2.5);
    assert_eq!(r.last("q[1]"), 6.0);
    assert_eq!(r.last("q[2]"), 12.0);
}

#[test]
fn arrays_built_from_model_data_go_through_the_size_limit() {
    let file = "SizeLimit.mo";
    assert_eq!(error_codes(file, "Fill"), ["E0430", "E0430"]);
    assert_eq!(error_codes(file, "Constructors"), ["E0430"; 7]);
    assert_eq!(error_codes(file, "ForLoop"), ["E0430"]);
    assert_eq!(error_codes(file, "Products"), ["E0430", "E0430"]);
}

#[test]
fn integer_and_boolean_inputs_of_functions_called_from_the_flat_model() {
    let (r, _) = simulate("IntegerInputs.mo", "IntegerInputs");
    assert_eq!(r.last("pq"), 26.0);
    for (t, y) in r.time().iter().zip(r.column("y")) {
        // Away from the events at multiples of 0.1 s.
        if ((10.0 * t) - (10.0 * t).round()).abs() > 1e-6 {
            assert_eq!(y, (10.0 * t).floor() + 1.0, "t = {t}");
        }
    }
}

#[test]
fn functions_that_extend_icons_and_partial_bases_run_at_run_time() {
    let (r, _) = simulate("FunctionBases.mo", "FunctionBases.Decay");
    for (t, y) in r.time().iter().zip(r.column("y")) {
        close(y, 2.0 * t, 1e-12);
    }
    for (t, z) in r.time().iter().zip(r.column("z")) {
        close(z, 2.0 * t + 1.0, 1e-12);
    }
    for (t, s) in r.time().iter().zip(r.column("s")) {
        close(s, t.sin(), 1e-12);
    }
    close(r.last("x"), (-2.0f64).exp(), 1e-4);
}

#[test]
fn merging_of_modifications_follows_the_example_of_spec_7_2_3() {
    let (r, _) = simulate("Values.mo", "Merging");
    assert_eq!(r.last("sum"), 335.0);
    let run = hydrosim(&["flatten", &path("Values.mo"), "--model", "Merging"]);
    assert!(
        run.stdout.contains("parameter Real 'x5.a' = 'x3.a';"),
        "{}",
        run.stdout
    );
}

#[test]
fn a_record_value_modifier_overrides_inner_field_values_over_levels() {
    let (r, _) = simulate("Values.mo", "RecordModifier");
    assert_eq!(r.last("y"), 3020.0);
    assert_eq!(r.last("m.x5.a"), 30.0);
    assert_eq!(r.last("m.x5.b"), 20.0);
}

#[test]
fn imports_of_a_class_come_before_the_enclosing_scopes() {
    let (r, _) = simulate("Values.mo", "Lookup.ImportFirst");
    assert_eq!(r.last("y"), 32.0);
    assert_eq!(r.last("x[2]"), 3.0);
    let (r, _) = simulate("Values.mo", "Lookup.Enclosing");
    assert_eq!(r.last("y"), 54.0);
    let (r, _) = simulate("Values.mo", "Lookup.Qualified");
    assert_eq!(r.last("y"), 2.0);
}

#[test]
fn short_class_modifiers_are_looked_up_around_the_short_class() {
    let (r, _) = simulate("Values.mo", "Short.M");
    assert_eq!(r.last("d.y"), 7.0);
}

#[test]
fn delay_in_an_assert_agrees_with_the_same_delay_in_an_equation() {
    let (r, _) = simulate("Values.mo", "DelayInAssert");
    for (t, z) in r.time().iter().zip(r.column("z")) {
        let expected = if *t <= 2.5 { 1.0 } else { t - 2.5 + 1.0 };
        close(z, expected, 1e-6);
    }
    assert_eq!(*r.time().last().unwrap(), 4.0);
}

#[test]
fn a_file_within_the_embedded_library_finds_its_packages() {
    let run = hydrosim(&["check", &path("within/WithinLibrary.mo")]);
    assert!(run.ok, "{}{}", run.stdout, run.stderr);
    let run = hydrosim(&["simulate", &path("within/WithinLibrary.mo")]);
    assert!(run.ok, "{}", run.stderr);
    let r = Results::from_csv(&run.stdout);
    assert_eq!(*r.time().last().unwrap(), 0.1);
}

#[test]
fn an_import_of_an_embedded_library_package_resolves() {
    let (r, _) = simulate("Library.mo", "ImportLibrary");
    assert_eq!(*r.time().last().unwrap(), 0.1);
}

#[test]
fn short_connectors_with_a_causality_count_as_inputs() {
    let (r, _) = simulate("Library.mo", "Signals.Use");
    for (t, y) in r.time().iter().zip(r.column("g.y")) {
        close(y, 2.0 * t, 1e-12);
    }
    // BadGain alone: u (an input through its connector), y and z unknown; its equation and
    // the input given from outside: 2 equations (the input was not counted: 1).
    let run = hydrosim(&["flatten", &path("Library.mo"), "--model", "Signals.BadUse"]);
    assert_eq!(codes(&run.stderr), ["E0411"]);
    assert!(
        run.stderr.contains("`g`: 3 unknown(s), 2 equation(s)"),
        "{}",
        run.stderr
    );
}

#[test]
fn array_sizes_from_bindings_reductions_and_comprehensions() {
    // Without the matrix w: the CSV quotes the names of matrix elements (`"w[1,2]"`).
    let vars = "y,s,p,m,v*,w13,w21,x*,total";
    let run = hydrosim(&[
        "simulate",
        &path("Library.mo"),
        "--model",
        "Arrays",
        "--vars",
        vars,
    ]);
    assert!(run.ok, "{}", run.stderr);
    let r = Results::from_csv(&run.stdout);
    assert_eq!(r.last("y"), 8.0);
    assert_eq!(r.last("s"), 3.0);
    assert_eq!(r.last("p"), 15.0);
    assert_eq!(r.last("m"), 2.0);
    assert_eq!(
        [r.last("v[1]"), r.last("v[2]"), r.last("v[3]")],
        [1.0, 4.0, 9.0]
    );
    // w[j, i] = i + 10 j.
    assert_eq!(r.last("w13"), 13.0);
    assert_eq!(r.last("w21"), 21.0);
    assert_eq!(r.last("total"), 72.0);
    // `x[:] = {u, u}`: the size comes from the binding's shape, its values are variables.
    let (r, _) = simulate("Library.mo", "UnknownSize");
    assert_eq!(r.column("x[2]"), r.time());
}

#[test]
fn the_inputs_of_the_checked_class_itself_are_given() {
    let file = path("TopLevelInputs.mo");
    for model in [
        "TopLevelInputs.Gain",
        "TopLevelInputs.GainOnConnector",
        "TopLevelInputs.Used",
    ] {
        let run = hydrosim(&["flatten", &file, "--model", model]);
        assert!(run.ok, "{model}: {}", run.stderr);
    }
    assert_eq!(
        error_codes("TopLevelInputs.mo", "TopLevelInputs.MissingOutput"),
        ["E0411"]
    );
    // Simulated on its own, an input nobody gives is named as undetermined.
    let run = hydrosim(&[
        "simulate",
        &file,
        "--model",
        "TopLevelInputs.Gain",
        "--stop",
        "0.01",
    ]);
    assert!(
        !run.ok && run.stderr.contains("error[E0508]"),
        "{}",
        run.stderr
    );
    assert!(run.stderr.contains("under-determined: u"), "{}", run.stderr);
    let (r, _) = simulate("TopLevelInputs.mo", "TopLevelInputs.Used");
    let (t, y) = (r.column("time"), r.column("g.y"));
    assert!(t.iter().zip(&y).all(|(t, y)| (y - 2.0 * t).abs() < 1e-12));
}

#[test]
fn every_package_of_the_library_checks_clean() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("stdlib/HydroSim");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "mo"))
        .collect();
    files.sort();
    assert!(files.len() >= 15, "{files:?}");
    for f in files {
        let run = hydrosim(&["check", f.to_str().unwrap()]);
        assert!(run.ok, "{}: {}", f.display(), run.stderr);
        assert!(
            run.stderr.contains("no errors") || run.stdout.contains("no errors"),
            "{}",
            run.stderr
        );
    }
}

/// The column `name` of `model` of Algorithms.mo at each output time, with the times.
fn algorithm_columns(model: &str, name: &str) -> Vec<(f64, f64)> {
    let (r, _) = simulate("Algorithms.mo", &format!("Algorithms.{model}"));
    r.time().into_iter().zip(r.column(name)).collect()
}

#[test]
fn an_algorithm_chain_of_assignments_gives_the_last_values() {
    for (t, a) in algorithm_columns("Chain", "a") {
        assert_eq!(a, 2.0 * t, "t = {t}");
    }
    for (t, b) in algorithm_columns("Chain", "b") {
        assert_eq!(b, 2.0 * t + 1.0, "t = {t}");
    }
}

#[test]
fn an_if_statement_gives_if_expressions_and_keeps_start_values() {
    // At the event t = 0.5 the results hold both the left and the right limit.
    let away = |t: f64| (t - 0.5).abs() > 1e-9;
    for (t, y) in algorithm_columns("IfStatement", "y") {
        if away(t) {
            assert_eq!(y, if t > 0.5 { 1.0 } else { 0.0 }, "t = {t}");
        }
    }
    for (t, z) in algorithm_columns("IfStatement", "z") {
        if away(t) {
            assert_eq!(z, if t > 0.5 { 2.0 * t } else { 3.0 }, "t = {t}");
        }
    }
}

#[test]
fn a_for_statement_over_a_constant_range_is_unrolled() {
    for (t, s) in algorithm_columns("ForLoop", "s") {
        close(s, 10.0 * t, 1e-12);
    }
}

#[test]
fn a_variable_read_before_and_after_its_reassignment() {
    for (t, y) in algorithm_columns("BeforeAndAfter", "y") {
        close(y, t + 1.0, 1e-12);
    }
    for (t, z) in algorithm_columns("BeforeAndAfter", "z") {
        close(z, 2.0 * t + 1.0, 1e-12);
    }
    for (_, r) in algorithm_columns("BeforeAndAfter", "r") {
        assert_eq!(r, 5.0);
    }
    for (_, w) in algorithm_columns("BeforeAndAfter", "w") {
        assert_eq!(w, 2.0);
    }
}

#[test]
fn a_resistor_written_as_an_algorithm_discharges_a_capacitor() {
    // v(t) = exp(-t / (R C)) with R = 2, C = 0.25.
    for (t, v) in algorithm_columns("Discharge", "c.v") {
        close(v, (-2.0 * t).exp(), 1e-4);
    }
    for (t, i) in algorithm_columns("Discharge", "r.i") {
        close(i, (-2.0 * t).exp() / 2.0, 1e-4);
    }
}

#[test]
fn an_algorithm_counts_one_equation_per_assigned_variable() {
    let run = hydrosim(&[
        "flatten",
        &path("Algorithms.mo"),
        "--model",
        "Algorithms.Unbalanced",
    ]);
    assert_eq!(codes(&run.stderr), ["E0411"]);
    assert!(
        run.stderr.contains("2 equation(s) for 3 unknown(s)"),
        "{}",
        run.stderr
    );
    assert!(
        run.stderr.contains("appearing in no equation: c"),
        "{}",
        run.stderr
    );
}

#[test]
fn a_while_statement_in_a_model_algorithm_is_refused_by_name() {
    let run = hydrosim(&[
        "flatten",
        &path("Algorithms.mo"),
        "--model",
        "Algorithms.WhileLoop",
    ]);
    assert_eq!(codes(&run.stderr), ["E0405"]);
    assert!(
        run.stderr
            .contains("a while-statement in an algorithm section")
    );
}

#[test]
fn a_when_statement_in_an_algorithm_is_a_when_equation() {
    let (r, _) = simulate("Algorithms.mo", "Algorithms.WhenStatement");
    let rows = r
        .time()
        .into_iter()
        .zip(r.column("n"))
        .zip(r.column("tLast"));
    for ((t, n), t_last) in rows {
        // Away from the ticks at multiples of 0.1 s (both limits are kept there).
        let ticks = (10.0 * t).floor();
        if 10.0 * t - (10.0 * t).round() != 0.0 && (10.0 * t - ticks) > 1e-6 {
            assert_eq!(n, ticks + 1.0, "t = {t}");
            close(t_last, ticks / 10.0, 1e-9);
        }
    }
    for (t, y) in r.time().into_iter().zip(r.column("y")) {
        close(y, 2.0 * t, 1e-12);
    }
    assert_eq!(r.last("n"), 11.0);
}

#[test]
fn an_initial_algorithm_gives_initial_equations() {
    for (t, x) in algorithm_columns("InitialAlgorithm", "x") {
        close(x, 3.0 * (-t).exp(), 1e-4);
    }
    for (_, x0) in algorithm_columns("InitialAlgorithm", "x0") {
        assert_eq!(x0, 3.0);
    }
}

#[test]
fn an_assert_in_an_algorithm_reads_the_values_assigned_before_it() {
    // y := time; y := 2 y; assert(y <= 1): fails at t = 0.5 (with y = time: never).
    let file = path("Algorithms.mo");
    let run = hydrosim(&[
        "simulate",
        &file,
        "--model",
        "Algorithms.AssertAfterAssignment",
    ]);
    assert_eq!(codes(&run.stderr), ["E0535"]);
    assert!(
        run.stderr
            .contains("failed at t = 0.5: assertion failed: y above 1")
    );
}

/// `model` of DiscreteInit.mo simulated to 0.25 s with rows every 0.01 s.
fn discrete_init(model: &str) -> Results {
    let model = format!("DiscreteInit.{model}");
    let file = path("DiscreteInit.mo");
    let args = ["simulate", &file, "--model", &model, "--stop", "0.25"];
    let run = hydrosim(&[&args[..], &["--interval", "0.01"]].concat());
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// The values of `names` in the first row, and in the first row after `t` (right limit).
fn rows_at(r: &Results, names: &[&str], t: f64) -> (Vec<f64>, Vec<f64>) {
    let after = r.time().iter().rposition(|x| *x == t).expect("a row at t");
    let first: Vec<f64> = names.iter().map(|n| r.column(n)[0]).collect();
    let later: Vec<f64> = names.iter().map(|n| r.column(n)[after]).collect();
    (first, later)
}

#[test]
fn a_discrete_on_time_fixed_by_start_or_set_by_an_initial_equation_starts_the_pwm() {
    // tOn = -0.08 at t = 0: time - tOn = 0.08 is past duty/f = 0.03, so `on` is false
    // (with tOn = 0 it would be true). The first sample at 0.1 s sets tOn = 0.1: on.
    for model in ["PwmStart", "PwmInitialEquation", "PwmDefault"] {
        let r = discrete_init(model);
        let (first, after) = rows_at(&r, &["tOn", "on", "u"], 0.1);
        assert_eq!(first, [-0.08, 0.0, 0.0], "{model} at t = 0");
        assert_eq!(after, [0.1, 1.0, 1.0], "{model} after the first sample");
        let at = |t: f64| r.time().iter().position(|x| (x - t).abs() < 1e-9).unwrap();
        assert_eq!(r.column("on")[at(0.12)], 1.0, "{model}");
        assert_eq!(r.column("on")[at(0.14)], 0.0, "{model}");
    }
}

#[test]
fn a_discrete_variable_both_fixed_and_set_by_an_initial_equation_is_refused() {
    let file = path("DiscreteInit.mo");
    let model = "DiscreteInit.PwmOverdetermined";
    let run = hydrosim(&["simulate", &file, "--model", model]);
    assert_eq!(codes(&run.stderr), ["E0510"]);
    assert!(
        run.stderr.contains("1 equation for 0 unknowns"),
        "{}",
        run.stderr
    );
}

#[test]
fn an_initial_algorithm_sets_discrete_reals_integers_and_booleans() {
    // count = integer((0 + 0.35)/0.1) = 3, T_start = -0.35 + 3 * 0.1, flag = 3 > 2; the
    // sample at 0.1 s gives count = 4, T_start = 0.1, flag = not true.
    let r = discrete_init("InitialAlgorithm");
    let (first, after) = rows_at(&r, &["count", "T_start", "flag"], 0.1);
    assert_eq!(first, [3.0, -0.35 + 3.0 * 0.1, 1.0]);
    assert_eq!(after, [4.0, 0.1, 0.0]);
    close(r.last("x"), (-0.25f64).exp(), 1e-5);
}

#[test]
fn a_parameter_with_fixed_false_is_determined_by_the_initialization_and_stays() {
    // T_final = (373.15 + 273.15) / 2 at t = 0, then constant; T1 - T_final = 50 e^(-2t).
    let r = discrete_init("FreeParameter");
    for (t, (t_final, t1)) in r
        .time()
        .into_iter()
        .zip(r.column("T_final").into_iter().zip(r.column("T1")))
    {
        assert_eq!(t_final, 323.15, "t = {t}");
        close(t1 - 323.15, 50.0 * (-2.0 * t).exp(), 1e-4);
    }
}

#[test]
fn asserts_inside_an_if_statement_are_checked_when_their_branch_is_taken() {
    let file = path("Algorithms.mo");
    let run = |p: &str| {
        let set = format!("p={p}");
        hydrosim(&[
            "simulate",
            &file,
            "--model",
            "Algorithms.AssertInIf",
            "--set",
            &set,
        ])
    };
    // p = 2 and p = 0.2: the branch taken holds (the other one's assert would fail).
    for p in ["2", "0.2"] {
        let r = run(p);
        assert!(r.ok, "p = {p}: {}", r.stderr);
    }
    for (p, message) in [
        ("1.2", "p between 1 and 1.5"),
        ("0.7", "p between 0.5 and 1"),
    ] {
        let r = run(p);
        assert_eq!(codes(&r.stderr), ["E0535"], "p = {p}");
        assert!(r.stderr.contains(message), "p = {p}: {}", r.stderr);
    }
}

#[test]
fn check_of_a_file_in_a_directory_package_loads_it_through_its_package() {
    // Alone, `within Rig.Circuits;` names a package that is on no library path; through
    // its directory the sibling package `Rig.Parts` is found.
    let run = hydrosim(&["check", &path("dirpkg/Rig/Circuits/Uses.mo")]);
    assert!(run.ok, "{}", run.stderr);
    assert!(
        run.stderr
            .contains("checked 1 file (1 model instantiated): no errors")
    );
    // The package file checks every model below it, read from the directory: Decay, Uses
    // and Misspelt, of which one fails, shown in its own file.
    let run = hydrosim(&["check", &path("dirpkg/Rig/package.mo")]);
    assert!(!run.ok);
    assert!(
        run.stderr
            .contains("checked 1 file (3 models, 1 with errors): 1 error"),
        "{}",
        run.stderr
    );
    let shown = "--> tests/fidelity/dirpkg/Rig/Circuits/Misspelt.mo:3:3";
    assert!(run.stderr.contains(shown), "{}", run.stderr);
}
