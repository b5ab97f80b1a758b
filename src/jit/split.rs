//! Cutting a tape into pieces of bounded size, one native function each: Cranelift's
//! register allocation grows faster than linearly in a function's size (a tape of 1e5
//! instructions spent 30 % of its native-code time there), so a large tape is compiled as
//! several functions run one after the other. A register written in one piece and read in
//! a later one passes through memory (the spill array, one entry per such register, and
//! as many again for their tangents); storing and loading an f64 keeps its bits, so the
//! pieces compute exactly what one function computes. Reads the tape's program only.

use std::ops::Range;

use crate::symbolic::{Op, Program};

/// A register that never passes between pieces.
pub const LOCAL: u32 = u32::MAX;

/// How a tape's program is cut.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Split {
    /// The instructions of each piece, in order; together, the whole program.
    pub pieces: Vec<Range<usize>>,
    /// Per register, its index in the spill array, or [`LOCAL`].
    pub spill: Vec<u32>,
    /// The number of spilled registers.
    pub spilled: usize,
    /// Per register, its index in the program's constants, or [`LOCAL`]: found once per
    /// tape, so that a piece's function starts in time proportional to the piece, not to
    /// the tape (1,200 pieces of a tape of 10^6 registers spent most of their native-code
    /// time clearing per-register tables).
    pub constant: Vec<u32>,
}

/// Cuts `program` into pieces of about `max` instructions (at least one): a piece that has
/// reached `max` ends after its next store or output (few values are live there), at the
/// latest at `2 * max`.
pub fn split(program: &Program, max: usize) -> Split {
    let pieces = cut(program, max.max(1));
    let mut spill = vec![LOCAL; program.registers];
    let mut defined_in = vec![usize::MAX; program.registers];
    let mut spilled = 0;
    for (k, piece) in pieces.iter().enumerate() {
        for ins in &program.code[piece.clone()] {
            for r in reads(ins.op, program.call_args) {
                let i = r as usize;
                let other = defined_in
                    .get(i)
                    .is_some_and(|&d| d != usize::MAX && d != k);
                if other && spill[i] == LOCAL {
                    spill[i] = spilled as u32;
                    spilled += 1;
                }
            }
            if writes(ins.op)
                && let Some(d) = defined_in.get_mut(ins.dst as usize)
            {
                *d = k;
            }
        }
    }
    Split {
        pieces,
        spill,
        spilled,
        constant: constants(program),
    }
}

/// Per register, its index in `program.consts`, or [`LOCAL`] (constants naming no register
/// of the program are left out: reading such a register fails to compile).
fn constants(program: &Program) -> Vec<u32> {
    let mut constant = vec![LOCAL; program.registers];
    for (k, &(r, _)) in program.consts.iter().enumerate() {
        if let Some(c) = constant.get_mut(r as usize) {
            *c = k as u32;
        }
    }
    constant
}

fn cut(program: &Program, max: usize) -> Vec<Range<usize>> {
    let mut pieces = Vec::new();
    let mut start = 0;
    for (i, ins) in program.code.iter().enumerate() {
        let len = i + 1 - start;
        let boundary = matches!(ins.op, Op::Store(..) | Op::Out(..));
        if (len >= max && boundary) || len >= 2 * max {
            pieces.push(start..i + 1);
            start = i + 1;
        }
    }
    if start < program.code.len() || pieces.is_empty() {
        pieces.push(start..program.code.len());
    }
    pieces
}

/// Whether an instruction writes its destination register (stores and outputs write
/// only memory).
pub fn writes(op: Op) -> bool {
    !matches!(op, Op::Store(..) | Op::Out(..))
}

/// The registers an instruction reads.
pub fn reads(op: Op, call_args: &[u32]) -> Vec<u32> {
    match op {
        Op::Load(_) | Op::Time | Op::Initial | Op::Terminal | Op::Sample(_) => Vec::new(),
        Op::Neg(a) | Op::PowI(a, _) | Op::Not(a) | Op::F1(_, a) => vec![a],
        Op::Store(_, a) | Op::Out(_, a) => vec![a],
        Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) | Op::Pow(a, b) => {
            vec![a, b]
        }
        Op::Cmp(_, a, b) | Op::Event(_, _, a, b) | Op::And(a, b) | Op::Or(a, b) => vec![a, b],
        Op::F2(_, a, b) | Op::Delay(_, a, b) | Op::DelayInput(_, a, b) => vec![a, b],
        Op::If(c, a, b) => vec![c, a, b],
        Op::Call(_, start, len) => {
            let range = start as usize..(start + len) as usize;
            call_args
                .get(range)
                .map(<[u32]>::to_vec)
                .unwrap_or_default()
        }
    }
}
