//! When-clauses and model algorithms in the forms the Modelica Standard Library writes them:
//! an if-equation inside a when-equation (spec 8.3.5, `Modelica.Blocks.Math.SignalExtrema`)
//! and an assignment to an array element whose subscript is computed at run time (spec
//! 11.2.1, `buf[iTick] := u` of `Modelica.Blocks.Math.RealFFT`). Each value checked is the
//! one the sampled sequence gives by hand.

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;

use run::{stop_at, try_run_text};

/// The value of `name` in the row closest to `t`.
fn at(r: &results::Results, name: &str, t: f64) -> f64 {
    r.column(name)[r.row_at(t)]
}

const WHEN_IF: &str = "model WhenIf
  Integer k(start = 0, fixed = true);
  discrete Real y(start = 0, fixed = true);
  discrete Real n(start = 0, fixed = true);
equation
  when sample(0.1, 0.1) then
    k = pre(k) + 1;
    if k > 3 then
      y = 10 * k;
      n = pre(n);
    elseif k > 1 then
      n = pre(n) + 1;
      y = k;
    else
      y = -1;
      n = pre(n);
    end if;
  end when;
end WhenIf;
";

#[test]
fn an_if_equation_inside_a_when_equation() {
    let r = try_run_text(WHEN_IF, "WhenIf", &stop_at(0.58)).unwrap_or_else(|e| panic!("{e}"));
    // k counts the samples at 0.1, 0.2, ...; y and n follow the branch k selects
    let expected = [
        (0.05, 0.0, 0.0, 0.0),
        (0.15, 1.0, -1.0, 0.0),
        (0.25, 2.0, 2.0, 1.0),
        (0.35, 3.0, 3.0, 2.0),
        (0.45, 4.0, 40.0, 2.0),
        (0.55, 5.0, 50.0, 2.0),
    ];
    for (t, k, y, n) in expected {
        assert_eq!(at(&r, "k", t), k, "k at {t}");
        assert_eq!(at(&r, "y", t), y, "y at {t}");
        assert_eq!(at(&r, "n", t), n, "n at {t}");
    }
}

const NESTED: &str = "model Nested
  Integer k(start = 0, fixed = true);
  discrete Real y(start = 0, fixed = true);
equation
  when sample(0.1, 0.1) then
    k = pre(k) + 1;
    if k > 2 then
      if k > 3 then
        y = pre(y) + 100;
      else
        y = pre(y) + 10;
      end if;
    else
      y = pre(y) + 1;
    end if;
  end when;
end Nested;
";

#[test]
fn nested_if_equations_inside_a_when_equation() {
    let r = try_run_text(NESTED, "Nested", &stop_at(0.48)).unwrap_or_else(|e| panic!("{e}"));
    // 1, 1 + 1, 2 + 10, 12 + 100
    for (t, y) in [(0.15, 1.0), (0.25, 2.0), (0.35, 12.0), (0.45, 112.0)] {
        assert_eq!(at(&r, "y", t), y, "y at {t}");
    }
}

#[test]
fn branches_assigning_different_variables_are_refused() {
    let text = "model Uneven
  discrete Real y(start = 0, fixed = true);
  discrete Real z(start = 0, fixed = true);
equation
  when sample(0.1, 0.1) then
    if time > 0.25 then
      y = 1;
      z = pre(z);
    else
      z = 2;
      z = 3;
    end if;
  end when;
end Uneven;
";
    let e = try_run_text(text, "Uneven", &stop_at(0.3))
        .err()
        .expect("refused");
    assert!(e.contains("error[E0436]"), "{e}");
}

const BUFFER: &str = "model Buffer
  Real buf[4](each start = 0, each fixed = true);
  Integer i(start = 0, fixed = true);
algorithm
  when sample(0.1, 0.1) then
    i := pre(i) + 1;
    if i <= 4 then
      buf[i] := 10 * i + time;
    end if;
  end when;
end Buffer;
";

#[test]
fn an_assignment_to_an_element_with_a_run_time_subscript() {
    let r = try_run_text(BUFFER, "Buffer", &stop_at(0.68)).unwrap_or_else(|e| panic!("{e}"));
    // sample k (at t = 0.1 k) writes 10 k + 0.1 k into buf[k]; later samples leave it
    let value = |k: usize| 10.0 * k as f64 + 0.1 * k as f64;
    for (t, filled) in [(0.05, 0), (0.15, 1), (0.25, 2), (0.45, 4), (0.65, 4)] {
        for k in 1..=4 {
            let want = if k <= filled { value(k) } else { 0.0 };
            let got = at(&r, &format!("buf[{k}]"), t);
            assert!(
                (got - want).abs() < 1e-9,
                "buf[{k}] at {t}: {got}, not {want}"
            );
        }
    }
}

const MATRIX: &str = "model Matrix
  Real m[2, 3](each start = 0, each fixed = true);
  Integer i(start = 0, fixed = true);
  // scalar copies: the CSV quotes the names of matrix elements, `\"m[2,1]\"`
  Real m11 = m[1, 1], m12 = m[1, 2], m13 = m[1, 3];
  Real m21 = m[2, 1], m22 = m[2, 2], m23 = m[2, 3];
algorithm
  when sample(0.1, 0.1) then
    i := pre(i) + 1;
    m[2, i] := i;
    m[1, :] := {i, 2 * i, 3 * i};
  end when;
end Matrix;
";

#[test]
fn run_time_subscripts_of_a_matrix_and_a_row_slice() {
    let opts = hydrosim::pipeline::SimulateOptions {
        vars: vec!["m1*".into(), "m2*".into()],
        ..stop_at(0.28)
    };
    let r = try_run_text(MATRIX, "Matrix", &opts).unwrap_or_else(|e| panic!("{e}"));
    // after the second sample: m[2, 1] = 1, m[2, 2] = 2, m[2, 3] untouched, row 1 = 2, 4, 6
    let want = [("m21", 1.0), ("m22", 2.0), ("m23", 0.0)];
    let row1 = [("m11", 2.0), ("m12", 4.0), ("m13", 6.0)];
    for (name, v) in want.into_iter().chain(row1) {
        assert_eq!(at(&r, name, 0.25), v, "{name}");
    }
}

/// `Modelica.Blocks.Math.SignalExtrema`'s equations with a known start time, on a sine.
const EXTREMA: &str = "model Extrema
  parameter Real Ts = 0.01;
  constant Real pi = 3.141592653589793;
  Real u = sin(2 * pi * time);
  discrete Real y_min(start = 0, fixed = true);
  discrete Real y_max(start = 0, fixed = true);
  discrete Real t_min(start = 0, fixed = true);
  discrete Real t_max(start = 0, fixed = true);
equation
  when sample(Ts, Ts) then
    y_min = min(u, pre(y_min));
    y_max = max(u, pre(y_max));
    if y_min < pre(y_min) then
      t_min = time;
      t_max = pre(t_max);
    elseif y_max > pre(y_max) then
      t_max = time;
      t_min = pre(t_min);
    else
      t_min = pre(t_min);
      t_max = pre(t_max);
    end if;
  end when;
end Extrema;
";

#[test]
fn signal_extrema_of_a_sampled_sine() {
    let r = try_run_text(EXTREMA, "Extrema", &stop_at(1.005)).unwrap_or_else(|e| panic!("{e}"));
    // the samples at 0.25 and 0.75 hit the extrema of sin(2 pi t) exactly
    assert!(
        (r.last("y_max") - 1.0).abs() < 1e-12,
        "y_max {}",
        r.last("y_max")
    );
    assert!(
        (r.last("y_min") + 1.0).abs() < 1e-12,
        "y_min {}",
        r.last("y_min")
    );
    assert!(
        (r.last("t_max") - 0.25).abs() < 1e-9,
        "t_max {}",
        r.last("t_max")
    );
    assert!(
        (r.last("t_min") - 0.75).abs() < 1e-9,
        "t_min {}",
        r.last("t_min")
    );
    // halfway up, the maximum so far is the last sample's value
    let y = at(&r, "y_max", 0.125);
    let want = (2.0 * std::f64::consts::PI * 0.12).sin();
    assert!((y - want).abs() < 1e-9, "y_max at 0.125: {y}, not {want}");
}

const WHEN_ASSERT: &str = "model WhenAssert
  Integer i(start = 0, fixed = true);
algorithm
  when sample(0.1, 0.1) then
    i := pre(i) + 1;
    assert(i < 3, \"too many samples\");
  end when;
end WhenAssert;
";

#[test]
fn an_assert_inside_a_when_statement_checks_the_values_it_assigns() {
    let passed = try_run_text(WHEN_ASSERT, "WhenAssert", &stop_at(0.25));
    let r = passed.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.last("i"), 2.0);
    let failed = try_run_text(WHEN_ASSERT, "WhenAssert", &stop_at(0.35)).err();
    let e = failed.expect("the assert fails at the third sample");
    assert!(e.contains("too many samples"), "{e}");
}

#[test]
fn two_when_statements_of_asserts_only_both_act() {
    // at 0.3 both act: the first one's assert fails (one when-equation with elsewhen
    // would let the second win)
    let text = "model TwoAsserts
  Real x = time;
algorithm
  when sample(0.3, 1) then
    assert(x < 0.2, \"first\");
  end when;
  when sample(0.1, 0.1) then
    assert(x < 10, \"second\");
  end when;
end TwoAsserts;
";
    let e = try_run_text(text, "TwoAsserts", &stop_at(0.4))
        .err()
        .expect("refused");
    assert!(e.contains("first"), "{e}");
}

/// The pattern of `Modelica.Electrical.Digital.Delay.InertialDelaySensitive`: the first
/// branch sets the time of the next change, the `elsewhen` branch alone assigns the output.
const ELSEWHEN_OWN_TARGETS: &str = "model ElsewhenOwnTargets
  Integer x(start = 0, fixed = true);
  Integer y(start = -1, fixed = true);
  discrete Real tNext;
equation
  x = if time < 2 then 5 else 6;
algorithm
  when {initial(), change(x) and not initial()} then
    tNext := time + 0.3;
  elsewhen time >= tNext then
    y := x;
  end when;
end ElsewhenOwnTargets;
";

#[test]
fn branches_of_a_when_statement_that_assign_different_variables_keep_the_others() {
    // E0411 "2 equation(s) for 3 unknown(s)" before: only one branch's variables counted.
    let r = try_run_text(ELSEWHEN_OWN_TARGETS, "ElsewhenOwnTargets", &stop_at(3.0))
        .unwrap_or_else(|e| panic!("{e}"));
    let expected = [
        (0.1, 5.0, -1.0, 0.3),
        (0.5, 5.0, 5.0, 0.3),
        (1.9, 5.0, 5.0, 0.3),
        (2.1, 6.0, 5.0, 2.3),
        (2.5, 6.0, 6.0, 2.3),
    ];
    for (t, x, y, t_next) in expected {
        assert_eq!(at(&r, "x", t), x, "x at {t}");
        assert_eq!(at(&r, "y", t), y, "y at {t}");
        assert_eq!(at(&r, "tNext", t), t_next, "tNext at {t}");
    }
}
