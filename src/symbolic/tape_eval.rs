//! Evaluating a compiled [`Tape`]: values, zero-crossing functions and forward-mode
//! tangents. Reads the tape; writes only the caller's arrays, the scratch registers and the
//! relation states in the context.
//!
//! Both branches of an `if` are evaluated (the tape has no jumps); the result selects one.
//! So a delay or user function in an unselected branch is still called.

use std::f64::consts::LN_10;
use std::sync::atomic::{AtomicBool, Ordering as AtomicOrdering};
use std::sync::{Arc, OnceLock, Weak};

use super::expr_graph::{apply_fn1, apply_fn2, relation_holds};
use super::node::Relation;
use super::node::{Fn1, Fn2};
use super::tape::{Op, Tape};

/// Whether relations are held (between events) or recomputed (at an event).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Event relations read their value from `Ctx::relations` (Modelica spec 8.5: relations
    /// keep their value between events; the engine watches the crossing functions instead).
    Continuous,
    /// Event relations are computed and their values written to `Ctx::relations`.
    Event,
}

/// The zero-crossing function of a relation with hysteresis, in the orientation of
/// `d = lhs - rhs` (so that relations on time keep their slope): zero where the relation
/// switches from its value `held`, `band` past the exact switching point. A relation that
/// holds stops holding only when violated by more than `band`, one that does not hold
/// starts only when it holds by more than `band` (as OpenModelica and Dymola do). Without
/// it, a state resting on a switching surface (a pressure held at the cracking pressure of
/// a check valve, a velocity left at -4e-17 by rounding after `reinit(v, 0)`) switches the
/// relation back and forth on rounding noise alone. At events relations are exact: the
/// event is located where the relation holds by `band`, so the exact value agrees.
pub fn crossing(rel: Relation, d: f64, band: f64, held: bool) -> f64 {
    let rising = matches!(rel, Relation::Gt | Relation::Ge);
    // switching up (to true) for `>` means d = +band, down means d = -band; mirrored for `<`
    match (rising, held) {
        (true, false) | (false, true) => d - band,
        (true, true) | (false, false) => d + band,
    }
}

/// What an evaluation needs besides the input slots. Built with [`Ctx::new`].
pub struct Ctx<'a> {
    pub time: f64,
    pub mode: Mode,
    /// One per [`Tape::relations`] entry.
    pub relations: &'a mut [bool],
    /// One per [`Tape::samples`] entry: true only at the sample's instants.
    pub samples: &'a [bool],
    /// Per relation (or empty: none): the hysteresis band relative to the operands'
    /// magnitude. See [`crossing`].
    pub bands: &'a [f64],
    pub initial: bool,
    pub terminal: bool,
    /// `(delay index, current input, delay time) -> delayed value`; the engine keeps history.
    pub delay: Delay<'a>,
    /// `(function index, arguments) -> result` for user functions.
    pub call: Call<'a>,
    /// Set for a tangent along time (the seed of the states is their derivative): `time`
    /// has tangent 1 and a delay's tangent is the slope of its history,
    /// `(delay index, input tangent, delay time, delay time tangent) -> output tangent`.
    /// `None` for tangents along the states only (Jacobians).
    pub delay_slope: Option<DelaySlope<'a>>,
}

/// A user-function call: `(function index, arguments) -> result`.
pub type Call<'a> = &'a mut dyn FnMut(u32, &[f64]) -> f64;
/// A delay: `(delay index, current input, delay time) -> delayed value`.
pub type Delay<'a> = &'a mut dyn FnMut(u32, f64, f64) -> f64;
/// A delay's slope along time: `(delay index, input tangent, delay time, delay time
/// tangent) -> output tangent`.
pub type DelaySlope<'a> = &'a mut dyn FnMut(u32, f64, f64, f64) -> f64;

/// The one way to build a [`Ctx`]: [`Ctx::new`] and the `with_` steps for what differs.
impl<'a> Ctx<'a> {
    /// A context at `time` in `mode`: neither initial nor terminal, relations exact (no
    /// hysteresis bands), tangents along the states only.
    pub fn new(
        time: f64,
        mode: Mode,
        relations: &'a mut [bool],
        samples: &'a [bool],
        delay: Delay<'a>,
        call: Call<'a>,
    ) -> Ctx<'a> {
        Ctx {
            time,
            mode,
            relations,
            samples,
            bands: &[],
            initial: false,
            terminal: false,
            delay,
            call,
            delay_slope: None,
        }
    }

    /// During initialization (`initial()` true) and/or at the terminal step.
    pub fn with_phase(mut self, initial: bool, terminal: bool) -> Ctx<'a> {
        self.initial = initial;
        self.terminal = terminal;
        self
    }

    /// The hysteresis bands of the relations (see [`crossing`]).
    pub fn with_bands(mut self, bands: &'a [f64]) -> Ctx<'a> {
        self.bands = bands;
        self
    }

    /// Tangents along time, with the delays' slopes from `slope` (`None`: along the states).
    pub fn with_delay_slope(mut self, slope: Option<DelaySlope<'a>>) -> Ctx<'a> {
        self.delay_slope = slope;
        self
    }
}

/// Native code for one tape (the `jit` backend), run by [`Tape::eval`] and its siblings
/// in place of the interpreter, over the same arrays (their sizes already checked) and
/// with the same results.
pub trait NativeTape: Send + Sync + std::fmt::Debug {
    fn eval(
        &self,
        values: &mut [f64],
        outputs: &mut [f64],
        crossings: Option<&mut [f64]>,
        ctx: &mut Ctx,
    );
    fn eval_tangent(
        &self,
        values: &mut [f64],
        tangents: &mut [f64],
        outputs: &mut [f64],
        output_tangents: &mut [f64],
        ctx: &mut Ctx,
    );
}

/// A tape's native code: shared by the tape and its clones, filled at most once, possibly
/// by another thread while the tape runs (`jit`'s background compile). Each evaluation
/// reads it once, so it runs wholly native or wholly interpreted.
#[derive(Clone, Debug, Default)]
pub struct NativeSlot(Arc<SlotState>);

#[derive(Debug, Default)]
struct SlotState {
    code: OnceLock<Arc<dyn NativeTape>>,
    /// A background compile for this slot has been started.
    requested: AtomicBool,
}

/// A slot seen from a compile that must not keep it alive.
#[derive(Clone, Debug)]
pub struct WeakSlot(Weak<SlotState>);

impl NativeSlot {
    /// A new slot holding `code`, or empty.
    pub fn new(code: Option<Arc<dyn NativeTape>>) -> NativeSlot {
        let slot = NativeSlot::default();
        if let Some(code) = code {
            let _ = slot.0.code.set(code);
        }
        slot
    }

    pub fn get(&self) -> Option<&Arc<dyn NativeTape>> {
        self.0.code.get()
    }

    /// Marks a compile for this slot as started: false if one already was.
    pub fn request(&self) -> bool {
        !self.0.requested.swap(true, AtomicOrdering::AcqRel)
    }

    pub fn downgrade(&self) -> WeakSlot {
        WeakSlot(Arc::downgrade(&self.0))
    }
}

impl WeakSlot {
    /// Fills the slot if a tape still holds it and it is empty: whether it did.
    pub fn fill(&self, code: Arc<dyn NativeTape>) -> bool {
        (self.0.upgrade()).is_some_and(|slot| slot.code.set(code).is_ok())
    }

    /// Every tape holding the slot has been dropped.
    pub fn is_dropped(&self) -> bool {
        self.0.strong_count() == 0
    }
}

/// Register storage for evaluating a tape, reused across evaluations so that evaluating
/// allocates nothing. Made for one tape; given another, it reinitialises itself.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    tape: u64,
    regs: Vec<f64>,
    dregs: Vec<f64>,
    args: Vec<f64>,
}

/// An array passed to an evaluation is shorter than the tape needs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EvalError {
    pub what: &'static str,
    pub needed: usize,
    pub got: usize,
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let EvalError { what, needed, got } = self;
        write!(f, "{what} has {got} entries, the tape needs {needed}")
    }
}

fn need(what: &'static str, needed: usize, got: usize) -> Result<(), EvalError> {
    if got < needed {
        Err(EvalError { what, needed, got })
    } else {
        Ok(())
    }
}

fn b2f(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

impl Tape {
    pub fn scratch(&self) -> Scratch {
        let mut s = Scratch::default();
        self.prepare(&mut s);
        s
    }

    fn prepare(&self, s: &mut Scratch) {
        if s.tape == self.id {
            return;
        }
        s.tape = self.id;
        s.regs = vec![0.0; self.n_regs];
        s.dregs = vec![0.0; self.n_regs];
        for &(r, v) in &self.consts {
            s.regs[r as usize] = v;
        }
    }

    fn check(&self, values: usize, outputs: usize, ctx: &Ctx) -> Result<(), EvalError> {
        need("values", self.n_slots, values)?;
        need("outputs", self.n_outputs, outputs)?;
        need("relations", self.relations().len(), ctx.relations.len())?;
        need("samples", self.samples().len(), ctx.samples.len())
    }

    /// Runs the steps: assigned slots in `values` are overwritten, outputs written.
    pub fn eval(
        &self,
        s: &mut Scratch,
        values: &mut [f64],
        outputs: &mut [f64],
        ctx: &mut Ctx,
    ) -> Result<(), EvalError> {
        self.check(values.len(), outputs.len(), ctx)?;
        if let Some(native) = self.native.get() {
            native.eval(values, outputs, None, ctx);
            return Ok(());
        }
        self.prepare(s);
        self.run(s, values, outputs, None, ctx);
        Ok(())
    }

    /// As [`Tape::eval`], and writes the zero-crossing function `lhs - rhs` of every event
    /// relation to `crossings` (by relation index; a relation the steps do not reach keeps
    /// its old entry).
    pub fn eval_crossings(
        &self,
        s: &mut Scratch,
        values: &mut [f64],
        outputs: &mut [f64],
        crossings: &mut [f64],
        ctx: &mut Ctx,
    ) -> Result<(), EvalError> {
        self.check(values.len(), outputs.len(), ctx)?;
        need("crossings", self.relations().len(), crossings.len())?;
        if let Some(native) = self.native.get() {
            native.eval(values, outputs, Some(crossings), ctx);
            return Ok(());
        }
        self.prepare(s);
        self.run(s, values, outputs, Some(crossings), ctx);
        Ok(())
    }

    fn run(
        &self,
        s: &mut Scratch,
        values: &mut [f64],
        outputs: &mut [f64],
        mut crossings: Option<&mut [f64]>,
        ctx: &mut Ctx,
    ) {
        let Scratch { regs, args, .. } = s;
        for ins in &self.code {
            let v = match ins.op {
                Op::Store(slot, src) => {
                    values[slot as usize] = regs[src as usize];
                    continue;
                }
                Op::Out(i, src) => {
                    outputs[i as usize] = regs[src as usize];
                    continue;
                }
                op => self.value(op, regs, values, args, crossings.as_deref_mut(), ctx),
            };
            regs[ins.dst as usize] = v;
        }
    }

    /// The value of one instruction other than a store or output.
    #[inline(always)]
    fn value(
        &self,
        op: Op,
        r: &[f64],
        values: &[f64],
        args: &mut Vec<f64>,
        crossings: Option<&mut [f64]>,
        ctx: &mut Ctx,
    ) -> f64 {
        let g = |i: u32| r[i as usize];
        match op {
            Op::Load(s) => values[s as usize],
            Op::Time => ctx.time,
            Op::Initial => b2f(ctx.initial),
            Op::Terminal => b2f(ctx.terminal),
            Op::Sample(k) => b2f(ctx.samples[k as usize]),
            Op::Neg(a) => -g(a),
            Op::Add(a, b) => g(a) + g(b),
            Op::Sub(a, b) => g(a) - g(b),
            Op::Mul(a, b) => g(a) * g(b),
            Op::Div(a, b) => g(a) / g(b),
            Op::Pow(a, b) => g(a).powf(g(b)),
            Op::PowI(a, n) => g(a).powi(n),
            Op::Cmp(rel, a, b) => b2f(relation_holds(rel, g(a), g(b))),
            Op::Event(rel, k, a, b) => {
                let k = k as usize;
                let (x, y) = (g(a), g(b));
                if ctx.mode == Mode::Event {
                    ctx.relations[k] = relation_holds(rel, x, y);
                }
                // only when crossing functions are asked for: not on the residual hot path
                if let Some(c) = crossings {
                    // relative to the operands, with a floor of 1e-3 * h absolute for
                    // relations near zero (a velocity rounding leaves at -4e-17 after
                    // `reinit(v, 0)`)
                    let band = ctx
                        .bands
                        .get(k)
                        .map_or(0.0, |h| h * (x.abs().max(y.abs()) + 1e-3));
                    c[k] = crossing(rel, x - y, band, ctx.relations[k]);
                }
                b2f(ctx.relations[k])
            }
            Op::And(a, b) => b2f(g(a) != 0.0 && g(b) != 0.0),
            Op::Or(a, b) => b2f(g(a) != 0.0 || g(b) != 0.0),
            Op::Not(a) => b2f(g(a) == 0.0),
            Op::If(c, a, b) => {
                if g(c) != 0.0 {
                    g(a)
                } else {
                    g(b)
                }
            }
            Op::F1(f, a) => apply_fn1(f, g(a)),
            Op::F2(f, a, b) => apply_fn2(f, g(a), g(b)),
            Op::Delay(k, x, t) | Op::DelayInput(k, x, t) => (ctx.delay)(k, g(x), g(t)),
            Op::Call(f, start, len) => {
                args.clear();
                let regs = &self.call_args[start as usize..(start + len) as usize];
                args.extend(regs.iter().map(|&i| g(i)));
                (ctx.call)(f, args)
            }
            Op::Store(..) | Op::Out(..) => 0.0,
        }
    }

    /// Forward mode: as [`Tape::eval`], and propagates `tangents` (the seed direction for
    /// input slots; assigned slots receive their tangents) to `output_tangents`. Exact rules
    /// for every instruction except user functions, which use a central difference (the one
    /// approximation); relations and piecewise-constant functions have tangent 0, a delay 0
    /// unless its delay time is 0 at run time (along time: the slope its history gives,
    /// [`Ctx::delay_slope`]), an `if` the tangent of the selected branch.
    pub fn eval_tangent(
        &self,
        s: &mut Scratch,
        values: &mut [f64],
        tangents: &mut [f64],
        outputs: &mut [f64],
        output_tangents: &mut [f64],
        ctx: &mut Ctx,
    ) -> Result<(), EvalError> {
        self.check(values.len(), outputs.len(), ctx)?;
        need("tangents", self.n_slots, tangents.len())?;
        need("output tangents", self.n_outputs, output_tangents.len())?;
        if let Some(native) = self.native.get() {
            native.eval_tangent(values, tangents, outputs, output_tangents, ctx);
            return Ok(());
        }
        self.prepare(s);
        let Scratch {
            regs, dregs, args, ..
        } = s;
        for ins in &self.code {
            let (v, dv) = match ins.op {
                Op::Store(slot, src) => {
                    values[slot as usize] = regs[src as usize];
                    tangents[slot as usize] = dregs[src as usize];
                    continue;
                }
                Op::Out(i, src) => {
                    outputs[i as usize] = regs[src as usize];
                    output_tangents[i as usize] = dregs[src as usize];
                    continue;
                }
                Op::Load(slot) => (values[slot as usize], tangents[slot as usize]),
                op => {
                    let v = self.value(op, regs, values, args, None, ctx);
                    (v, self.tangent(op, regs, dregs, v, args, ctx))
                }
            };
            regs[ins.dst as usize] = v;
            dregs[ins.dst as usize] = dv;
        }
        Ok(())
    }

    /// The tangent of an instruction with value `v`, from its operands' values and tangents.
    #[inline(always)]
    fn tangent(
        &self,
        op: Op,
        r: &[f64],
        d: &[f64],
        v: f64,
        args: &mut Vec<f64>,
        ctx: &mut Ctx,
    ) -> f64 {
        let (g, t) = (|i: u32| r[i as usize], |i: u32| d[i as usize]);
        match op {
            Op::Neg(a) => -t(a),
            Op::Add(a, b) => t(a) + t(b),
            Op::Sub(a, b) => t(a) - t(b),
            Op::Mul(a, b) => t(a) * g(b) + g(a) * t(b),
            Op::Div(a, b) => (t(a) - v * t(b)) / g(b),
            Op::Pow(a, b) => pow_tangent(g(a), g(b), v, t(a), t(b)),
            Op::PowI(a, n) if t(a) != 0.0 => n as f64 * g(a).powi(n - 1) * t(a),
            Op::If(c, a, b) => {
                if g(c) != 0.0 {
                    t(a)
                } else {
                    t(b)
                }
            }
            Op::F1(f, a) if t(a) != 0.0 => fn1_tangent(f, g(a), v, t(a)),
            Op::F2(f, a, b) if t(a) != 0.0 || t(b) != 0.0 => fn2_tangent(f, g(a), g(b), t(a), t(b)),
            Op::Time if ctx.delay_slope.is_some() => 1.0,
            Op::Delay(k, x, dt) | Op::DelayInput(k, x, dt) => match ctx.delay_slope.as_mut() {
                Some(slope) => slope(k, t(x), g(dt), t(dt)),
                None if g(dt) == 0.0 => t(x),
                None => 0.0,
            },
            Op::Call(f, start, len) => {
                let regs = &self.call_args[start as usize..(start + len) as usize];
                call_tangent(f, regs, r, d, args, ctx)
            }
            _ => 0.0,
        }
    }
}

/// `(a^b)' = b*a^(b-1)*a' + a^b*ln(a)*b'`, each term only if its tangent is nonzero (a
/// constant exponent of a nonpositive base stays finite), as in `diff`.
pub fn pow_tangent(a: f64, b: f64, v: f64, da: f64, db: f64) -> f64 {
    let mut out = 0.0;
    if da != 0.0 {
        out += b * a.powf(b - 1.0) * da;
    }
    if db != 0.0 {
        out += v * a.ln() * db;
    }
    out
}

pub fn fn1_tangent(f: Fn1, x: f64, v: f64, dx: f64) -> f64 {
    match f {
        Fn1::Abs => {
            if x >= 0.0 {
                dx
            } else {
                -dx
            }
        }
        Fn1::Sign | Fn1::Ceil | Fn1::Floor | Fn1::Integer => 0.0,
        Fn1::Sqrt => dx / (2.0 * v),
        Fn1::Sin => x.cos() * dx,
        Fn1::Cos => -x.sin() * dx,
        Fn1::Tan => dx / x.cos().powi(2),
        Fn1::Asin => dx / (1.0 - x * x).sqrt(),
        Fn1::Acos => -(dx / (1.0 - x * x).sqrt()),
        Fn1::Atan => dx / (1.0 + x * x),
        Fn1::Sinh => x.cosh() * dx,
        Fn1::Cosh => x.sinh() * dx,
        Fn1::Tanh => dx / x.cosh().powi(2),
        Fn1::Exp => v * dx,
        Fn1::Log => dx / x,
        Fn1::Log10 => dx / (x * LN_10),
    }
}

pub fn fn2_tangent(f: Fn2, a: f64, b: f64, da: f64, db: f64) -> f64 {
    match f {
        Fn2::Atan2 => (b * da - a * db) / (a * a + b * b),
        Fn2::Min => {
            if a <= b {
                da
            } else {
                db
            }
        }
        Fn2::Max => {
            if a >= b {
                da
            } else {
                db
            }
        }
        Fn2::Div => 0.0,
        Fn2::Mod => da - (a / b).floor() * db,
        Fn2::Rem => da - (a / b).trunc() * db,
    }
}

/// Central difference along the argument tangents, one pair of calls per argument with a
/// nonzero tangent; the step is ε^(1/3) scaled by the argument, near-optimal for a central
/// difference of a smooth function in f64.
fn call_tangent(
    f: u32,
    regs: &[u32],
    r: &[f64],
    d: &[f64],
    args: &mut Vec<f64>,
    ctx: &mut Ctx,
) -> f64 {
    let mut out = 0.0;
    for (j, &rj) in regs.iter().enumerate() {
        let dj = d[rj as usize];
        if dj == 0.0 {
            continue;
        }
        let x = r[rj as usize];
        let h = 6.0554544523933395e-6 * x.abs().max(1.0);
        args.clear();
        args.extend(regs.iter().map(|&i| r[i as usize]));
        args[j] = x + h;
        let hi = (ctx.call)(f, args);
        args[j] = x - h;
        let lo = (ctx.call)(f, args);
        out += (hi - lo) / (2.0 * h) * dj;
    }
    out
}
