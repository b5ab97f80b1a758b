//! Compiling expressions to a flat evaluation tape: one instruction per graph node over an
//! f64 register file, for the numeric engine to run many times. Reads the graph only; the
//! evaluation itself is in `tape_eval.rs`.
//!
//! Caching rule: a node is computed once and its register reused, until a slot it reads
//! (transitively) is assigned; a later use then recomputes it. The compiler tracks this
//! with an emission clock — a leaf is valid if it was loaded after its slot's last write,
//! an inner node if none of its operands was recomputed after it — so every step sees the
//! values the preceding assignments produced.

use std::collections::BTreeSet;

use rustc_hash::{FxHashMap as HashMap, FxHashSet};
use std::fmt;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use super::expr_graph::ExprGraph;
use super::node::{Crossing, ExprId, Fn1, Fn2, Node, Relation};
use super::tape_eval::{NativeSlot, NativeTape};

/// One step of a tape program, run in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// Evaluate `expr` and store it in input slot `slot`; later steps read the new value.
    Assign { slot: u32, expr: ExprId },
    /// Evaluate `expr` into `outputs[index]`.
    Output { index: u32, expr: ExprId },
}

/// A relation that generates events, with its zero-crossing function `lhs - rhs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RelationInfo {
    pub node: ExprId,
    pub relation: Relation,
    pub lhs: ExprId,
    pub rhs: ExprId,
}

/// A `sample(start, interval)` node; its value at run time is `Ctx::samples[k]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SampleInfo {
    pub node: ExprId,
    pub start: ExprId,
    pub interval: ExprId,
}

/// A `delay(expr, delayTime, delayMax)` node; its value comes from `Ctx::delay(k, ..)`.
/// `max_delay` is not evaluated by the tape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DelayInfo {
    pub node: ExprId,
    pub expr: ExprId,
    pub delay_time: ExprId,
    pub max_delay: ExprId,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TapeError {
    /// A leaf (`Var`, `Param`, `Der`, `Pre`) the slot mapping has no slot for.
    NoSlot(Node),
    /// A step names an expression id not in the graph.
    NoSuchExpr(ExprId),
}

impl fmt::Display for TapeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TapeError::NoSlot(n) => write!(f, "no input slot for {n:?}"),
            TapeError::NoSuchExpr(e) => write!(f, "expression {} is not in the graph", e.0),
        }
    }
}

/// Register operands; `k` indices refer to the relation/sample/delay lists. Public for
/// the native backend (`jit`), which compiles the same instructions.
#[derive(Clone, Copy, Debug)]
pub enum Op {
    Load(u32),
    Time,
    Initial,
    Terminal,
    Sample(u32),
    Neg(u32),
    Add(u32, u32),
    Sub(u32, u32),
    Mul(u32, u32),
    Div(u32, u32),
    Pow(u32, u32),
    PowI(u32, i32),
    Cmp(Relation, u32, u32),
    Event(Relation, u32, u32, u32),
    And(u32, u32),
    Or(u32, u32),
    Not(u32),
    If(u32, u32, u32),
    F1(Fn1, u32),
    F2(Fn2, u32, u32),
    Delay(u32, u32, u32),
    /// Delay `k`'s input (and delay time) once more, at the end of the tape: read at the
    /// delay, the input may still lack values that later steps of the tape compute.
    DelayInput(u32, u32, u32),
    /// Function index, start and length of its argument registers in `call_args`.
    Call(u32, u32, u32),
    Store(u32, u32),
    Out(u32, u32),
}

#[derive(Clone, Copy, Debug)]
pub struct Instr {
    pub dst: u32,
    pub op: Op,
}

/// A tape's program as the native backend reads it ([`Tape::program`]).
pub struct Program<'a> {
    pub code: &'a [Instr],
    pub call_args: &'a [u32],
    /// Registers holding constants, with their values.
    pub consts: &'a [(u32, f64)],
    pub registers: usize,
}

/// A compiled set of steps. Evaluate with [`Tape::eval`] / [`Tape::eval_tangent`].
#[derive(Clone, Debug)]
pub struct Tape {
    pub(super) id: u64,
    pub(super) code: Vec<Instr>,
    pub(super) call_args: Vec<u32>,
    pub(super) consts: Vec<(u32, f64)>,
    pub(super) n_regs: usize,
    pub(super) n_slots: usize,
    pub(super) n_outputs: usize,
    relations: Vec<RelationInfo>,
    samples: Vec<SampleInfo>,
    delays: Vec<DelayInfo>,
    deps: Vec<Vec<u32>>,
    /// Native code for this tape (the `jit` backend): when filled, evaluation runs it.
    pub(super) native: NativeSlot,
}

static NEXT_TAPE: AtomicU64 = AtomicU64::new(1);

impl Tape {
    /// Compiles `steps`. `slot_of` maps each `Var`, `Param`, `Der` and `Pre` leaf to its
    /// input slot.
    pub fn compile(
        g: &ExprGraph,
        steps: &[Step],
        slot_of: &dyn Fn(&Node) -> Option<u32>,
    ) -> Result<Tape, TapeError> {
        let mut c = Compiler::new(g, slot_of);
        for step in steps {
            c.step(*step)?;
        }
        c.finish()
    }

    /// Relations that generate events, by relation index.
    pub fn relations(&self) -> &[RelationInfo] {
        &self.relations
    }

    pub fn samples(&self) -> &[SampleInfo] {
        &self.samples
    }

    pub fn delays(&self) -> &[DelayInfo] {
        &self.delays
    }

    /// For each step, in order, the input slots its value depends on, ascending: slots
    /// read directly, and through slots assigned by earlier steps, the inputs of those.
    /// Conservative: piecewise-constant and delayed dependencies are included.
    pub fn dependencies(&self) -> &[Vec<u32>] {
        &self.deps
    }

    /// Number of instructions, for diagnostics and measurements.
    pub fn len(&self) -> usize {
        self.code.len()
    }

    pub fn is_empty(&self) -> bool {
        self.code.is_empty()
    }

    /// Sizes the `values` and `outputs` arrays need.
    pub fn slots(&self) -> usize {
        self.n_slots
    }

    pub fn outputs(&self) -> usize {
        self.n_outputs
    }

    /// The program, for the native backend: instructions, the argument registers of
    /// calls, the constant registers with their values, and the number of registers.
    pub fn program(&self) -> Program<'_> {
        Program {
            code: &self.code,
            call_args: &self.call_args,
            consts: &self.consts,
            registers: self.n_regs,
        }
    }

    /// Identifies the tape across clones (a compiled model copied per sweep point).
    pub fn id(&self) -> u64 {
        self.id
    }

    /// Runs `native` in place of the interpreter from now on (`None`: the interpreter),
    /// in a slot of its own (the clones keep theirs).
    pub fn set_native(&mut self, native: Option<Arc<dyn NativeTape>>) {
        self.native = NativeSlot::new(native);
    }

    pub fn is_native(&self) -> bool {
        self.native.get().is_some()
    }

    /// The slot the native code is run from, shared with the tape's clones: filled later
    /// (from another thread), it switches them all to the native code.
    pub fn native_slot(&self) -> &NativeSlot {
        &self.native
    }
}

/// The operands a node's value depends on at run time: a sample's value comes from the
/// engine and a delay's maximum is only for the engine's history buffer.
fn tape_operands(node: &Node) -> Vec<ExprId> {
    match node {
        Node::Sample(..) => Vec::new(),
        Node::Delay(x, t, _) => vec![*x, *t],
        _ => node.operands(),
    }
}

struct Compiler<'a> {
    g: &'a ExprGraph,
    slot_of: &'a dyn Fn(&Node) -> Option<u32>,
    reg: HashMap<ExprId, u32>,
    /// Emission time of each computed node (constants: 0, never recomputed).
    emitted: HashMap<ExprId, u64>,
    last_write: HashMap<u32, u64>,
    clock: u64,
    slot_deps: HashMap<u32, BTreeSet<u32>>,
    relation_of: HashMap<ExprId, u32>,
    sample_of: HashMap<ExprId, u32>,
    delay_of: HashMap<ExprId, u32>,
    tape: Tape,
}

impl<'a> Compiler<'a> {
    fn new(g: &'a ExprGraph, slot_of: &'a dyn Fn(&Node) -> Option<u32>) -> Compiler<'a> {
        let tape = Tape {
            id: NEXT_TAPE.fetch_add(1, Ordering::Relaxed),
            code: Vec::new(),
            call_args: Vec::new(),
            consts: Vec::new(),
            n_regs: 0,
            n_slots: 0,
            n_outputs: 0,
            relations: Vec::new(),
            samples: Vec::new(),
            delays: Vec::new(),
            deps: Vec::new(),
            native: NativeSlot::default(),
        };
        Compiler {
            g,
            slot_of,
            reg: HashMap::default(),
            emitted: HashMap::default(),
            last_write: HashMap::default(),
            clock: 0,
            slot_deps: HashMap::default(),
            relation_of: HashMap::default(),
            sample_of: HashMap::default(),
            delay_of: HashMap::default(),
            tape,
        }
    }

    fn finish(mut self) -> Result<Tape, TapeError> {
        self.delay_inputs()?;
        let mut tape = self.tape;
        tape.n_regs = self.reg.len() + tape.delays.len();
        Ok(tape)
    }

    /// Every delay's input read again after the last step, so that the engine records the
    /// input of the values the whole tape computed (and, along time, its tangent). Their
    /// destination registers follow every expression's register.
    fn delay_inputs(&mut self) -> Result<(), TapeError> {
        let delays = self.tape.delays.clone();
        let mut reads = Vec::new();
        for (k, d) in delays.iter().enumerate() {
            let mut deps = BTreeSet::new();
            for root in [d.expr, d.delay_time] {
                for id in self.order(root) {
                    self.node(id, &mut deps)?;
                }
            }
            reads.push((k as u32, self.reg[&d.expr], self.reg[&d.delay_time]));
        }
        let base = self.reg.len() as u32;
        for (i, (k, rx, rt)) in reads.into_iter().enumerate() {
            self.tape.code.push(Instr {
                dst: base + i as u32,
                op: Op::DelayInput(k, rx, rt),
            });
        }
        Ok(())
    }

    fn step(&mut self, step: Step) -> Result<(), TapeError> {
        let (Step::Assign { expr, .. } | Step::Output { expr, .. }) = step;
        if expr.0 as usize >= self.g.len() {
            return Err(TapeError::NoSuchExpr(expr));
        }
        let order = self.order(expr);
        let mut deps = BTreeSet::new();
        for &id in &order {
            self.node(id, &mut deps)?;
        }
        let src = self.reg[&expr];
        self.clock += 1;
        let op = match step {
            Step::Assign { slot, .. } => {
                self.last_write.insert(slot, self.clock);
                self.slot_deps.insert(slot, deps.clone());
                self.tape.n_slots = self.tape.n_slots.max(slot as usize + 1);
                Op::Store(slot, src)
            }
            Step::Output { index, .. } => {
                self.tape.n_outputs = self.tape.n_outputs.max(index as usize + 1);
                Op::Out(index, src)
            }
        };
        self.tape.code.push(Instr { dst: 0, op });
        self.tape.deps.push(deps.into_iter().collect());
        Ok(())
    }

    /// The nodes the step needs at run time, ascending (topological).
    fn order(&self, root: ExprId) -> Vec<ExprId> {
        let mut seen = FxHashSet::default();
        let mut stack = vec![root];
        let mut out = Vec::new();
        while let Some(id) = stack.pop() {
            if seen.insert(id) {
                out.push(id);
                stack.extend(tape_operands(self.g.node(id)));
            }
        }
        out.sort_unstable();
        out
    }

    /// Makes sure `id` has a valid register, emitting its instruction if it has none or its
    /// cached value is stale; records the input slots it reads in `deps`.
    fn node(&mut self, id: ExprId, deps: &mut BTreeSet<u32>) -> Result<(), TapeError> {
        let g = self.g;
        let node = g.node(id);
        if let Node::Const(c) = node {
            if !self.reg.contains_key(&id) {
                let r = self.reg.len() as u32;
                self.reg.insert(id, r);
                self.emitted.insert(id, 0);
                self.tape.consts.push((r, c.value()));
            }
            return Ok(());
        }
        let slot = match node {
            Node::Var(_) | Node::Param(_) | Node::Der(_) | Node::Pre(_) => {
                let s = (self.slot_of)(node).ok_or_else(|| TapeError::NoSlot(node.clone()))?;
                match self.slot_deps.get(&s) {
                    Some(d) => deps.extend(d.iter().copied()),
                    None => {
                        deps.insert(s);
                    }
                }
                Some(s)
            }
            _ => None,
        };
        if self.valid(id, node, slot) {
            return Ok(());
        }
        let op = self.op(id, node, slot);
        let next = self.reg.len() as u32;
        let dst = *self.reg.entry(id).or_insert(next);
        self.clock += 1;
        self.emitted.insert(id, self.clock);
        if let Some(s) = slot {
            self.tape.n_slots = self.tape.n_slots.max(s as usize + 1);
        }
        self.tape.code.push(Instr { dst, op });
        Ok(())
    }

    fn valid(&self, id: ExprId, node: &Node, slot: Option<u32>) -> bool {
        let Some(&t) = self.emitted.get(&id) else {
            return false;
        };
        match slot {
            Some(s) => self.last_write.get(&s).is_none_or(|&w| w < t),
            None => tape_operands(node)
                .iter()
                .all(|o| self.emitted.get(o).is_some_and(|&to| to < t)),
        }
    }

    /// The instruction for `node`; its operands already have registers.
    fn op(&mut self, id: ExprId, node: &Node, slot: Option<u32>) -> Op {
        let r = |e: &ExprId| self.reg[e];
        match node {
            Node::Var(_) | Node::Param(_) | Node::Der(_) | Node::Pre(_) => {
                Op::Load(slot.unwrap_or(0))
            }
            // Constants live in preloaded registers and never get here.
            Node::Const(_) | Node::Time => Op::Time,
            Node::Initial => Op::Initial,
            Node::Terminal => Op::Terminal,
            Node::Neg(a) => Op::Neg(r(a)),
            Node::Add(a, b) => Op::Add(r(a), r(b)),
            Node::Sub(a, b) => Op::Sub(r(a), r(b)),
            Node::Mul(a, b) => Op::Mul(r(a), r(b)),
            Node::Div(a, b) => Op::Div(r(a), r(b)),
            Node::Pow(a, b) => match self.g.as_const(*b) {
                Some(n) if n == n.trunc() && n.abs() <= 16.0 => Op::PowI(r(a), n as i32),
                _ => Op::Pow(r(a), r(b)),
            },
            Node::Compare(rel, Crossing::NoEvent, a, b) => Op::Cmp(*rel, r(a), r(b)),
            Node::Compare(rel, Crossing::Event, a, b) => {
                let (ra, rb) = (r(a), r(b));
                let k = self.relation(id, *rel, *a, *b);
                Op::Event(*rel, k, ra, rb)
            }
            Node::And(a, b) => Op::And(r(a), r(b)),
            Node::Or(a, b) => Op::Or(r(a), r(b)),
            Node::Not(a) => Op::Not(r(a)),
            Node::If(c, a, b) => Op::If(r(c), r(a), r(b)),
            Node::Fn1(f, a) => Op::F1(*f, r(a)),
            Node::Fn2(f, a, b) => Op::F2(*f, r(a), r(b)),
            Node::Delay(x, t, m) => {
                let (rx, rt) = (r(x), r(t));
                Op::Delay(self.delay(id, *x, *t, *m), rx, rt)
            }
            Node::Sample(s, i) => Op::Sample(self.sample(id, *s, *i)),
            Node::Call(f, args) => {
                let start = self.tape.call_args.len() as u32;
                let regs: Vec<u32> = args.iter().map(|a| self.reg[a]).collect();
                self.tape.call_args.extend(regs);
                Op::Call(*f, start, args.len() as u32)
            }
        }
    }

    fn relation(&mut self, id: ExprId, relation: Relation, lhs: ExprId, rhs: ExprId) -> u32 {
        let list = &mut self.tape.relations;
        *self.relation_of.entry(id).or_insert_with(|| {
            list.push(RelationInfo {
                node: id,
                relation,
                lhs,
                rhs,
            });
            list.len() as u32 - 1
        })
    }

    fn sample(&mut self, id: ExprId, start: ExprId, interval: ExprId) -> u32 {
        let list = &mut self.tape.samples;
        *self.sample_of.entry(id).or_insert_with(|| {
            list.push(SampleInfo {
                node: id,
                start,
                interval,
            });
            list.len() as u32 - 1
        })
    }

    fn delay(&mut self, id: ExprId, expr: ExprId, delay_time: ExprId, max: ExprId) -> u32 {
        let list = &mut self.tape.delays;
        *self.delay_of.entry(id).or_insert_with(|| {
            list.push(DelayInfo {
                node: id,
                expr,
                delay_time,
                max_delay: max,
            });
            list.len() as u32 - 1
        })
    }
}
