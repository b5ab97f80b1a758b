//! Index reduction beyond index 2 against physics: a prescribed position straight on a mass
//! (index 3: the flange force is m times the second derivative of the position), the
//! pendulum in Cartesian coordinates (index 3: its period, energy and constraint), and what
//! is still refused (with the count of differentiations).
//!
//! Every expected number is derived here from the law of the model, never from a run.

use std::f64::consts::PI;

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;
use results::Results;

/// Simulates `text` (a file of one class) to `stop` with output `interval` and `tolerance`.
fn run(text: &str, class: &str, stop: f64, interval: f64, tol: f64) -> Result<Results, String> {
    let opts = SimulateOptions {
        stop: Some(stop),
        interval: Some(interval),
        tolerance: Some(tol),
        ..SimulateOptions::default()
    };
    run::try_run_text(text, class, &opts)
}

/// `flatten --emit blt` of `text`, or the rendered errors.
fn blt(text: &str, class: &str) -> String {
    let file = run::ModelFile::new(text, class);
    let mut report = Report::new();
    let flat = report.flatten(&file.path, Some(class), &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    match report.analyse(&flat) {
        Some(a) => hydrosim::structure::emit_blt(&a, &flat),
        None => report.render(),
    }
}

const POSITION_ON_MASS: &str = "model PositionOnMass\n  \
    HydroSim.Blocks.Sine motion(amplitude = 0.01, f = 2);\n  \
    HydroSim.Mechanics.Position source;\n  \
    HydroSim.Mechanics.Mass mass(m = 20, g = 9.81, s(fixed = false), v(fixed = false));\n\
    equation\n  connect(motion.y, source.s_ref);\n  connect(source.flange, mass.flange_a);\n\
    end PositionOnMass;\n";

#[test]
fn a_position_source_on_a_mass_needs_the_force_m_times_the_second_derivative() {
    // s = A sin(w t): the mass follows it, v = A w cos(w t), and Newton's law
    // m s'' = f_a - m g gives the flange force f_a = m (g - A w^2 sin(w t)).
    let r =
        run(POSITION_ON_MASS, "PositionOnMass", 1.0, 0.01, 1e-8).unwrap_or_else(|e| panic!("{e}"));
    let (a, w, m, g) = (0.01, 2.0 * PI * 2.0, 20.0, 9.81);
    let (t, s, v) = (r.time(), r.column("mass.s"), r.column("mass.v"));
    let (f, acc) = (r.column("mass.flange_a.f"), r.column("mass.a"));
    assert!(t.len() > 90, "{} rows", t.len());
    let scale = m * (a * w * w + g);
    for i in 0..t.len() {
        let phase = w * t[i];
        assert!((s[i] - a * phase.sin()).abs() < 1e-12, "s at {}", t[i]);
        assert!(
            (v[i] - a * w * phase.cos()).abs() < 1e-9 * a * w,
            "v at {}",
            t[i]
        );
        assert!(
            (acc[i] + a * w * w * phase.sin()).abs() < 1e-9 * a * w * w,
            "a at {}",
            t[i]
        );
        let want = m * (g - a * w * w * phase.sin());
        assert!(
            (f[i] - want).abs() < 1e-9 * scale,
            "f at {}: {} vs {want}",
            t[i],
            f[i]
        );
    }
    // The first derivative of the position became a variable of its own.
    assert_eq!(r.column("der(mass.s)"), v);
}

#[test]
fn a_position_source_on_a_mass_with_a_fixed_start_it_contradicts_is_refused_naming_it() {
    // `Mass` fixes s and v at the start; a position source determines both (s and v are
    // dummy states), so the two starts are extra initial equations checked at the
    // solution (E0552): s(0) = A sin(0) = 0 holds, v(0) = A w = 0.1257 misses v_start = 0.
    let text = POSITION_ON_MASS.replace(", s(fixed = false), v(fixed = false)", "");
    let error = run(&text, "PositionOnMass", 0.1, 0.01, 1e-6)
        .err()
        .expect("E0552");
    assert!(error.contains("InconsistentInit"), "{error}");
    assert!(error.contains("0 = mass.v"), "{error}");
    assert!(!error.contains("mass.s"), "s(0) = 0 holds: {error}");
    let miss = 0.01 * 2.0 * PI * 2.0;
    assert!(
        error.contains(&format!("{miss:?}")),
        "misses by A w: {error}"
    );
}

#[test]
fn a_position_source_on_a_mass_with_fixed_starts_it_agrees_with_runs() {
    // The consistent twin: v_start = A w, the velocity the source gives at t = 0.
    let text = POSITION_ON_MASS.replace(
        ", s(fixed = false), v(fixed = false)",
        ", v_start = 0.01 * 2 * 3.141592653589793 * 2",
    );
    let r = run(&text, "PositionOnMass", 0.1, 0.01, 1e-8).unwrap_or_else(|e| panic!("{e}"));
    let (a, w) = (0.01, 2.0 * PI * 2.0);
    let (t, v) = (r.time(), r.column("mass.v"));
    for i in 0..t.len() {
        assert!(
            (v[i] - a * w * (w * t[i]).cos()).abs() < 1e-9 * a * w,
            "v at {}",
            t[i]
        );
    }
}

/// The pendulum of length L in Cartesian coordinates: the rod force F keeps x^2 + y^2 = L^2.
fn pendulum(theta0: f64) -> String {
    format!(
        "model Pendulum\n  parameter Real m = 0.5;\n  parameter Real L = 1.2;\n  \
         parameter Real g = 9.81;\n  \
         Real x(start = L * sin({theta0}), fixed = true, stateSelect = StateSelect.prefer);\n  \
         Real y(start = -L);\n  \
         Real vx(start = 0, fixed = true, stateSelect = StateSelect.prefer);\n  \
         Real vy;\n  Real F \"rod force\";\n\
         equation\n  der(x) = vx;\n  der(y) = vy;\n  m * der(vx) = -F * x / L;\n  \
         m * der(vy) = -F * y / L - m * g;\n  x^2 + y^2 = L^2;\nend Pendulum;\n"
    )
}

/// Arithmetic-geometric mean.
fn agm(mut a: f64, mut b: f64) -> f64 {
    while (a - b).abs() > 1e-15 * a {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    a
}

/// The times at which `x` crosses 0 upwards, linearly interpolated between rows.
fn upward_zeros(t: &[f64], x: &[f64]) -> Vec<f64> {
    (1..t.len())
        .filter(|&i| x[i - 1] < 0.0 && x[i] >= 0.0)
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]))
        .collect()
}

#[test]
fn the_cartesian_pendulum_is_index_three_and_keeps_its_period_energy_and_length() {
    // theta0 = 0.5 rad: the exact period is T = 2 pi sqrt(L/g) / agm(1, cos(theta0/2));
    // the small-angle period alone would be 1.6 % short.
    let (m, l, g, theta0): (f64, f64, f64, f64) = (0.5, 1.2, 9.81, 0.5);
    let exact = 2.0 * PI * (l / g).sqrt() / agm(1.0, (theta0 / 2.0).cos());
    let small = 2.0 * PI * (l / g).sqrt();
    assert!((exact / small - 1.0) > 0.015);
    let r = run(&pendulum(theta0), "Pendulum", 6.0, 1e-3, 1e-9).unwrap_or_else(|e| panic!("{e}"));
    let (t, x, y) = (r.time(), r.column("x"), r.column("y"));
    let (vx, vy, f) = (r.column("vx"), r.column("vy"), r.column("F"));
    let zeros = upward_zeros(&t, &x);
    assert!(zeros.len() >= 2, "{zeros:?}");
    for pair in zeros.windows(2) {
        let period = pair[1] - pair[0];
        assert!(
            (period / exact - 1.0).abs() < 1e-5,
            "period {period} vs {exact}"
        );
    }
    let energy = |i: usize| 0.5 * m * (vx[i] * vx[i] + vy[i] * vy[i]) + m * g * y[i];
    let e0 = -m * g * l * theta0.cos();
    for i in 0..t.len() {
        assert!((x[i].hypot(y[i]) - l).abs() < 1e-9, "length at {}", t[i]);
        assert!(
            (energy(i) - e0).abs() < 1e-5 * m * g * l,
            "energy at {}: {}",
            t[i],
            energy(i)
        );
        // The rod force from the energy: F = m (v^2 / L + g cos(theta)), cos(theta) = -y/L.
        let want = m * ((vx[i] * vx[i] + vy[i] * vy[i]) / l - g * y[i] / l);
        assert!(
            (f[i] - want).abs() < 1e-6 * m * g,
            "F at {}: {} vs {want}",
            t[i],
            f[i]
        );
    }
}

#[test]
fn the_pendulum_keeps_the_preferred_states_and_names_the_derivative_variables() {
    let text = blt(&pendulum(0.5), "Pendulum");
    assert!(text.starts_with("states (2): x, vx\n"), "{text}");
    // der(der(y)) is der of the variable `der(y)`; `der(y)` itself is defined by a link.
    assert!(text.contains("der(der(y)) :="), "{text}");
    assert!(text.contains("der(y) := der(y)"), "{text}");
}

#[test]
fn a_constraint_through_a_user_function_is_refused_with_the_differentiation_count() {
    // Index 3 through sq(x) = 1 + time: a user function kept as a call (its `assert` keeps
    // it from being inlined, tests/user_functions_lowered.rs) cannot be differentiated.
    let text = "model FunC\n  function sq\n    input Real u;\n    output Real y;\n  \
                algorithm\n    assert(u > -1e10, \"bounded\");\n    y := u * u;\n  end sq;\n  \
                Real x(start = 1);\n  Real v;\n  \
                Real F;\nequation\n  der(x) = v;\n  der(v) = F;\n  sq(x) = 1 + time;\n\
                end FunC;\n";
    let error = run(text, "FunC", 0.1, 0.01, 1e-6).err().expect("E0509");
    assert!(error.contains("E0509"), "{error}");
    assert!(
        error.contains("differentiates this equation 1 time"),
        "{error}"
    );
    assert!(error.contains("FunC.mo:15:3"), "{error}");
}

#[test]
fn a_prescribed_position_with_its_jerk_is_index_four_and_gives_the_third_derivative() {
    // s = sin(2t) given; v, a, j its first three derivatives: d/dt applied three times to
    // the position equation, with der(s) and der(der(s)) as variables.
    let text = "model Jerk\n  Real s;\n  Real v;\n  Real a;\n  Real j;\nequation\n  \
                s = sin(2 * time);\n  v = der(s);\n  a = der(v);\n  j = der(a);\nend Jerk;\n";
    let r = run(text, "Jerk", 1.0, 0.01, 1e-6).unwrap_or_else(|e| panic!("{e}"));
    let t = r.time();
    let (v, a, j) = (r.column("v"), r.column("a"), r.column("j"));
    for i in 0..t.len() {
        let w = 2.0 * t[i];
        assert!((v[i] - 2.0 * w.cos()).abs() < 1e-12, "v at {}", t[i]);
        assert!((a[i] + 4.0 * w.sin()).abs() < 1e-12, "a at {}", t[i]);
        assert!((j[i] + 8.0 * w.cos()).abs() < 1e-12, "j at {}", t[i]);
    }
    assert_eq!(r.column("der(der(s))"), a);
}
