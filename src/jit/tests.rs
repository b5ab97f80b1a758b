//! The native code against its oracle, the tape interpreter, on random programs over every
//! node kind (relations with and without events, logic, `if`, piecewise and transcendental
//! functions, delays, samples, user calls, assignments that invalidate cached registers):
//! values, outputs, crossing functions, relation states and tangents, bit for bit (NaNs
//! compared as NaN, see [`bits`]); and the same with the tape cut into pieces of a few
//! instructions (`split`), whose registers pass between pieces through memory. Test
//! builds only.

use std::sync::Arc;

use proptest::prelude::*;

use super::native::{Threads, compile_tapes_with};
use super::split::{LOCAL, split};
use super::{compile_tapes, compile_tapes_cut};
use crate::symbolic::testgen::{self, NVARS, op};
use crate::symbolic::{Ctx, ExprGraph, ExprId, Mode, NativeTape, Step, Tape};

/// Every node an output, and every fifth one assigned to a variable's slot instead, so
/// later steps see the new value (and recompute what read the old one).
fn steps_of(ids: &[ExprId]) -> Vec<Step> {
    let step = |(i, e): (usize, &ExprId)| match i % 5 {
        4 => Step::Assign {
            slot: (i as u32 / 5) % NVARS,
            expr: *e,
        },
        _ => Step::Output {
            index: i as u32,
            expr: *e,
        },
    };
    ids.iter().enumerate().map(step).collect()
}

/// What one evaluation left behind.
#[derive(Debug, PartialEq)]
struct Result {
    values: Vec<u64>,
    outputs: Vec<u64>,
    crossings: Vec<u64>,
    relations: Vec<bool>,
}

/// The bits of each value, every NaN as one: IEEE 754 leaves which NaN operand a binary
/// operation propagates (and so the sign of a NaN result) to the hardware's operand order,
/// which the two compilers' register allocations choose differently. Results still print
/// the same (`NaN`).
fn bits(x: &[f64]) -> Vec<u64> {
    let canonical = |v: &f64| if v.is_nan() { f64::NAN } else { *v };
    x.iter().map(|v| canonical(v).to_bits()).collect()
}

/// Evaluates `tape` (with `tangents`: forward mode along them) in `mode`; delays return
/// their input scaled, calls `testgen::user`, samples alternate.
fn run(tape: &Tape, xs: &[f64], mode: Mode, held: bool, tangents: Option<&[f64]>) -> Result {
    let n = tape.relations().len();
    let mut relations: Vec<bool> = (0..n).map(|k| held && k % 2 == 0).collect();
    let samples: Vec<bool> = (0..tape.samples().len()).map(|k| k % 2 == 0).collect();
    let bands = vec![1e-9; n];
    let mut delay = |k: u32, x: f64, t: f64| 0.5 * x + t * k as f64;
    let mut call = |k: u32, a: &[f64]| testgen::user(k, a);
    let mut slope = |k: u32, dx: f64, t: f64, dt: f64| dx * (1.0 - dt) + t * k as f64;
    let mut ctx = Ctx {
        time: xs[6],
        mode,
        relations: &mut relations,
        samples: &samples,
        bands: &bands,
        initial: held,
        terminal: !held,
        delay: &mut delay,
        call: &mut call,
        delay_slope: if held { Some(&mut slope) } else { None },
    };
    let mut values = xs[..6].to_vec();
    let mut outputs = vec![0.0; tape.outputs()];
    let mut crossings = vec![0.0; n];
    let mut s = tape.scratch();
    match tangents {
        Some(seed) => {
            let mut t = seed.to_vec();
            let mut dout = vec![0.0; tape.outputs()];
            tape.eval_tangent(
                &mut s,
                &mut values,
                &mut t,
                &mut outputs,
                &mut dout,
                &mut ctx,
            )
            .unwrap();
            values.extend(t);
            outputs.extend(dout);
        }
        None => tape
            .eval_crossings(&mut s, &mut values, &mut outputs, &mut crossings, &mut ctx)
            .unwrap(),
    }
    Result {
        values: bits(&values),
        outputs: bits(&outputs),
        crossings: bits(&crossings),
        relations,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn native_code_computes_the_interpreters_bits(
        prog in prop::collection::vec(op(), 1..60),
        xs in prop::array::uniform7(-2.0..2.0f64),
        seed in prop::array::uniform6(-1.0..1.0f64),
        smooth in any::<bool>(),
        piece in 1..8usize,
    ) {
        let mut g = ExprGraph::new();
        let ids = testgen::build(&mut g, &prog, smooth);
        let tape = Tape::compile(&g, &steps_of(&ids), &testgen::slot_of).unwrap();
        let code = compile_tapes(&[&tape]).unwrap().remove(0).unwrap();
        let mut native = tape.clone();
        native.set_native(Some(code as Arc<dyn NativeTape>));
        let cut = compile_tapes_cut(&[&tape], piece).unwrap().remove(0).unwrap();
        let mut pieces = tape.clone();
        pieces.set_native(Some(cut as Arc<dyn NativeTape>));
        for (mode, held, tangents) in [
            (Mode::Event, false, None),
            (Mode::Continuous, true, None),
            (Mode::Continuous, false, Some(&seed[..])),
            (Mode::Continuous, true, Some(&seed[..])),
        ] {
            let want = run(&tape, &xs, mode, held, tangents);
            let got = run(&native, &xs, mode, held, tangents);
            prop_assert_eq!(&got, &want, "{:?} held {} tangents {:?}", mode, held, tangents);
            let cut = run(&pieces, &xs, mode, held, tangents);
            prop_assert_eq!(cut, want, "pieces of {} {:?} held {}", piece, mode, held);
        }
    }
}

/// A tape with no instructions at all compiles and runs (the discrete tape of a model
/// without discrete parts).
#[test]
fn an_empty_tape_runs_natively() {
    let g = ExprGraph::new();
    let tape = Tape::compile(&g, &[], &testgen::slot_of).unwrap();
    let code = compile_tapes(&[&tape]).unwrap().remove(0).unwrap();
    let mut native = tape.clone();
    native.set_native(Some(code as Arc<dyn NativeTape>));
    let xs = [0.0; 7];
    assert_eq!(
        run(&native, &xs, Mode::Event, false, None),
        run(&tape, &xs, Mode::Event, false, None)
    );
}

/// A tape cut into pieces of at most `max` instructions (twice that to reach a store):
/// the pieces cover the program in order, and exactly the registers read in a piece after
/// another piece wrote them get a place in the spill array, numbered densely.
#[test]
fn a_tape_is_cut_into_bounded_pieces_sharing_only_what_crosses() {
    let pick = |i: u16| ((i * 7) as u8, i, i / 2, i / 3, 0.5);
    let prog: Vec<testgen::Op> = (0..40).map(pick).collect();
    let mut g = ExprGraph::new();
    let ids = testgen::build(&mut g, &prog, true);
    let tape = Tape::compile(&g, &steps_of(&ids), &testgen::slot_of).unwrap();
    let program = tape.program();
    let s = split(&program, 5);
    assert!(s.pieces.len() > 3, "{:?}", s.pieces);
    let mut next = 0;
    for p in &s.pieces {
        assert_eq!(p.start, next);
        assert!(!p.is_empty() && p.len() <= 10, "{p:?}");
        next = p.end;
    }
    assert_eq!(next, program.code.len());
    let mut numbers: Vec<u32> = s.spill.iter().copied().filter(|&k| k != LOCAL).collect();
    numbers.sort_unstable();
    assert_eq!(numbers, (0..s.spilled as u32).collect::<Vec<_>>());
    assert!(s.spilled > 0);
}

/// Compiled one function after another (the background compile's way), a tape gives the
/// bits it gives compiled in parallel; asked to stop, the compile stops before its first
/// function. Filled later, a tape's slot switches its clones to the native code too.
#[test]
fn a_sequential_compile_gives_the_same_code_and_stops_when_asked() {
    let prog: Vec<testgen::Op> = (0..30u16)
        .map(|i| ((i * 5) as u8, i, i / 2, i / 3, 0.5))
        .collect();
    let mut g = ExprGraph::new();
    let ids = testgen::build(&mut g, &prog, true);
    let tape = Tape::compile(&g, &steps_of(&ids), &testgen::slot_of).unwrap();
    let go = || false;
    let one = compile_tapes_with(&[&tape], 4, Threads::One(&go))
        .unwrap()
        .remove(0)
        .unwrap();
    let stop = || true;
    let stopped = compile_tapes_with(&[&tape], 4, Threads::One(&stop));
    assert!(stopped.is_err());
    let clone = tape.clone();
    assert!(!clone.is_native());
    let slot = tape.native_slot().downgrade();
    assert!(slot.fill(one as Arc<dyn NativeTape>));
    assert!(clone.is_native() && tape.is_native());
    let xs = [0.3, -0.7, 1.1, 0.0, 2.0, -1.5, 0.25];
    let mut interpreted = tape.clone();
    interpreted.set_native(None);
    for mode in [Mode::Event, Mode::Continuous] {
        assert_eq!(
            run(&clone, &xs, mode, false, None),
            run(&interpreted, &xs, mode, false, None)
        );
    }
    drop((tape, clone));
    assert!(slot.is_dropped());
}
