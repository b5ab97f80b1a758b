//! One tape translated to Cranelift IR: a straight-line function (the tape has no jumps)
//! whose registers are SSA values, not memory, so that Cranelift's register allocator
//! keeps them in machine registers. Two functions per tape: the values (and crossing
//! functions, through the event helper) and the values with their forward-mode tangents.
//! Arithmetic, comparisons, logic, `if`, `abs`, `sign`, `sqrt`, `floor` and `ceil` are
//! inline (IEEE operations, correctly rounded, so equal to the interpreter's); everything
//! else calls a helper of `env` that runs the interpreter's own code. A large tape is
//! built piece by piece (`split`): each piece one such function, the registers it shares
//! with other pieces in the spill array. Reads the tape only.

use cranelift_codegen::ir::condcodes::{FloatCC, IntCC};
use cranelift_codegen::ir::{
    AbiParam, Function, InstBuilder, MemFlagsData, SigRef, Signature, StackSlot, StackSlotData,
    StackSlotKind, Type, Value, types,
};
use cranelift_codegen::isa::{CallConv, TargetFrontendConfig};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};

use super::env::{self, Env, FN1, FN2, RELATIONS, code_of};
use rustc_hash::FxHashMap;

use super::split::{LOCAL, Split};
use crate::symbolic::{Fn1, Op, Relation, Tape};

/// Which function of a tape (of a piece of it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `(env, values, outputs, spill)`.
    Value,
    /// `(env, values, tangents, outputs, output_tangents, spill)`; the spill array holds
    /// the registers' tangents after their values.
    Tangent,
}

/// The signature of a function of `kind`.
pub fn signature(kind: Kind, ptr: Type, cc: CallConv) -> Signature {
    let mut sig = Signature::new(cc);
    let n = if kind == Kind::Value { 4 } else { 6 };
    sig.params.extend((0..n).map(|_| AbiParam::new(ptr)));
    sig
}

/// Why a tape is left to the interpreter.
#[derive(Clone, Debug)]
pub struct Unsupported(pub String);

/// What a register holds while the function is built. Constants are materialised at each
/// use, not once at the entry: a value defined at the entry and used throughout a large
/// tape would be live across all of it, which costs the register allocator (superlinearly)
/// and the code spills.
///
/// A register another piece wrote is `Spilled` (its index in the spill array) until
/// this piece first reads it. Only the registers a piece defines or loads are kept (in a
/// map): what the others hold follows from the tape's split, so a piece costs time in
/// proportion to its own length.
#[derive(Clone, Copy)]
enum Reg {
    Unset,
    Const(f64),
    Value(Value),
    Spilled(u32),
}

struct Emitter<'f> {
    b: FunctionBuilder<'f>,
    ptr: Type,
    cc: CallConv,
    params: Vec<Value>,
    /// The registers this piece has defined or loaded: value and tangent.
    defined: FxHashMap<u32, (Value, Option<Value>)>,
    /// Per register, its index in the tape's constants or `LOCAL`.
    constant: &'f [u32],
    consts: &'f [(u32, f64)],
    sigs: Vec<(&'static str, SigRef)>,
    args: Option<StackSlot>,
    /// Per register, its index in the spill array or `LOCAL`; the number spilled.
    spill: &'f [u32],
    spilled: u32,
}

/// Builds the function of `kind` for piece `piece` of `tape` (cut as `split` says) into
/// `func`.
pub fn build(
    tape: &Tape,
    (split, piece): (&Split, usize),
    kind: Kind,
    func: &mut Function,
    fctx: &mut FunctionBuilderContext,
    config: TargetFrontendConfig,
) -> Result<(), Unsupported> {
    let ptr = config.pointer_type();
    let cc = func.signature.call_conv;
    let mut b = FunctionBuilder::new(func, fctx);
    let entry = b.create_block();
    b.append_block_params_for_function_params(entry);
    b.switch_to_block(entry);
    b.seal_block(entry);
    let params = b.block_params(entry).to_vec();
    let program = tape.program();
    let range = split.pieces.get(piece).cloned().unwrap_or_default();
    let mut e = Emitter {
        b,
        ptr,
        cc,
        params,
        defined: FxHashMap::with_capacity_and_hasher(range.len(), Default::default()),
        constant: &split.constant,
        consts: program.consts,
        sigs: Vec::new(),
        args: None,
        spill: &split.spill,
        spilled: split.spilled as u32,
    };
    let code = program
        .code
        .get(range)
        .ok_or_else(|| Unsupported("no such piece".into()))?;
    for ins in code {
        e.instr(kind, ins.dst, ins.op, program.call_args)?;
    }
    e.b.ins().return_(&[]);
    e.b.finalize(config);
    Ok(())
}

impl Emitter<'_> {
    /// What register `r` holds now (`Unset` also when there is no such register).
    fn reg(&self, r: u32) -> Reg {
        if let Some(&(v, _)) = self.defined.get(&r) {
            return Reg::Value(v);
        }
        let i = r as usize;
        match (self.constant.get(i), self.spill.get(i)) {
            (Some(&c), _) if c != LOCAL => Reg::Const(self.consts[c as usize].1),
            (_, Some(&k)) if k != LOCAL => Reg::Spilled(k),
            _ => Reg::Unset,
        }
    }

    fn set(&mut self, r: u32, v: Value, dv: Option<Value>) -> Result<(), Unsupported> {
        let k = *self.spill.get(r as usize).ok_or_else(|| bad_register(r))?;
        self.defined.insert(r, (v, dv));
        if k != LOCAL {
            let spill = *self.params.last().expect("the spill parameter");
            self.store(v, spill, k);
            if let Some(dv) = dv {
                self.store(dv, spill, self.spilled + k);
            }
        }
        Ok(())
    }

    fn r(&mut self, r: u32) -> Result<Value, Unsupported> {
        match self.reg(r) {
            Reg::Value(v) => Ok(v),
            Reg::Const(c) => Ok(self.b.ins().f64const(c)),
            Reg::Spilled(_) => {
                self.unspill(r);
                self.r(r)
            }
            Reg::Unset => Err(bad_register(r)),
        }
    }

    /// A register's tangent (a constant's is 0).
    fn t(&mut self, r: u32) -> Result<Value, Unsupported> {
        match self.reg(r) {
            Reg::Const(_) => Ok(self.zero()),
            Reg::Spilled(_) => {
                self.unspill(r);
                self.t(r)
            }
            _ => (self.defined.get(&r).and_then(|d| d.1)).ok_or_else(|| bad_register(r)),
        }
    }

    /// Loads spilled register `r` (and in a tangent function its tangent) from the spill
    /// array, where the piece that wrote it stored it; later reads reuse the loads.
    fn unspill(&mut self, r: u32) {
        let Reg::Spilled(k) = self.reg(r) else {
            return;
        };
        let spill = *self.params.last().expect("the spill parameter");
        let v = self.load(spill, k);
        let dv = (self.params.len() == 6).then(|| self.load(spill, self.spilled + k));
        self.defined.insert(r, (v, dv));
    }

    fn zero(&mut self) -> Value {
        self.b.ins().f64const(0.0)
    }

    fn one(&mut self) -> Value {
        self.b.ins().f64const(1.0)
    }

    fn instr(
        &mut self,
        kind: Kind,
        dst: u32,
        op: Op,
        call_args: &[u32],
    ) -> Result<(), Unsupported> {
        let tangent = kind == Kind::Tangent;
        let (values, outputs) = (self.params[1], self.params[if tangent { 3 } else { 2 }]);
        match op {
            Op::Store(slot, src) => {
                {
                    let v = self.r(src)?;
                    self.store(v, values, slot);
                }
                if tangent {
                    {
                        let v = self.t(src)?;
                        self.store(v, self.params[2], slot);
                    }
                }
            }
            Op::Out(i, src) => {
                {
                    let v = self.r(src)?;
                    self.store(v, outputs, i);
                }
                if tangent {
                    {
                        let v = self.t(src)?;
                        self.store(v, self.params[4], i);
                    }
                }
            }
            Op::Load(slot) if tangent => {
                let v = self.load(values, slot);
                let dv = self.load(self.params[2], slot);
                self.set(dst, v, Some(dv))?;
            }
            op => {
                let v = self.value(op, call_args)?;
                let dv = if tangent {
                    Some(self.tangent(op, v, call_args)?)
                } else {
                    None
                };
                self.set(dst, v, dv)?;
            }
        }
        Ok(())
    }

    fn load(&mut self, base: Value, index: u32) -> Value {
        let offset = (index as i64 * 8) as i32;
        self.b
            .ins()
            .load(types::F64, MemFlagsData::trusted(), base, offset)
    }

    fn store(&mut self, v: Value, base: Value, index: u32) {
        let offset = (index as i64 * 8) as i32;
        self.b.ins().store(MemFlagsData::trusted(), v, base, offset);
    }

    fn env_field(&mut self, offset: usize) -> Value {
        let env = self.params[0];
        let flags = MemFlagsData::trusted();
        self.b.ins().load(types::F64, flags, env, offset as i32)
    }

    /// 1.0 if `cond` (an i8 truth value) else 0.0.
    fn b2f(&mut self, cond: Value) -> Value {
        let (one, zero) = (self.one(), self.zero());
        self.b.ins().select(cond, one, zero)
    }

    fn nonzero(&mut self, x: Value) -> Value {
        let zero = self.zero();
        self.b.ins().fcmp(FloatCC::NotEqual, x, zero)
    }

    /// The value of an instruction other than a store or an output.
    fn value(&mut self, op: Op, call_args: &[u32]) -> Result<Value, Unsupported> {
        Ok(match op {
            Op::Load(slot) => self.load(self.params[1], slot),
            Op::Time => self.env_field(std::mem::offset_of!(Env, time)),
            Op::Initial => self.env_field(std::mem::offset_of!(Env, initial)),
            Op::Terminal => self.env_field(std::mem::offset_of!(Env, terminal)),
            Op::Sample(k) => self.sample(k),
            Op::Neg(a) => {
                let a = self.r(a)?;
                self.b.ins().fneg(a)
            }
            Op::Add(a, b) => self.binary(a, b, |i, x, y| i.fadd(x, y))?,
            Op::Sub(a, b) => self.binary(a, b, |i, x, y| i.fsub(x, y))?,
            Op::Mul(a, b) => self.binary(a, b, |i, x, y| i.fmul(x, y))?,
            Op::Div(a, b) => self.binary(a, b, |i, x, y| i.fdiv(x, y))?,
            Op::Pow(a, b) => {
                let args = [self.r(a)?, self.r(b)?];
                self.call("pow", env::pow as *const () as usize, &args)
            }
            Op::PowI(a, n) => {
                let n = self.b.ins().iconst(types::I32, n as i64);
                let args = [self.r(a)?, n];
                self.call("powi", env::powi as *const () as usize, &args)
            }
            Op::Cmp(rel, a, b) => {
                let c = self.binary(a, b, |i, x, y| i.fcmp(float_cc(rel), x, y))?;
                self.b2f(c)
            }
            Op::Event(rel, k, a, b) => {
                let k = self.b.ins().iconst(types::I32, k as i64);
                let rel = self
                    .b
                    .ins()
                    .iconst(types::I32, code_of(&RELATIONS, &rel) as i64);
                let args = [self.params[0], k, rel, self.r(a)?, self.r(b)?];
                self.call("event", env::event as *const () as usize, &args)
            }
            Op::And(a, b) | Op::Or(a, b) => {
                let (x, y) = (self.r(a)?, self.r(b)?);
                let (x, y) = (self.nonzero(x), self.nonzero(y));
                let c = match op {
                    Op::And(..) => self.b.ins().band(x, y),
                    _ => self.b.ins().bor(x, y),
                };
                self.b2f(c)
            }
            Op::Not(a) => {
                let a = self.r(a)?;
                let zero = self.zero();
                let c = self.b.ins().fcmp(FloatCC::Equal, a, zero);
                self.b2f(c)
            }
            Op::If(c, a, b) => {
                let c = self.r(c)?;
                let c = self.nonzero(c);
                let (a, b) = (self.r(a)?, self.r(b)?);
                self.b.ins().select(c, a, b)
            }
            Op::F1(f, a) => {
                let a = self.r(a)?;
                self.fn1(f, a)
            }
            Op::F2(f, a, b) => {
                let f = self.b.ins().iconst(types::I32, code_of(&FN2, &f) as i64);
                let args = [f, self.r(a)?, self.r(b)?];
                self.call("fn2", env::fn2 as *const () as usize, &args)
            }
            Op::Delay(k, x, t) | Op::DelayInput(k, x, t) => {
                let k = self.b.ins().iconst(types::I32, k as i64);
                let args = [self.params[0], k, self.r(x)?, self.r(t)?];
                self.call("delay", env::delay as *const () as usize, &args)
            }
            Op::Call(f, start, len) => self.user_call(f, start, len, call_args)?,
            Op::Store(..) | Op::Out(..) => self.zero(),
        })
    }

    fn binary(
        &mut self,
        a: u32,
        b: u32,
        f: impl FnOnce(cranelift_frontend::FuncInstBuilder<'_, '_>, Value, Value) -> Value,
    ) -> Result<Value, Unsupported> {
        let (x, y) = (self.r(a)?, self.r(b)?);
        Ok(f(self.b.ins(), x, y))
    }

    fn sample(&mut self, k: u32) -> Value {
        let env = self.params[0];
        let flags = MemFlagsData::trusted();
        let offset = std::mem::offset_of!(Env, samples) as i32;
        let base = self.b.ins().load(self.ptr, flags, env, offset);
        let byte = self.b.ins().uload8(types::I32, flags, base, k as i32);
        let c = self.b.ins().icmp_imm_u(IntCC::NotEqual, byte, 0);
        self.b2f(c)
    }

    fn fn1(&mut self, f: Fn1, x: Value) -> Value {
        match f {
            Fn1::Abs => self.b.ins().fabs(x),
            Fn1::Sqrt => self.b.ins().sqrt(x),
            Fn1::Ceil => self.b.ins().ceil(x),
            Fn1::Floor | Fn1::Integer => self.b.ins().floor(x),
            Fn1::Sign => {
                let zero = self.zero();
                let pos = self.b.ins().fcmp(FloatCC::GreaterThan, x, zero);
                let neg = self.b.ins().fcmp(FloatCC::LessThan, x, zero);
                let minus = self.b.ins().f64const(-1.0);
                let low = self.b.ins().select(neg, minus, zero);
                let one = self.one();
                self.b.ins().select(pos, one, low)
            }
            _ => {
                let f = self.b.ins().iconst(types::I32, code_of(&FN1, &f) as i64);
                self.call("fn1", env::fn1 as *const () as usize, &[f, x])
            }
        }
    }

    /// The arguments of a user function call, values then (`tangents`) their tangents,
    /// in a stack slot; its address.
    fn spill_args(&mut self, regs: &[u32], tangents: bool) -> Result<Value, Unsupported> {
        let n = regs.len() as u32;
        let slot = match self.args {
            Some(s) if self.b.func.sized_stack_slots[s].size >= 16 * n => s,
            _ => {
                let data = StackSlotData::new(StackSlotKind::ExplicitSlot, 16 * n.max(1), 3);
                let s = self.b.create_sized_stack_slot(data);
                self.args = Some(s);
                s
            }
        };
        for (j, &r) in regs.iter().enumerate() {
            let v = self.r(r)?;
            self.b.ins().stack_store(self.ptr, v, slot, 8 * j as i32);
            if tangents {
                let dv = self.t(r)?;
                self.b
                    .ins()
                    .stack_store(self.ptr, dv, slot, 8 * (n as i32 + j as i32));
            }
        }
        Ok(self.b.ins().stack_addr(self.ptr, slot, 0))
    }

    fn user_call(
        &mut self,
        f: u32,
        start: u32,
        len: u32,
        call_args: &[u32],
    ) -> Result<Value, Unsupported> {
        let regs = arg_regs(call_args, start, len)?;
        let addr = self.spill_args(regs, false)?;
        let f = self.b.ins().iconst(types::I32, f as i64);
        let n = self.b.ins().iconst(types::I32, len as i64);
        let args = [self.params[0], f, addr, n];
        Ok(self.call("call", env::call as *const () as usize, &args))
    }

    /// Calls the helper at `addr`; its signature is that of `args` (i32, f64 or pointer)
    /// returning one f64.
    fn call(&mut self, name: &'static str, addr: usize, args: &[Value]) -> Value {
        let sig = match self.sigs.iter().find(|(n, _)| *n == name) {
            Some((_, s)) => *s,
            None => {
                let mut sig = Signature::new(self.cc);
                for &a in args {
                    let ty = self.b.func.dfg.value_type(a);
                    sig.params.push(AbiParam::new(ty));
                }
                sig.returns.push(AbiParam::new(types::F64));
                let s = self.b.import_signature(sig);
                self.sigs.push((name, s));
                s
            }
        };
        let callee = self.b.ins().iconst(self.ptr, addr as i64);
        let call = self.b.ins().call_indirect(sig, callee, args);
        self.b.inst_results(call)[0]
    }
}

impl Emitter<'_> {
    /// The tangent of an instruction with value `v`: the interpreter's rules.
    fn tangent(&mut self, op: Op, v: Value, call_args: &[u32]) -> Result<Value, Unsupported> {
        Ok(match op {
            Op::Neg(a) => {
                let ta = self.t(a)?;
                self.b.ins().fneg(ta)
            }
            Op::Add(a, b) => {
                let (ta, tb) = (self.t(a)?, self.t(b)?);
                self.b.ins().fadd(ta, tb)
            }
            Op::Sub(a, b) => {
                let (ta, tb) = (self.t(a)?, self.t(b)?);
                self.b.ins().fsub(ta, tb)
            }
            Op::Mul(a, b) => {
                let (ga, gb, ta, tb) = (self.r(a)?, self.r(b)?, self.t(a)?, self.t(b)?);
                let x = self.b.ins().fmul(ta, gb);
                let y = self.b.ins().fmul(ga, tb);
                self.b.ins().fadd(x, y)
            }
            Op::Div(a, b) => {
                let (gb, ta, tb) = (self.r(b)?, self.t(a)?, self.t(b)?);
                let x = self.b.ins().fmul(v, tb);
                let y = self.b.ins().fsub(ta, x);
                self.b.ins().fdiv(y, gb)
            }
            Op::Pow(a, b) => {
                let args = [self.r(a)?, self.r(b)?, v, self.t(a)?, self.t(b)?];
                self.call("pow_t", env::pow_t as *const () as usize, &args)
            }
            Op::PowI(a, n) => {
                let n = self.b.ins().iconst(types::I32, n as i64);
                let args = [self.r(a)?, n, self.t(a)?];
                self.call("powi_t", env::powi_t as *const () as usize, &args)
            }
            Op::If(c, a, b) => {
                let c = self.r(c)?;
                let c = self.nonzero(c);
                let (ta, tb) = (self.t(a)?, self.t(b)?);
                self.b.ins().select(c, ta, tb)
            }
            Op::F1(f, a) => {
                let f = self.b.ins().iconst(types::I32, code_of(&FN1, &f) as i64);
                let args = [f, self.r(a)?, v, self.t(a)?];
                self.call("fn1_t", env::fn1_t as *const () as usize, &args)
            }
            Op::F2(f, a, b) => {
                let f = self.b.ins().iconst(types::I32, code_of(&FN2, &f) as i64);
                let args = [f, self.r(a)?, self.r(b)?, self.t(a)?, self.t(b)?];
                self.call("fn2_t", env::fn2_t as *const () as usize, &args)
            }
            Op::Time => self.env_field(std::mem::offset_of!(Env, time_tangent)),
            Op::Delay(k, x, dt) | Op::DelayInput(k, x, dt) => {
                let k = self.b.ins().iconst(types::I32, k as i64);
                let args = [self.params[0], k, self.t(x)?, self.r(dt)?, self.t(dt)?];
                self.call("delay_t", env::delay_t as *const () as usize, &args)
            }
            Op::Call(f, start, len) => {
                let regs = arg_regs(call_args, start, len)?;
                let addr = self.spill_args(regs, true)?;
                let dargs = self.b.ins().iadd_imm_u(addr, 8 * len as i64);
                let f = self.b.ins().iconst(types::I32, f as i64);
                let n = self.b.ins().iconst(types::I32, len as i64);
                let args = [self.params[0], f, addr, dargs, n];
                self.call("call_t", env::call_t as *const () as usize, &args)
            }
            _ => self.zero(),
        })
    }
}

fn arg_regs(call_args: &[u32], start: u32, len: u32) -> Result<&[u32], Unsupported> {
    call_args
        .get(start as usize..(start + len) as usize)
        .ok_or_else(|| {
            Unsupported(format!(
                "a call's arguments {start}..+{len} are not in the tape"
            ))
        })
}

fn bad_register(r: u32) -> Unsupported {
    Unsupported(format!("register {r} is read before the tape writes it"))
}

/// Rust's comparison operators on f64 (`!=` is true for NaN, the others false).
fn float_cc(rel: Relation) -> FloatCC {
    match rel {
        Relation::Lt => FloatCC::LessThan,
        Relation::Le => FloatCC::LessThanOrEqual,
        Relation::Gt => FloatCC::GreaterThan,
        Relation::Ge => FloatCC::GreaterThanOrEqual,
        Relation::Eq => FloatCC::Equal,
        Relation::Ne => FloatCC::NotEqual,
    }
}
