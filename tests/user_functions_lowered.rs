//! User functions inlined into the expression graph (src/symbolic/inline.rs): the library's
//! `regRoot` and `effectiveBulkModulus` lowered give the compile-time evaluator's values bit
//! for bit (interpreted tape and native code alike), their tangents and symbolic
//! derivatives are the analytic derivatives; a function with a loop, branches and locals is
//! lowered; one that cannot be (a `while` loop) still runs by the evaluator; an inlined
//! relation generates no event; and index reduction now differentiates through a function.

use hydrosim::diagnostics::Report;
use hydrosim::flat::{FlatModel, Functions, VarId};
use hydrosim::jit::Backend;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::symbolic::{
    Crossing, Ctx, ExprGraph, ExprId, Mode, Node, Step, Tape, diff, inline_call, reachable,
};

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;

/// A model that calls both library functions, so its flat model carries their definitions.
const CALLS: &str = "model Calls\n  \
    Real dp = 1e4 * sin(10 * time);\n  \
    Real q = HydroSim.Restrictions.regRoot(dp, 1e3);\n  \
    Real E = HydroSim.Fluids.effectiveBulkModulus(1e5 + dp, 1.6e9, 0.01, 1e5, 1.4, 1);\n\
    end Calls;\n";

fn flatten(text: &str, class: &str) -> FlatModel {
    let file = run::ModelFile::new(text, class);
    let mut report = Report::new();
    let flat = report.flatten(&file.path, Some(class), &LibraryOptions::default());
    flat.unwrap_or_else(|| panic!("{}", report.render()))
}

fn function_index(flat: &FlatModel, name: &str) -> u32 {
    let i = flat.functions.iter().position(|f| f.name == name);
    i.unwrap_or_else(|| panic!("{name} not among the flat model's functions")) as u32
}

/// A call of `f` inlined with `Var(k)` for argument k (or the constant given): the graph,
/// the result and the interpreted and native tapes that output it.
struct Lowered {
    graph: ExprGraph,
    result: ExprId,
    tapes: [Tape; 2],
}

fn lower(flat: &FlatModel, f: u32, args: &[Option<f64>]) -> Lowered {
    let mut graph = ExprGraph::new();
    let leaves: Vec<ExprId> = args
        .iter()
        .enumerate()
        .map(|(k, a)| match a {
            Some(x) => graph.constant(*x),
            None => graph.var(VarId(k as u32)),
        })
        .collect();
    let result = inline_call(&mut graph, &flat.functions, f, &leaves).expect("lowered");
    let tapes = [
        tape_of(&graph, result, false),
        tape_of(&graph, result, true),
    ];
    Lowered {
        graph,
        result,
        tapes,
    }
}

fn tape_of(g: &ExprGraph, e: ExprId, native: bool) -> Tape {
    let slot = |n: &Node| match n {
        Node::Var(v) => Some(v.0),
        _ => None,
    };
    let mut tape = Tape::compile(g, &[Step::Output { index: 0, expr: e }], &slot).unwrap();
    if native {
        let code = hydrosim::jit::compile_tapes(&[&tape])
            .unwrap()
            .remove(0)
            .unwrap();
        tape.set_native(Some(code));
    }
    tape
}

/// The value and the tangent along `seed` of a tape at `x`. User calls must not happen.
fn eval(tape: &Tape, x: &[f64], seed: &[f64]) -> (f64, f64) {
    let mut relations = vec![false; tape.relations().len()];
    let samples = vec![false; tape.samples().len()];
    let mut delay = |_: u32, x: f64, _: f64| x;
    let mut call = |f: u32, _: &[f64]| panic!("the lowered tape called function {f}");
    let mut ctx = Ctx::new(
        0.0,
        Mode::Event,
        &mut relations,
        &samples,
        &mut delay,
        &mut call,
    );
    let (mut values, mut tangents) = (x.to_vec(), seed.to_vec());
    let (mut out, mut dout) = ([0.0], [0.0]);
    let mut s = tape.scratch();
    tape.eval_tangent(
        &mut s,
        &mut values,
        &mut tangents,
        &mut out,
        &mut dout,
        &mut ctx,
    )
    .unwrap();
    (out[0], dout[0])
}

/// Deterministic spread of points: `n` values from a linear congruential sequence in
/// (-1, 1), scaled.
fn spread(n: usize, scale: f64) -> Vec<f64> {
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    (0..n)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * scale
        })
        .collect()
}

/// Points for `regRoot` with transition `tr`: the band's edges and their neighbours in
/// floating point, zero, the band's inside and far outside.
fn regroot_points(tr: f64) -> Vec<f64> {
    let mut dp = vec![0.0, -0.0, 1e-300, -1e-300, 0.5 * tr, -0.5 * tr, 0.165 * tr];
    for edge in [tr, -tr] {
        dp.extend([edge, edge.next_up(), edge.next_down(), edge * (1.0 + 1e-9)]);
    }
    dp.extend(spread(200, 3.0 * tr));
    dp.extend(spread(100, 1e7));
    dp
}

#[test]
fn lowered_regroot_equals_the_evaluator_bit_for_bit_at_the_band_edges_and_beyond() {
    let flat = flatten(CALLS, "Calls");
    let f = function_index(&flat, "HydroSim.Restrictions.regRoot");
    let functions = Functions::new(flat.functions.clone());
    let l = lower(&flat, f, &[None, None]);
    for tr in [1e3, 5e3, 0.37] {
        for dp in regroot_points(tr) {
            let expected = functions.call(f, &[dp, tr]);
            assert!(functions.failure().is_none(), "evaluator failed at {dp}");
            for tape in &l.tapes {
                let (got, _) = eval(tape, &[dp, tr], &[0.0, 0.0]);
                assert_eq!(
                    got.to_bits(),
                    expected.to_bits(),
                    "regRoot({dp}, {tr}): {got} vs {expected}"
                );
            }
            // Constant arguments fold to the same constant.
            let folded = lower(&flat, f, &[Some(dp), Some(tr)]);
            let c = folded.graph.as_const(folded.result).expect("folded");
            assert_eq!(
                c.to_bits(),
                expected.to_bits(),
                "folded regRoot({dp}, {tr})"
            );
        }
    }
}

/// d regRoot / d dp: 1/(2 sqrt|dp|) outside the band, sqrt(tr) (5 - 3 x^2) / (4 tr) inside.
fn regroot_slope(dp: f64, tr: f64) -> f64 {
    if dp.abs() >= tr {
        0.5 / dp.abs().sqrt()
    } else {
        let x = dp / tr;
        tr.sqrt() * (5.0 - 3.0 * x * x) / (4.0 * tr)
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn lowered_regroot_has_the_analytic_derivative_in_tangents_and_in_diff() {
    let flat = flatten(CALLS, "Calls");
    let f = function_index(&flat, "HydroSim.Restrictions.regRoot");
    let mut l = lower(&flat, f, &[None, None]);
    let d = diff(&mut l.graph, l.result, VarId(0)).expect("a lowered function differentiates");
    let d_tape = tape_of(&l.graph, d, false);
    for tr in [1e3, 0.37] {
        let points = regroot_points(tr).into_iter().filter(|dp| *dp != 0.0);
        for dp in points.chain([0.0]) {
            let exact = regroot_slope(dp, tr);
            for tape in &l.tapes {
                let (_, slope) = eval(tape, &[dp, tr], &[1.0, 0.0]);
                assert!(
                    close(slope, exact, 1e-12),
                    "tangent at {dp}: {slope} vs {exact}"
                );
            }
            let (symbolic, _) = eval(&d_tape, &[dp, tr], &[0.0, 0.0]);
            assert!(
                close(symbolic, exact, 1e-12),
                "diff at {dp}: {symbolic} vs {exact}"
            );
        }
    }
    // The slope at 0 is finite: 5 / (4 sqrt(tr)) (the root's would be infinite).
    let (_, slope) = eval(&l.tapes[0], &[0.0, 1e3], &[1.0, 0.0]);
    assert!(close(slope, 1.25 / 1e3f64.sqrt(), 1e-15), "{slope}");
}

/// E_eff(p) of oil with air and its derivative, from the formula in Fluids.mo.
fn bulk_modulus(p: f64, (e, alpha, p_ref, n, p_min): (f64, f64, f64, f64, f64)) -> (f64, f64) {
    let pc = p.max(p_min);
    let x = alpha * (p_ref / pc).powf(1.0 / n);
    let num = (1.0 - alpha) + x;
    let den = (1.0 - alpha) / e + x / (n * pc);
    if p < p_min {
        return (num / den, 0.0);
    }
    let dx = -x / (n * pc);
    let dden = dx / (n * pc) - x / (n * pc * pc);
    (num / den, (dx * den - num * dden) / (den * den))
}

#[test]
fn lowered_effective_bulk_modulus_equals_the_evaluator_and_has_the_analytic_slope() {
    let flat = flatten(CALLS, "Calls");
    let f = function_index(&flat, "HydroSim.Fluids.effectiveBulkModulus");
    let functions = Functions::new(flat.functions.clone());
    let oil = (1.6e9, 0.01, 1e5, 1.4, 1.0);
    let (e, alpha, p_ref, n, p_min) = oil;
    // All arguments variables, and the oil's as the constants a model passes.
    let all_vars = lower(&flat, f, &[None; 6]);
    let consts = [
        None,
        Some(e),
        Some(alpha),
        Some(p_ref),
        Some(n),
        Some(p_min),
    ];
    let oil_consts = lower(&flat, f, &consts);
    let mut pressures = vec![0.0, 0.5, 1.0, 1.0f64.next_up(), 1e5, 2e7];
    pressures.extend(spread(300, 3e7).into_iter().map(f64::abs));
    for p in pressures {
        let args = [p, e, alpha, p_ref, n, p_min];
        let expected = functions.call(f, &args);
        assert!(functions.failure().is_none(), "evaluator failed at {p}");
        let (_, exact_slope) = bulk_modulus(p, oil);
        let mut seed = [0.0; 6];
        seed[0] = 1.0;
        for tape in all_vars.tapes.iter().chain(&oil_consts.tapes) {
            let (value, slope) = eval(tape, &args, &seed);
            assert_eq!(
                value.to_bits(),
                expected.to_bits(),
                "E_eff({p}): {value} vs {expected}"
            );
            assert!(
                close(slope, exact_slope, 1e-9),
                "dE/dp at {p}: {slope} vs {exact_slope}"
            );
        }
    }
    // alpha = 0: the oil's own modulus.
    let (value, slope) = eval(
        &all_vars.tapes[0],
        &[1e5, e, 0.0, p_ref, n, p_min],
        &[1.0; 6],
    );
    assert_eq!(
        (value, slope),
        (e, 1.0),
        "E_eff = E (its tangent along every input is dE)"
    );
}

/// A function with a loop over a constant range, branches, locals and a binding.
const POLY: &str = "model Poly\n  \
    function poly\n    input Real x;\n    input Integer n;\n    output Real y;\n  \
    protected\n    Real term;\n    Real acc = 0;\n  \
    algorithm\n    term := 1;\n    for k in 1:n loop\n      term := term * x;\n      \
    if k == 2 then\n        acc := acc + 2 * term;\n      elseif k > 3 then\n        \
    acc := acc - term / k;\n      else\n        acc := acc + term;\n      end if;\n    \
    end for;\n    y := acc;\n  end poly;\n  \
    function halve \"halves until at most 1: a while loop, never lowered\"\n    \
    input Real x;\n    output Real y;\n  protected\n    Real r;\n  \
    algorithm\n    r := x;\n    while r > 1 loop\n      r := r / 2;\n    end while;\n    \
    y := r;\n  end halve;\n  \
    function twicePoly \"a lowerable callee: inlined in turn\"\n    input Real x;\n    \
    output Real y;\n  algorithm\n    y := 2 * poly(x, 4);\n  end twicePoly;\n  \
    function halvePlus \"a callee that cannot be lowered keeps the caller a call\"\n    \
    input Real x;\n    output Real y;\n  algorithm\n    \
    y := if x > 100 then halve(x) else x;\n  end halvePlus;\n  \
    function fact \"recursive: kept a call\"\n    input Integer n;\n    output Real y;\n  \
    algorithm\n    y := if n <= 1 then 1 else n * fact(n - 1);\n  end fact;\n  \
    Real y = poly(time, 4);\n  Real z = halve(10 + time);\n  Real w = twicePoly(time);\n  \
    Real h = halvePlus(200 * time);\n  Real k = fact(3 + integer(time));\nend Poly;\n";

#[test]
fn a_function_with_a_loop_branches_and_locals_is_lowered_without_events() {
    let flat = flatten(POLY, "Poly");
    let f = function_index(&flat, "Poly.poly");
    let functions = Functions::new(flat.functions.clone());
    let l = lower(&flat, f, &[None, Some(4.0)]);
    let nodes = reachable(&l.graph, &[l.result]);
    for id in &nodes {
        let node = l.graph.node(*id);
        assert!(!matches!(node, Node::Call(..)), "a call left: {node:?}");
        assert!(
            !matches!(node, Node::Compare(_, Crossing::Event, ..)),
            "an event relation"
        );
    }
    for x in spread(100, 3.0) {
        // y = x + 2 x^2 + x^3 - x^4 / 4 (k = 1, 2, 3, 4).
        let slope = 1.0 + 4.0 * x + 3.0 * x * x - x * x * x;
        let expected = functions.call(f, &[x, 4.0]);
        for tape in &l.tapes {
            let (value, tangent) = eval(tape, &[x, 4.0], &[1.0, 0.0]);
            assert_eq!(value.to_bits(), expected.to_bits(), "poly({x}, 4)");
            assert!(
                close(tangent, slope, 1e-12),
                "poly'({x}): {tangent} vs {slope}"
            );
        }
    }
    // Without a constant bound the loop cannot be unrolled: the call is kept.
    let mut g = ExprGraph::new();
    let (x, n) = (g.var(VarId(0)), g.var(VarId(1)));
    assert_eq!(inline_call(&mut g, &flat.functions, f, &[x, n]), None);
    assert_eq!(
        g.len(),
        2,
        "an abandoned inlining leaves the graph as it was"
    );
}

#[test]
fn a_function_that_cannot_be_lowered_runs_by_the_evaluator_on_both_backends() {
    let flat = flatten(POLY, "Poly");
    let f = function_index(&flat, "Poly.halve");
    let mut g = ExprGraph::new();
    let x = g.var(VarId(0));
    assert_eq!(inline_call(&mut g, &flat.functions, f, &[x]), None);
    for backend in [Backend::Tape, Backend::Jit] {
        let opts = SimulateOptions {
            stop: Some(1.0),
            interval: Some(0.1),
            backend,
            ..SimulateOptions::default()
        };
        let r = run::try_run_text(POLY, "Poly", &opts).unwrap_or_else(|e| panic!("{e}"));
        for (t, (z, y)) in r.time().iter().zip(r.column("z").iter().zip(r.column("y"))) {
            assert_eq!(*z, (10.0 + t) / 16.0, "halve(10 + {t}) with {backend:?}");
            let poly = t + 2.0 * t * t + t * t * t - t.powi(4) / 4.0;
            assert!(
                (y - poly).abs() <= 1e-12,
                "poly({t}) = {y}, expected {poly}"
            );
        }
    }
}

#[test]
fn relations_inside_an_inlined_function_generate_no_events() {
    // dp = 1e4 sin(10 t) passes through regRoot's band |dp| < 1e3 four times in the
    // one-second run: the comparison inside must not become a zero-crossing.
    let file = run::ModelFile::new(CALLS, "Calls");
    let mut report = Report::new();
    let flat = report.flatten(&file.path, Some("Calls"), &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let opts = run::stop_at(1.0);
    let mut csv = Vec::new();
    let outcome = report.simulate(flat, &opts, &mut csv).expect("simulated");
    assert!(outcome.failure.is_none(), "{:?}", outcome.failure);
    assert_eq!(
        outcome.stats.state_events, 0,
        "state events from an inlined relation"
    );
    let r = results::Results::from_csv(&String::from_utf8(csv).unwrap());
    let (dp, q) = (r.column("dp"), r.column("q"));
    for (dp, q) in dp.iter().zip(&q) {
        let exact = if dp.abs() >= 1e3 {
            dp.signum() * dp.abs().sqrt()
        } else {
            let x = dp / 1e3;
            1e3f64.sqrt() * x * (5.0 - x * x) / 4.0
        };
        assert!(
            (q - exact).abs() <= 1e-9 * exact.abs().max(1.0),
            "q({dp}) = {q}"
        );
    }
}

/// Two states tied by a constraint through a user function: x2 = cubic(x1) with
/// der(x2) = -x2. Index reduction must differentiate the constraint, so `der` of the call.
const CONSTRAINED: &str = "model Constrained\n  \
    function cubic\n    input Real u;\n    output Real y;\n  protected\n    Real u2;\n  \
    algorithm\n    u2 := u * u;\n    y := u2 * u + u;\n  end cubic;\n  \
    Real x1(start = 1, fixed = true);\n  Real x2;\n  Real v;\n\
    equation\n  der(x1) = v;\n  der(x2) = -x2;\n  x2 = cubic(x1);\nend Constrained;\n";

#[test]
fn index_reduction_differentiates_through_a_user_function() {
    // x2 = 2 e^-t (x2(0) = cubic(1) = 2); x1 solves x1^3 + x1 = x2; v = -x2 / (3 x1^2 + 1).
    let opts = SimulateOptions {
        stop: Some(2.0),
        interval: Some(0.05),
        tolerance: Some(1e-8),
        ..SimulateOptions::default()
    };
    let r = run::try_run_text(CONSTRAINED, "Constrained", &opts).unwrap_or_else(|e| panic!("{e}"));
    let (t, x1, v) = (r.time(), r.column("x1"), r.column("v"));
    assert!(t.len() > 30, "{} rows", t.len());
    for i in 0..t.len() {
        let x2 = 2.0 * (-t[i]).exp();
        let residual = x1[i].powi(3) + x1[i] - x2;
        assert!(
            residual.abs() <= 1e-6,
            "t = {}: x1^3 + x1 - x2 = {residual}",
            t[i]
        );
        let slope = -x2 / (3.0 * x1[i] * x1[i] + 1.0);
        assert!(
            (v[i] - slope).abs() <= 1e-5,
            "t = {}: v = {}, expected {slope}",
            t[i],
            v[i]
        );
    }
}

#[test]
fn index_three_through_a_lowered_function_gives_the_analytic_force() {
    // sq(x) = 1 + time with der(x) = v, der(v) = F: x = sqrt(1 + t), v = 1/(2 sqrt(1 + t)),
    // F = -1/(4 (1 + t)^(3/2)): the constraint differentiated twice through sq.
    let text = "model FunC\n  function sq\n    input Real u;\n    output Real y;\n  \
                algorithm\n    y := u * u;\n  end sq;\n  Real x(start = 1);\n  Real v;\n  \
                Real F;\nequation\n  der(x) = v;\n  der(v) = F;\n  sq(x) = 1 + time;\n\
                end FunC;\n";
    let opts = SimulateOptions {
        stop: Some(1.0),
        interval: Some(0.05),
        tolerance: Some(1e-8),
        ..SimulateOptions::default()
    };
    let r = run::try_run_text(text, "FunC", &opts).unwrap_or_else(|e| panic!("{e}"));
    let (t, x, v, f) = (r.time(), r.column("x"), r.column("v"), r.column("F"));
    assert!(t.len() > 15, "{} rows", t.len());
    for i in 0..t.len() {
        let s = (1.0 + t[i]).sqrt();
        assert!((x[i] - s).abs() <= 1e-7, "x at {}: {} vs {s}", t[i], x[i]);
        assert!((v[i] - 0.5 / s).abs() <= 1e-6, "v at {}: {}", t[i], v[i]);
        let force = -0.25 / (s * s * s);
        assert!(
            (f[i] - force).abs() <= 1e-5,
            "F at {}: {} vs {force}",
            t[i],
            f[i]
        );
    }
}

#[test]
fn nested_calls_are_inlined_when_the_callee_can_be_and_kept_as_calls_otherwise() {
    let flat = flatten(POLY, "Poly");
    let functions = Functions::new(flat.functions.clone());
    let twice = function_index(&flat, "Poly.twicePoly");
    let l = lower(&flat, twice, &[None]);
    let nodes = reachable(&l.graph, &[l.result]);
    assert!(
        nodes
            .iter()
            .all(|id| !matches!(l.graph.node(*id), Node::Call(..)))
    );
    for x in spread(50, 2.0) {
        let expected = functions.call(twice, &[x]);
        for tape in &l.tapes {
            assert_eq!(
                eval(tape, &[x], &[0.0]).0.to_bits(),
                expected.to_bits(),
                "at {x}"
            );
        }
    }
    for name in ["Poly.halvePlus", "Poly.fact"] {
        let f = function_index(&flat, name);
        let mut g = ExprGraph::new();
        let x = g.var(VarId(0));
        assert_eq!(
            inline_call(&mut g, &flat.functions, f, &[x]),
            None,
            "{name}"
        );
        assert_eq!(g.len(), 1, "{name}: the graph as it was");
    }
    // The kept calls run by the evaluator: halvePlus(200 t) halves above 100 until <= 1;
    // fact(3 + integer(t)) = 6 before t = 1.
    let opts = SimulateOptions {
        stop: Some(0.9),
        interval: Some(0.1),
        ..SimulateOptions::default()
    };
    let r = run::try_run_text(POLY, "Poly", &opts).unwrap_or_else(|e| panic!("{e}"));
    for (i, t) in r.time().iter().enumerate() {
        let u = 200.0 * t;
        let mut halved = u;
        while halved > 1.0 {
            halved /= 2.0;
        }
        let expected = if u > 100.0 { halved } else { u };
        assert_eq!(r.column("h")[i], expected, "halvePlus(200 * {t})");
        assert_eq!(r.column("k")[i], 6.0, "fact(3) at {t}");
        let w = 2.0 * (t + 2.0 * t * t + t * t * t - t.powi(4) / 4.0);
        assert!((r.column("w")[i] - w).abs() <= 1e-12, "twicePoly({t})");
    }
}
