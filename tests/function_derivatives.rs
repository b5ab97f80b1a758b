//! Functions' `derivative` annotations (spec 12.7.1), issue 11: calls that stay calls (a
//! while loop, an array input) differentiated by index reduction through the derivative
//! function the annotation names, at first and second order, with `noDerivative` and
//! `zeroDerivative`; checked against the analytic solutions. Annotations that name no
//! function, or one of the wrong signature, are refused with their codes. The models are
//! in `tests/function_derivatives/`; each test runs the `hydrosim` binary as a user would.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

const DERIVATIVES: &str = "tests/function_derivatives/Derivatives.mo";
const REFUSED: &str = "tests/function_derivatives/Refused.mo";

/// `model` of `file` simulated to its stop time (exit 0, no error).
fn simulate(file: &str, model: &str) -> Results {
    let run = hydrosim(&["simulate", file, "--model", model]);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    let r = Results::from_csv(&run.stdout);
    assert_eq!(*r.time().last().unwrap(), 1.0, "{model} stopped early");
    r
}

/// The error codes of a run that must fail.
fn refused(command: &str, file: &str, model: &str) -> (Vec<String>, String) {
    let run = hydrosim(&[command, file, "--model", model]);
    assert!(!run.ok, "{model} was accepted:\n{}", run.stdout);
    let codes = error_codes(&run.stderr);
    (codes, run.stderr)
}

/// The largest deviation of `f(row)` from 0 over the run.
fn worst(r: &Results, f: impl Fn(&dyn Fn(&str) -> f64) -> f64) -> f64 {
    (0..r.rows.len())
        .map(|i| {
            let at = |name: &str| r.column(name)[i];
            f(&at).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn a_while_loop_function_is_differentiated_by_its_annotation() {
    // y = x^3 = cube(x), der(y) = z, der(x) = 1 - z: index reduction needs
    // der(y) = cubeDer(x, der(x)) = 3x^2 der(x), so der(x) = 1/(1 + 3x^2) and
    // x + x^3 = t + 2 (x(0) = 1). A wrong derivative function breaks this invariant.
    let r = simulate(DERIVATIVES, "Derivatives.Cube");
    let drift = worst(&r, |at| at("x") + at("x").powi(3) - at("time") - 2.0);
    assert!(drift < 1e-5, "x + x^3 - (t + 2) reaches {drift}");
    let constraint = worst(&r, |at| at("y") - at("x").powi(3));
    assert!(constraint < 1e-9, "y - x^3 reaches {constraint}");
    let z = worst(&r, |at| {
        at("z") - 3.0 * at("x").powi(2) / (1.0 + 3.0 * at("x").powi(2))
    });
    assert!(z < 1e-6, "z - 3x^2/(1 + 3x^2) reaches {z}");
}

#[test]
fn no_derivative_inputs_give_the_annotations_value_not_the_bodys() {
    // s = first({sin t, 3 cos t}, t): the derivative function returns u[2] = 3 cos t, which
    // the spec makes der(s) (deliberately not d/dt sin t = cos t).
    let r = simulate(DERIVATIVES, "Derivatives.Vector");
    assert!(worst(&r, |at| at("s") - at("time").sin()) < 1e-12);
    assert!(worst(&r, |at| at("v") - 3.0 * at("time").cos()) < 1e-12);
    assert!(worst(&r, |at| at("F") - 6.0 * at("time").cos()) < 1e-12);
}

#[test]
fn an_order_2_annotation_gives_the_second_derivative() {
    // s = position({sin 2t, 2 cos 2t, -4 sin 2t}, t), v = der(s), F = m der(v): the second
    // derivative comes from positionDer2 (order = 2 on positionDer), F = -4 m sin 2t.
    let r = simulate(DERIVATIVES, "Derivatives.SecondOrder");
    let v = worst(&r, |at| at("v") - 2.0 * (2.0 * at("time")).cos());
    assert!(v < 1e-12, "v - 2 cos 2t reaches {v}");
    let f = worst(&r, |at| at("F") + 12.0 * (2.0 * at("time")).sin());
    assert!(f < 1e-12, "F + 12 sin 2t reaches {f}");
}

#[test]
fn an_adaptor_call_reduces_the_index_and_its_unread_arguments_are_no_incidence() {
    // v2 = first({v1, dv}, t) reads only v1: solving it for dv (which the body never reads)
    // would be singular, so index reduction must differentiate it.
    // (C1 + C2) der(v) = sin t: v = (1 - cos t)/3.3, i = C2 der(v) = 2.2 sin(t)/3.3.
    let r = simulate(DERIVATIVES, "Derivatives.Capacitors");
    for v in ["v1", "v2"] {
        let e = worst(&r, |at| at(v) - (1.0 - at("time").cos()) / 3.3);
        assert!(e < 1e-5, "{v} - (1 - cos t)/3.3 reaches {e}");
    }
    let e = worst(&r, |at| at("i") - 2.2 * at("time").sin() / 3.3);
    assert!(e < 1e-5, "i - 2.2 sin(t)/3.3 reaches {e}");
}

#[test]
fn zero_derivative_applies_while_the_input_is_constant() {
    // y = k x^2 with a parameter k = 0.5: der(x) = 1/(1 + x), so x + x^2/2 = t + 1.5.
    let r = simulate(DERIVATIVES, "Derivatives.ZeroDerivative");
    let drift = worst(&r, |at| at("x") + at("x").powi(2) / 2.0 - at("time") - 1.5);
    assert!(drift < 1e-5, "x + x^2/2 - (t + 1.5) reaches {drift}");
    // k = 1 + t: the only annotation requires der(k) = 0, so the call cannot be
    // differentiated, and index reduction says so.
    let (codes, stderr) = refused("simulate", DERIVATIVES, "Derivatives.ZeroDerivativeVaries");
    assert_eq!(codes, ["E0509"], "{stderr}");
    assert!(stderr.contains("`Derivatives.scaled`"), "{stderr}");
}

#[test]
fn annotations_naming_no_function_are_refused() {
    for model in ["NoSuchFunction", "NotAFunction"] {
        let (codes, stderr) = refused("flatten", REFUSED, &format!("Refused.{model}"));
        assert_eq!(codes, ["E0456"], "{model}: {stderr}");
    }
}

#[test]
fn derivative_functions_of_the_wrong_signature_are_refused() {
    let (codes, stderr) = refused("flatten", REFUSED, "Refused.WrongSignature");
    assert_eq!(codes, ["E0457"], "{stderr}");
    assert!(stderr.contains("it must take 2 inputs"), "{stderr}");
    let (codes, stderr) = refused("flatten", REFUSED, "Refused.RenamedInput");
    assert_eq!(codes, ["E0457"], "{stderr}");
    assert!(stderr.contains("they are (z)"), "{stderr}");
}

#[test]
fn options_naming_no_input_and_bad_orders_are_refused() {
    let (codes, stderr) = refused("flatten", REFUSED, "Refused.NoDerivativeNotAnInput");
    assert_eq!(codes, ["E0458"], "{stderr}");
    let (codes, stderr) = refused("flatten", REFUSED, "Refused.BadOrder");
    assert_eq!(codes, ["E0459"], "{stderr}");
}

/// `class` of the Modelica Standard Library simulated to its StopTime 1, columns `vars`.
fn msl(class: &str, vars: &str) -> Option<Results> {
    let r = Results::from_csv(&binary::msl_simulate_csv(class, vars)?);
    assert_eq!(*r.time().last().unwrap(), 1.0, "{class} stopped early");
    Some(r)
}

#[test]
fn msl_rotational_fmu_inertias_move_as_one_rigid_body() {
    // A torque 10 sin(4 pi t) drives DirectInertia (J = 1.1), which drives InverseInertia
    // (J = 2.2) through the adaptors (Move's position function, order 1 and 2): together
    // a = 10 sin(4 pi t)/3.3, and the inverse inertia's torque is 2.2 a.
    let class = "Modelica.Mechanics.Rotational.Examples.GenerationOfFMUs";
    let vars = "directInertia.phi,directInertia.a,inverseInertia.inertia.phi,inverseInertia.tau";
    let Some(r) = msl(class, vars) else { return };
    let (w, a) = (4.0 * std::f64::consts::PI, 10.0 / 3.3);
    let phi = worst(&r, |at| {
        let t = at("time");
        at("directInertia.phi") - a / w * (t - (w * t).sin() / w)
    });
    assert!(phi < 1e-6, "phi - analytic reaches {phi}");
    let same = worst(&r, |at| {
        at("inverseInertia.inertia.phi") - at("directInertia.phi")
    });
    assert!(
        same < 1e-12,
        "the inverse inertia's angle differs by {same}"
    );
    let tau = worst(&r, |at| {
        at("inverseInertia.tau") - 2.2 * at("directInertia.a")
    });
    assert!(tau < 1e-9, "tau - 2.2 a reaches {tau}");
}
