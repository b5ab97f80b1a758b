//! Initial equations of the form `v = f(known)` (issue 11), in
//! `tests/initialization/ExplicitBlocks.mo`: each is evaluated, not solved by Newton's
//! finite differences, so a function of an Integer unknown (`oddOf(seed)`, accepting an
//! Integer only, as `initializeImpureRandom(seed)` of the MSL's `GlobalSeed`) is never
//! called with a fraction. Each failed with E0533 (the call failed: a Real for `k`).

#[path = "common/binary.rs"]
mod binary;
use binary::hydrosim;

#[path = "common/results.rs"]
mod results;
use results::Results;

/// The results of `model` of `ExplicitBlocks.mo` simulated from 0 to `stop`.
fn simulate(model: &str, stop: &str) -> Results {
    let file = "tests/initialization/ExplicitBlocks.mo";
    let model = format!("ExplicitBlocks.{model}");
    let run = hydrosim(&["simulate", file, "--model", &model, "--stop", stop]);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    Results::from_csv(&run.stdout)
}

#[test]
fn an_integer_seed_and_a_function_of_it_are_evaluated_in_order() {
    let r = simulate("IntegerSeed", "1");
    // seed = 67867967, id = 2 seed + 1, x = id t.
    assert_eq!(r.column("seed")[0], 67867967.0);
    assert_eq!(r.column("id")[0], 135735935.0);
    for (t, x) in r.time().into_iter().zip(r.column("x")) {
        let exact = 135735935.0 * t;
        assert!((x - exact).abs() <= 1e-6 * exact.max(1.0), "x({t}) = {x}");
    }
}

#[test]
fn the_pre_values_of_a_discrete_integer_array_come_from_a_function_of_the_seed() {
    let r = simulate("DiscreteState", "1");
    // pre(state) = halves(1001) = {500, 501}, r = oddOf(500)/10; at 0.5 state =
    // halves(500 + 501 + 1) = {501, 501}, r = oddOf(pre(state[1]) = 500)/10; at 1.0 state =
    // halves(1003) = {501, 502}, r = oddOf(501)/10.
    let at = |name: &str, t: f64| r.column(name)[r.row_at(t)];
    assert_eq!((at("state[1]", 0.0), at("state[2]", 0.0)), (500.0, 501.0));
    assert_eq!(at("r", 0.0), 100.1);
    assert_eq!((at("state[1]", 0.75), at("state[2]", 0.75)), (501.0, 501.0));
    assert_eq!(at("r", 0.75), 100.1);
    assert_eq!((r.last("state[1]"), r.last("state[2]")), (501.0, 502.0));
    assert_eq!(r.last("r"), 100.3);
}

#[test]
fn an_assignment_written_the_other_way_round_is_evaluated_too() {
    let r = simulate("Reversed", "1");
    // 3 = k; oddOf(k)/3 + 1e-17 = p: p = 7/3 to its rounding (1e-17 is below it).
    assert_eq!(r.column("k")[0], 3.0);
    assert_eq!(r.column("p")[0], 7.0 / 3.0 + 1e-17);
    let x = r.last("x");
    assert!((x - 7.0 / 3.0).abs() <= 1e-9, "x(1) = {x}");
}
