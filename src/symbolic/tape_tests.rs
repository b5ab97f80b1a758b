//! Tests of the tape: values against the reference evaluator on random expressions,
//! tangents against symbolic derivatives and finite differences, relation hold semantics,
//! assignment chains, dependencies, errors, and a timing measurement. Test builds only.

use proptest::prelude::*;

use super::diff::diff;
use super::expr_graph::ExprGraph;
use super::node::{Crossing, ExprId, Node, Relation};
use super::tape::{Step, Tape, TapeError};
use super::tape_eval::{Ctx, Mode, Scratch};
use super::testgen::{self, NVARS, close, op};
use super::walk::eval_reference;
use crate::flat::VarId;

/// Runs `f` with an evaluation context like the tests' reference: initial, every sample
/// instant true, delays pass their input through, calls go to `testgen::user`.
fn with_ctx<R>(tape: &Tape, time: f64, mode: Mode, f: impl FnOnce(&mut Ctx) -> R) -> R {
    let mut relations = vec![false; tape.relations().len()];
    let samples = vec![true; tape.samples().len()];
    let mut delay = |_k: u32, x: f64, _t: f64| x;
    let mut call = |k: u32, a: &[f64]| testgen::user(k, a);
    let mut ctx = Ctx::new(time, mode, &mut relations, &samples, &mut delay, &mut call)
        .with_phase(true, false);
    f(&mut ctx)
}

fn outputs_of(ids: &[ExprId]) -> Vec<Step> {
    let out = |(i, e): (usize, &ExprId)| Step::Output {
        index: i as u32,
        expr: *e,
    };
    ids.iter().enumerate().map(out).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Every node of a random program is an output, so caching across steps is exercised.
    #[test]
    fn tape_matches_reference(
        prog in prop::collection::vec(op(), 1..40),
        xs in prop::array::uniform7(-2.0..2.0f64),
    ) {
        let mut g = ExprGraph::new();
        let ids = testgen::build(&mut g, &prog, false);
        let tape = Tape::compile(&g, &outputs_of(&ids), &testgen::slot_of).unwrap();
        let mut values = xs[..6].to_vec();
        let mut out = vec![0.0; ids.len()];
        let mut s = tape.scratch();
        with_ctx(&tape, xs[6], Mode::Event, |ctx| tape.eval(&mut s, &mut values, &mut out, ctx))
            .unwrap();
        for (i, &e) in ids.iter().enumerate() {
            let r = eval_reference(&g, e, &testgen::leaf(&xs), &testgen::user);
            prop_assert!(close(out[i], r, 1e-9), "node {i}: tape {} vs reference {r}", out[i]);
        }
    }

    /// Forward-mode tangents equal the symbolic derivative evaluated, on all node kinds the
    /// symbolic rules cover (expressions with user functions of the variable are skipped).
    #[test]
    fn tangents_match_diff(
        prog in prop::collection::vec(op(), 1..30),
        xs in prop::array::uniform7(-2.0..2.0f64),
        wrt in 0..NVARS,
    ) {
        let mut g = ExprGraph::new();
        let e = *testgen::build(&mut g, &prog, false).last().unwrap();
        let Ok(d) = diff(&mut g, e, VarId(wrt)) else { return Ok(()) };
        let tape = Tape::compile(&g, &outputs_of(&[e]), &testgen::slot_of).unwrap();
        let (mut values, mut seed) = (xs[..6].to_vec(), vec![0.0; 6]);
        seed[wrt as usize] = 1.0;
        let (mut out, mut dout) = ([0.0], [0.0]);
        let mut s = tape.scratch();
        with_ctx(&tape, xs[6], Mode::Event, |ctx| {
            tape.eval_tangent(&mut s, &mut values, &mut seed, &mut out, &mut dout, ctx)
        })
        .unwrap();
        let exact = eval_reference(&g, d, &testgen::leaf(&xs), &testgen::user);
        prop_assume!(exact.is_finite() && dout[0].is_finite());
        prop_assert!(close(dout[0], exact, 1e-8), "tape {} vs diff {exact}", dout[0]);
    }

    /// Tangents of smooth random expressions, with a user function, against central
    /// differences of the tape itself.
    #[test]
    fn tangents_match_central_difference(
        prog in prop::collection::vec(op(), 1..25),
        xs in prop::array::uniform4(-1.5..1.5f64),
        dir in prop::array::uniform4(-1.0..1.0f64),
    ) {
        let mut g = ExprGraph::new();
        let e = *testgen::build(&mut g, &prog, true).last().unwrap();
        let y = g.var(VarId(1));
        let e = g.intern(Node::Call(1, vec![e, y]));
        let tape = Tape::compile(&g, &outputs_of(&[e]), &testgen::slot_of).unwrap();
        let mut s = tape.scratch();
        let mut at = |x: [f64; 4], t: [f64; 4]| {
            let (mut v, mut dv) = (x.to_vec(), t.to_vec());
            let (mut o, mut d) = ([0.0], [0.0]);
            with_ctx(&tape, 0.0, Mode::Event, |ctx| {
                tape.eval_tangent(&mut s, &mut v, &mut dv, &mut o, &mut d, ctx)
            })
            .unwrap();
            (o[0], d[0])
        };
        let (f, df) = at(xs, dir);
        prop_assume!(f.is_finite() && f.abs() < 1e6);
        let h = 1e-5;
        let shift = |k: f64| std::array::from_fn(|i| xs[i] + k * h * dir[i]);
        let fd = (at(shift(1.0), [0.0; 4]).0 - at(shift(-1.0), [0.0; 4]).0) / (2.0 * h);
        prop_assert!(close(df, fd, 1e-4), "tangent {df} vs difference {fd}");
    }
}

#[test]
fn relations_hold_between_events() {
    let mut g = ExprGraph::new();
    let x = g.var(VarId(0));
    let zero = g.constant(0.0);
    let (one, two) = (g.constant(1.0), g.constant(2.0));
    let c = g.compare(Relation::Gt, Crossing::Event, x, zero);
    let e = g.if_(c, one, two);
    let tape = Tape::compile(&g, &outputs_of(&[e]), &testgen::slot_of).unwrap();
    assert_eq!(tape.relations().len(), 1);
    assert_eq!((tape.relations()[0].node, tape.relations()[0].lhs), (c, x));
    let mut relations = [false];
    let (mut delay, mut call) = (|_, x, _| x, |_, _: &[f64]| 0.0);
    let mut run = |mode, xv: f64, relations: &mut [bool]| {
        let mut ctx = Ctx::new(0.0, mode, relations, &[], &mut delay, &mut call);
        let (mut out, mut cross) = ([0.0], [0.0]);
        let mut s = Scratch::default();
        tape.eval_crossings(&mut s, &mut [xv], &mut out, &mut cross, &mut ctx)
            .unwrap();
        (out[0], cross[0])
    };
    assert_eq!(run(Mode::Event, 1.0, &mut relations), (1.0, 1.0));
    assert!(relations[0]);
    // Between events the relation keeps its value although x < 0 now; the crossing
    // function tells the engine that it changed sign.
    assert_eq!(run(Mode::Continuous, -1.0, &mut relations), (1.0, -1.0));
    assert!(relations[0]);
    assert_eq!(run(Mode::Event, -1.0, &mut relations), (2.0, -1.0));
    assert!(!relations[0]);
}

#[test]
fn assignments_are_seen_by_later_steps() {
    let mut g = ExprGraph::new();
    let (x0, x1, x2) = (g.var(VarId(0)), g.var(VarId(1)), g.var(VarId(2)));
    let three = g.constant(3.0);
    let e = g.mul(x1, three); // read before and after x1 is assigned
    let two_x0 = g.add(x0, x0);
    let sum = g.add(e, x2);
    let steps = [
        Step::Output { index: 0, expr: e },
        Step::Assign {
            slot: 1,
            expr: two_x0,
        },
        Step::Output { index: 1, expr: e },
        Step::Assign { slot: 2, expr: e },
        Step::Output {
            index: 2,
            expr: sum,
        },
    ];
    let tape = Tape::compile(&g, &steps, &testgen::slot_of).unwrap();
    let mut values = [5.0, 1.0, 100.0];
    let mut out = [0.0; 3];
    let mut s = tape.scratch();
    with_ctx(&tape, 0.0, Mode::Continuous, |ctx| {
        tape.eval(&mut s, &mut values, &mut out, ctx)
    })
    .unwrap();
    assert_eq!(out, [3.0, 30.0, 60.0]);
    assert_eq!(values, [5.0, 10.0, 30.0]);
    let deps: Vec<Vec<u32>> = tape.dependencies().to_vec();
    assert_eq!(deps, vec![vec![1], vec![0], vec![0], vec![0], vec![0]]);
    // Tangents flow through assigned slots: d out2/d x0 = 2*3 + 2*3.
    let (mut t, mut dout) = ([1.0, 0.0, 0.0], [0.0; 3]);
    with_ctx(&tape, 0.0, Mode::Continuous, |ctx| {
        tape.eval_tangent(&mut s, &mut values, &mut t, &mut out, &mut dout, ctx)
    })
    .unwrap();
    assert_eq!(dout, [0.0, 6.0, 12.0]);
    assert_eq!(t, [1.0, 2.0, 6.0]);
}

#[test]
fn errors_instead_of_panics() {
    let mut g = ExprGraph::new();
    let x = g.var(VarId(0));
    let p = g.intern(Node::Pre(VarId(0)));
    let e = g.add(x, p);
    let only_vars = |n: &Node| matches!(n, Node::Var(v) if v.0 == 0).then_some(0);
    let err = Tape::compile(&g, &outputs_of(&[e]), &only_vars).unwrap_err();
    assert_eq!(err, TapeError::NoSlot(Node::Pre(VarId(0))));
    let missing = Tape::compile(&g, &outputs_of(&[ExprId(99)]), &only_vars).unwrap_err();
    assert_eq!(missing, TapeError::NoSuchExpr(ExprId(99)));
    let tape = Tape::compile(&g, &outputs_of(&[x, x]), &only_vars).unwrap();
    let mut s = tape.scratch();
    let r = with_ctx(&tape, 0.0, Mode::Event, |ctx| {
        tape.eval(&mut s, &mut [1.0], &mut [0.0], ctx)
    });
    assert_eq!(r.unwrap_err().what, "outputs");
}

#[test]
fn deep_chain_compiles_and_runs() {
    let mut g = ExprGraph::new();
    let x = g.var(VarId(0));
    let mut e = x;
    for _ in 0..100_000 {
        e = g.add(e, x);
    }
    let tape = Tape::compile(&g, &outputs_of(&[e]), &testgen::slot_of).unwrap();
    let mut out = [0.0];
    let mut s = tape.scratch();
    with_ctx(&tape, 0.0, Mode::Event, |ctx| {
        tape.eval(&mut s, &mut [1.0], &mut out, ctx)
    })
    .unwrap();
    assert_eq!(out[0], 100_001.0);
}

/// A generated system of about 1,000 nodes: 100 outputs of ~10 smooth operations each over
/// 20 inputs, from a fixed pseudo-random sequence; arithmetic only, or with one in six
/// operations a sine.
fn generated_system(g: &mut ExprGraph, sin: bool) -> Vec<ExprId> {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let vars: Vec<ExprId> = (0..20).map(|i| g.var(VarId(i))).collect();
    let mut outputs = Vec::new();
    while g.len() < 1_000 {
        let mut pool = vars.clone();
        for _ in 0..10 {
            let r = next();
            // Chained through the previous result, so every node is used.
            let (a, b) = (pool[pool.len() - 1], pool[(r >> 20) as usize % pool.len()]);
            let e = match (r >> 40) % 6 {
                0 if sin => g.fn1(super::node::Fn1::Sin, a),
                0 => g.add(a, b),
                1 => g.sub(a, b),
                2 | 3 => g.mul(a, b),
                4 => g.add(a, b),
                _ => g.div(a, b),
            };
            pool.push(e);
        }
        outputs.push(*pool.last().unwrap_or(&vars[0]));
    }
    outputs
}

#[test]
#[ignore = "measurement; run with --ignored --nocapture"]
fn measure_eval_speed() {
    measure(false);
    measure(true);
}

fn measure(sin: bool) {
    let mut g = ExprGraph::new();
    let outs = generated_system(&mut g, sin);
    let slot = |n: &Node| {
        if let Node::Var(v) = n {
            Some(v.0)
        } else {
            None
        }
    };
    let tape = Tape::compile(&g, &outputs_of(&outs), &slot).unwrap();
    let mut values: Vec<f64> = (0..20).map(|i| 0.5 + i as f64 * 0.1).collect();
    let (mut out, mut dout) = (vec![0.0; outs.len()], vec![0.0; outs.len()]);
    let mut t = vec![0.0; 20];
    t[3] = 1.0;
    let mut s = tape.scratch();
    // The best of several batches: the build machine is shared, so the minimum is the
    // least disturbed estimate.
    let best = |f: &mut dyn FnMut()| {
        let n = 2_000;
        (0..10)
            .map(|_| {
                let start = std::time::Instant::now();
                (0..n).for_each(|_| f());
                start.elapsed().as_nanos() as f64 / n as f64
            })
            .fold(f64::INFINITY, f64::min)
    };
    with_ctx(&tape, 0.0, Mode::Continuous, |ctx| {
        let ns = best(&mut || tape.eval(&mut s, &mut values, &mut out, ctx).unwrap());
        let nst = best(&mut || {
            tape.eval_tangent(&mut s, &mut values, &mut t, &mut out, &mut dout, ctx)
                .unwrap()
        });
        let k = tape.len() as f64;
        println!(
            "sin {sin}: graph {} nodes, tape {} instructions, {} outputs: eval {ns:.0} ns ({:.2} ns/instr), tangent {nst:.0} ns ({:.2} ns/instr)",
            g.len(),
            tape.len(),
            outs.len(),
            ns / k,
            nst / k
        );
    });
    let odd = out.iter().filter(|v| !v.is_normal()).count();
    println!("outputs not normal floats: {odd} of {}", out.len());
    std::hint::black_box(&out);
}
