//! The sorted system (`hydrosim flatten --emit blt`) as snapshots: states, aliases, blocks,
//! torn loops; and structural errors that name the culprit.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

fn blt(target: &str) -> String {
    blt_of(target, None)
}

fn blt_of(target: &str, model: Option<&str>) -> String {
    let mut report = Report::new();
    let flat = report.flatten(target, model, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    match report.analyse(&flat) {
        Some(a) => hydrosim::structure::emit_blt(&a, &flat),
        None => report.render(),
    }
}

/// Simulates `path` with the default options to its stop time `stop`; the CSV's column
/// names and rows.
fn run_rows(path: &str, stop: f64) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut report = Report::new();
    let flat = report.flatten(path, None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let mut csv = Vec::new();
    let outcome = report
        .simulate(flat, &SimulateOptions::default(), &mut csv)
        .unwrap_or_else(|| panic!("{}", report.render()));
    assert!(outcome.failure.is_none(), "{}", report.render());
    assert_eq!(
        outcome.stats.end_time, stop,
        "{:?}",
        outcome.stats.terminated
    );
    let text = String::from_utf8(csv).unwrap();
    let mut lines = text.lines();
    let names = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (names, rows)
}

#[test]
fn a_volume_pinned_by_a_tank_cannot_also_have_a_fixed_start() {
    // The volume sits straight on the tank: index reduction makes its pressure algebraic
    // (800000 Pa), so its `fixed = true` start value of 1e5 Pa is one condition too many:
    // an extra initial equation the run checks at the solution (spec 8.6) and refuses
    // (E0552), as it misses by 7e5 Pa.
    let text = blt_of("tests/flatten/Circuit.mo", Some("Circuit.System"));
    let redundant = text.split("redundant, checked at the solution (1):").nth(1);
    assert!(
        redundant.is_some_and(|r| r.contains("vol.port.p - 100000")),
        "{text}"
    );
    insta::assert_snapshot!(text);
    let mut report = Report::new();
    let flat = report.flatten(
        "tests/flatten/Circuit.mo",
        Some("Circuit.System"),
        &LibraryOptions::default(),
    );
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let outcome = report.simulate(flat, &SimulateOptions::default(), &mut Vec::new());
    assert!(outcome.is_none_or(|o| o.failure.is_some()));
    let rendered = report.render();
    assert!(rendered.contains("E0552"), "{rendered}");
    assert!(
        rendered.contains("vol.port.p") && rendered.contains("7e5"),
        "{rendered}"
    );
}

#[test]
fn orifices_and_junction_form_one_torn_loop_of_four() {
    let text = blt("tests/simulate/OrificeJunction.mo");
    assert!(text.contains("torn nonlinear loop of 4, tearing"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn hose_on_piston_is_reduced_to_index_one_with_a_dummy_derivative() {
    let text = blt("tests/simulate/HoseOnPiston.mo");
    assert!(text.starts_with("states (2)"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn a_position_source_on_a_mass_is_reduced_from_index_three_with_der_s_as_a_variable() {
    // The position is given, so nothing is a state; the mass's acceleration is the second
    // derivative of the sine, through the variable `der(mass.s)` and its defining equation.
    let text = blt("tests/structure/PositionOnMass.mo");
    assert!(text.starts_with("states (0)"), "{text}");
    assert!(text.contains("der(der(mass.s))"), "{text}");
    assert!(text.contains("der(mass.s) := der(mass.s)"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn bouncing_ball_has_two_states_and_no_loops() {
    insta::assert_snapshot!(blt("tests/simulate/BouncingBall.mo"));
}

#[test]
fn a_variable_no_equation_determines_is_named() {
    let text = blt("tests/structure/Underdetermined.mo");
    assert!(text.contains("E0508"), "{text}");
    assert!(text.contains("`y`"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn an_external_function_is_refused_by_name() {
    let text = blt("tests/structure/ExternalFunction.mo");
    assert!(text.contains("error[E0501]"), "{text}");
    assert!(
        text.contains("external function `ExternalFunction.valveCharacteristic`"),
        "{text}"
    );
    assert!(text.contains("ExternalFunction.mo:8:"), "{text}");
}

#[test]
fn reinit_of_an_alias_of_a_state_is_allowed_and_of_a_non_state_is_e0507() {
    let text = blt("tests/structure/ReinitAlias.mo");
    assert!(text.starts_with("states (2)"), "{text}");
    let dir = std::env::temp_dir().join(format!("hydrosim-reinit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("Relief.mo");
    // `q` is computed by an algebraic equation: reinit of it would do nothing at run time.
    let model = "model Relief\n  Real p(start = 1e5, fixed = true);\n  Real q;\nequation\n  der(p) = 1e9 * (1e-3 - q);\n  q = 1e-3;\n  when p > 2e7 then\n    reinit(q, 0);\n  end when;\nend Relief;\n";
    std::fs::write(&path, model).unwrap();
    let text = blt(path.to_str().unwrap());
    let _ = std::fs::remove_dir_all(&dir);
    assert!(text.starts_with("error[E0507]: `reinit` of `q`"), "{text}");
}

/// `reinit(up, 0.8 * pre(v))` with `up = -v` sets v = -0.8 pre(v): the ball dropped from
/// h = 1 m hits at t1 = sqrt(2 h / g) with v = -g t1 and leaves with 0.8 g t1; at the stop
/// time 1 s (before the second impact at t1 + 2 * 0.8 t1) h = v1 (t - t1) - g/2 (t - t1)^2.
#[test]
fn reinit_of_the_alias_reverses_the_state_at_the_impact() {
    let (names, rows) = run_rows("tests/structure/ReinitAlias.mo", 1.0);
    let col = |name: &str| names.iter().position(|n| *n == name).unwrap();
    let (it, ih, iv) = (col("time"), col("h"), col("v"));
    let g = 9.81f64;
    let t1 = (2.0 / g).sqrt();
    // Impacts: events at which v jumps from falling to rising (h rising back through 0 just
    // after is an event too, where nothing changes).
    let impacts: Vec<usize> = (1..rows.len())
        .filter(|&i| rows[i][it] == rows[i - 1][it] && rows[i - 1][iv] < 0.0 && rows[i][iv] > 0.0)
        .collect();
    assert_eq!(impacts.len(), 1, "one impact before t = 1 s: {impacts:?}");
    let i = impacts[0];
    assert!(
        (rows[i][it] - t1).abs() < 1e-6,
        "impact at {}, t1 = {t1}",
        rows[i][it]
    );
    let (before, after) = (rows[i - 1][iv], rows[i][iv]);
    assert!(
        (before + g * t1).abs() < 1e-4,
        "v before the impact {before}"
    );
    assert!(
        (after + 0.8 * before).abs() < 1e-9,
        "v after the impact {after}, -0.8 pre(v) = {}",
        -0.8 * before
    );
    let (t, h) = (rows.last().unwrap()[it], rows.last().unwrap()[ih]);
    let v1 = 0.8 * g * t1;
    let exact = v1 * (t - t1) - g / 2.0 * (t - t1).powi(2);
    assert!((h - exact).abs() < 1e-4, "h({t}) = {h}, expected {exact}");
}

#[test]
fn a_loop_never_divides_by_a_coefficient_that_can_be_zero() {
    // `c*b` in the first equation: solving it for b divides by c = sin(2t), 0 at the start
    // (an infinite residual before Newton starts, E0533). Coefficients computed outside
    // the loop are kept out of the inner equations: the loop is solved with pivoting.
    let (names, rows) = run_rows("tests/structure/RotorLoop.mo", 2.0);
    let col = |name: &str| names.iter().position(|n| n == name).unwrap();
    let (it, ia, ib) = (col("time"), col("a"), col("b"));
    for v in &rows {
        let phi = 2.0 * v[it];
        assert!(
            (v[ia] - phi.sin()).abs() < 1e-9,
            "a at {}: {}",
            v[it],
            v[ia]
        );
        assert!(
            (v[ib] + phi.cos()).abs() < 1e-9,
            "b at {}: {}",
            v[it],
            v[ib]
        );
    }
    assert_eq!(rows.len(), 41);
}
