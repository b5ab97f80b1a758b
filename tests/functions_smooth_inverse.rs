//! `smoothOrder` (spec 12.7.2, 18.3) and `inverse` (spec 12.8) annotations, issue 11. A
//! function with a while loop (a call that stays a call) and `smoothOrder = 2` but no
//! `derivative` annotation is differentiated for index reduction through a derivative made
//! by forward-mode differentiation of its algorithm, once (index 2) and twice (a driven
//! mass); checked against the analytic trajectories. `y = f(x)` with `inverse(x =
//! fInverse(y))` is solved for `x` explicitly by `fInverse`. Models:
//! `tests/functions/Smooth.mo`.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::hydrosim;

const SMOOTH: &str = "tests/functions/Smooth.mo";

fn simulate(model: &str) -> Results {
    let run = hydrosim(&["simulate", SMOOTH, "--model", model]);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    let r = Results::from_csv(&run.stdout);
    assert_eq!(*r.time().last().unwrap(), 1.0, "{model} stopped early");
    r
}

fn worst(r: &Results, f: impl Fn(&dyn Fn(&str) -> f64) -> f64) -> f64 {
    (0..r.rows.len())
        .map(|i| f(&|name: &str| r.column(name)[i]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn a_smooth_while_loop_is_differentiated_once_for_index_two() {
    // y = cube(x), der(y) = z, der(x) = 1 - z: der(y) = 3 x^2 der(x) (forward mode of the
    // loop), so der(x) = 1 / (1 + 3 x^2) and x + x^3 = t + 2 with x(0) = 1.
    let r = simulate("Smooth.Cube");
    let drift = worst(&r, |at| at("x") + at("x").powi(3) - at("time") - 2.0);
    assert!(drift < 1e-5, "x + x^3 - (t + 2) reaches {drift}");
    let constraint = worst(&r, |at| at("y") - at("x").powi(3));
    assert!(constraint < 1e-9, "y - x^3 reaches {constraint}");
}

#[test]
fn a_smooth_while_loop_is_differentiated_twice_for_a_driven_mass() {
    // s = (t + 0.5)^3: v = 3 (t + 0.5)^2 and F = m * 6 (t + 0.5), m = 2.
    let r = simulate("Smooth.Driven");
    let v = worst(&r, |at| at("v") - 3.0 * (at("time") + 0.5).powi(2));
    assert!(v < 1e-6, "v misses 3 (t + 0.5)^2 by {v}");
    let f = worst(&r, |at| at("F") - 12.0 * (at("time") + 0.5));
    assert!(f < 1e-6, "F misses 12 (t + 0.5) by {f}");
}

#[test]
fn smooth_order_one_gives_one_derivative_only() {
    let run = hydrosim(&["simulate", SMOOTH, "--model", "Smooth.TooOften"]);
    assert!(!run.ok, "accepted:\n{}", run.stdout);
    assert!(run.stderr.contains("error[E0509]"), "{}", run.stderr);
}

#[test]
fn the_inverse_solves_the_call_for_its_argument() {
    // y = 4 t - 2 = x^3 + x: x is the real root, which fInverse gives by Cardano's formula.
    let r = simulate("Smooth.Inverted");
    let residual = worst(&r, |at| {
        at("x").powi(3) + at("x") - (4.0 * at("time") - 2.0)
    });
    assert!(residual < 1e-9, "x^3 + x - y reaches {residual}");
    let at_end = r.last("x");
    assert!(
        (at_end - 1.0).abs() < 1e-12,
        "x(1) = {at_end}, the root of x^3 + x = 2 is 1"
    );
    // Solved explicitly by the inverse (a call of the inverse function, `fn#1`), not by
    // Newton iterations on x^3 + x = y.
    let blt = hydrosim(&[
        "flatten",
        SMOOTH,
        "--model",
        "Smooth.Inverted",
        "--emit",
        "blt",
    ]);
    assert!(blt.ok, "{}", blt.stderr);
    assert!(blt.stdout.contains("x := fn#"), "{}", blt.stdout);
}

#[test]
fn a_function_with_an_inverse_still_runs_forwards() {
    // der(x) = 1, x(0) = 0.5: y = f(x) = x^3 + x evaluated forwards.
    let r = simulate("Smooth.InvertedState");
    let err = worst(&r, |at| {
        let x = 0.5 + at("time");
        at("y") - (x.powi(3) + x)
    });
    assert!(err < 1e-6, "y misses x^3 + x by {err}");
}

#[test]
fn an_inverse_of_an_output_is_refused() {
    let run = hydrosim(&["flatten", SMOOTH, "--model", "Smooth.BadInverse"]);
    assert!(!run.ok, "accepted:\n{}", run.stdout);
    assert!(run.stderr.contains("error[E0494]"), "{}", run.stderr);
    assert_eq!(run.stderr.matches("error[").count(), 1, "{}", run.stderr);
}
