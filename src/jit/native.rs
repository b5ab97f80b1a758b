//! Compiling a batch of tapes into one Cranelift JIT module, and running the result as a
//! [`NativeTape`]. Each tape is cut into pieces (`split`); every piece's two functions
//! are compiled to machine code in parallel (rayon: Cranelift's `Context::compile` needs
//! only the shared instruction-set description), then placed into the module in order.
//! Reads the tapes; the machine code lives until the last tape using it is dropped.

use std::sync::Arc;

use cranelift_codegen::control::ControlPlane;
use cranelift_codegen::ir::UserFuncName;
use cranelift_codegen::isa::OwnedTargetIsa;
use cranelift_codegen::settings::{self, Configurable};
use cranelift_codegen::{Context, ir};
use cranelift_frontend::FunctionBuilderContext;
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{FuncId, Module, ModuleReloc, default_libcall_names};
use rayon::prelude::*;

use super::codegen::{self, Kind, Unsupported};
use super::env::Env;
use super::split::{Split, split};
use crate::symbolic::{Ctx, NativeTape, Tape};

type ValueFn = unsafe extern "C" fn(*mut Env, *mut f64, *mut f64, *mut f64);
type TangentFn = unsafe extern "C" fn(*mut Env, *mut f64, *mut f64, *mut f64, *mut f64, *mut f64);

/// The most tape instructions one native function compiles (a piece may run to twice
/// this to end at a store). Measured on the 10,000-volume chain (one tape of ~1e5
/// instructions; native code in CPU ms, both threads): 1,380 uncut, 1,083 at 250, 953 at
/// 1,000, 991 at 2,000, 1,011 at 4,000 (docs/performance.md, section 3). Cranelift's
/// single-pass register allocator was slower still (1,564 at 1,000).
pub const PIECE: usize = 1000;

/// The executable memory of one module, freed when the last function of it is dropped.
struct Memory(Option<JITModule>);

// The module is only kept to free its memory: the finalized code is immutable and the
// functions share nothing but their arguments.
unsafe impl Send for Memory {}
unsafe impl Sync for Memory {}

impl Drop for Memory {
    fn drop(&mut self) {
        if let Some(module) = self.0.take() {
            unsafe { module.free_memory() };
        }
    }
}

/// A tape's native functions: per piece, in order, its values and its tangents.
pub struct NativeCode {
    _memory: Arc<Memory>,
    value: Vec<ValueFn>,
    tangent: Vec<TangentFn>,
    /// Registers passed between pieces (the spill array holds twice as many: tangents).
    spilled: usize,
    instructions: usize,
}

impl std::fmt::Debug for NativeCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (n, pieces) = (self.instructions, self.value.len());
        write!(f, "NativeCode({n} instructions in {pieces} pieces)")
    }
}

impl NativeCode {
    /// The number of functions per kind the tape was cut into.
    pub fn pieces(&self) -> usize {
        self.value.len()
    }
}

impl NativeTape for NativeCode {
    fn eval(
        &self,
        values: &mut [f64],
        outputs: &mut [f64],
        crossings: Option<&mut [f64]>,
        ctx: &mut Ctx,
    ) {
        let mut spill = vec![0.0; self.spilled];
        let mut env = Env::new(ctx, crossings);
        let (v, o, s) = (
            values.as_mut_ptr(),
            outputs.as_mut_ptr(),
            spill.as_mut_ptr(),
        );
        for f in &self.value {
            unsafe { f(&mut env, v, o, s) };
        }
        env.finish();
    }

    fn eval_tangent(
        &self,
        values: &mut [f64],
        tangents: &mut [f64],
        outputs: &mut [f64],
        output_tangents: &mut [f64],
        ctx: &mut Ctx,
    ) {
        let mut spill = vec![0.0; 2 * self.spilled];
        let mut env = Env::new(ctx, None);
        let (v, t) = (values.as_mut_ptr(), tangents.as_mut_ptr());
        let (o, ot) = (outputs.as_mut_ptr(), output_tangents.as_mut_ptr());
        let s = spill.as_mut_ptr();
        for f in &self.tangent {
            unsafe { f(&mut env, v, t, o, ot, s) };
        }
        env.finish();
    }
}

/// Cranelift's optimisation level: `none`, measured against `speed` (benches/simulate.rs,
/// see the module `jit`): the tapes are already free of common subexpressions (a
/// hash-consed graph), so the e-graph pass gained no measurable run time and cost compile
/// time.
const OPT_LEVEL: &str = "none";

/// The host's instruction set, optimising, without the IR verifier (the IR is built from
/// a checked tape; the verifier doubles the compile time of large tapes).
fn host_isa() -> Result<OwnedTargetIsa, String> {
    let mut flags = settings::builder();
    for (name, value) in [
        ("opt_level", OPT_LEVEL),
        ("enable_verifier", "false"),
        ("is_pic", "false"),
    ] {
        flags.set(name, value).map_err(|e| e.to_string())?;
    }
    cranelift_native::builder()
        .map_err(|e| format!("the host is not supported: {e}"))?
        .finish(settings::Flags::new(flags))
        .map_err(|e| e.to_string())
}

/// One function to compile: tape, piece, kind, and the id the module gave it.
struct Job {
    tape: usize,
    piece: usize,
    kind: Kind,
    id: FuncId,
}

/// A compiled function: its machine code, alignment and relocations.
struct Code {
    bytes: Vec<u8>,
    align: u64,
    relocs: Vec<ModuleReloc>,
}

/// Compiles `tapes` into one module: per tape its native code, or why it stays with the
/// interpreter. `Err`: no module could be made for this host.
pub fn compile_tapes(tapes: &[&Tape]) -> Result<Vec<Result<Arc<NativeCode>, Unsupported>>, String> {
    compile_tapes_cut(tapes, PIECE)
}

/// [`compile_tapes`] with pieces of `piece` instructions.
pub fn compile_tapes_cut(
    tapes: &[&Tape],
    piece: usize,
) -> Result<Vec<Result<Arc<NativeCode>, Unsupported>>, String> {
    compile_tapes_with(tapes, piece, Threads::All)
}

/// Where the functions are compiled.
pub enum Threads<'a> {
    /// On rayon's pool, in parallel.
    All,
    /// One after another on the calling thread, stopping (`Err`) before the next one once
    /// the function says so.
    One(&'a dyn Fn() -> bool),
}

/// [`compile_tapes_cut`] on `threads`.
pub fn compile_tapes_with(
    tapes: &[&Tape],
    piece: usize,
    threads: Threads,
) -> Result<Vec<Result<Arc<NativeCode>, Unsupported>>, String> {
    let isa = host_isa()?;
    let mut module = JITModule::new(JITBuilder::with_isa(isa.clone(), default_libcall_names()));
    let splits: Vec<Split> = tapes.iter().map(|t| split(&t.program(), piece)).collect();
    let jobs = declare(&mut module, &splits)?;
    let one = |job: &Job| compile_job(&isa, tapes[job.tape], &splits[job.tape], job);
    let codes: Vec<Result<Code, Unsupported>> = match threads {
        Threads::All => jobs.par_iter().map(one).collect(),
        Threads::One(stop) => {
            let mut codes = Vec::with_capacity(jobs.len());
            for job in &jobs {
                if stop() {
                    drop(Memory(Some(module)));
                    return Err("stopped".to_string());
                }
                codes.push(one(job));
            }
            codes
        }
    };
    let mut failed: Vec<Option<Unsupported>> = vec![None; tapes.len()];
    for (job, code) in jobs.iter().zip(codes) {
        let defined = code.and_then(|c| {
            (module.define_function_bytes(job.id, c.align, &c.bytes, &c.relocs))
                .map_err(|e| Unsupported(format!("Cranelift could not place it: {e}")))
        });
        if let Err(why) = defined {
            failed[job.tape].get_or_insert(why);
        }
    }
    module.finalize_definitions().map_err(|e| e.to_string())?;
    Ok(finish(module, tapes, &splits, &jobs, failed))
}

/// Declares every function of every tape (per tape, per piece: values, then tangents).
fn declare(module: &mut JITModule, splits: &[Split]) -> Result<Vec<Job>, String> {
    let ptr = module.target_config().pointer_type();
    let cc = module.isa().default_call_conv();
    let mut jobs = Vec::new();
    for (tape, split) in splits.iter().enumerate() {
        for piece in 0..split.pieces.len() {
            for kind in [Kind::Value, Kind::Tangent] {
                let sig = codegen::signature(kind, ptr, cc);
                let id = (module.declare_anonymous_function(&sig)).map_err(|e| e.to_string())?;
                jobs.push(Job {
                    tape,
                    piece,
                    kind,
                    id,
                });
            }
        }
    }
    Ok(jobs)
}

/// Builds and compiles one function (on any thread).
fn compile_job(
    isa: &OwnedTargetIsa,
    tape: &Tape,
    split: &Split,
    job: &Job,
) -> Result<Code, Unsupported> {
    let config = isa.frontend_config();
    let mut ctx = Context::new();
    ctx.func.signature =
        codegen::signature(job.kind, config.pointer_type(), isa.default_call_conv());
    ctx.func.name = UserFuncName::user(0, job.id.as_u32());
    let mut fctx = FunctionBuilderContext::new();
    codegen::build(
        tape,
        (split, job.piece),
        job.kind,
        &mut ctx.func,
        &mut fctx,
        config,
    )?;
    let failed = |e: String| Unsupported(format!("Cranelift could not compile it: {e}"));
    let compiled = (ctx.compile(&**isa, &mut ControlPlane::default()))
        .map_err(|e| failed(e.inner.to_string()))?;
    let align = compiled.buffer.alignment as u64;
    let bytes = compiled.code_buffer().to_vec();
    let func: &ir::Function = &ctx.func;
    let relocs = (ctx
        .compiled_code()
        .map(|c| c.buffer.relocs())
        .unwrap_or_default()
        .iter())
    .map(|r| ModuleReloc::from_mach_reloc(r, func, job.id))
    .collect();
    Ok(Code {
        bytes,
        align,
        relocs,
    })
}

/// The finalized functions of each tape that compiled.
fn finish(
    module: JITModule,
    tapes: &[&Tape],
    splits: &[Split],
    jobs: &[Job],
    failed: Vec<Option<Unsupported>>,
) -> Vec<Result<Arc<NativeCode>, Unsupported>> {
    let mut value = vec![Vec::new(); tapes.len()];
    let mut tangent = vec![Vec::new(); tapes.len()];
    for job in jobs.iter().filter(|j| failed[j.tape].is_none()) {
        let f = module.get_finalized_function(job.id);
        match job.kind {
            Kind::Value => {
                value[job.tape].push(unsafe { std::mem::transmute::<*const u8, ValueFn>(f) })
            }
            Kind::Tangent => {
                tangent[job.tape].push(unsafe { std::mem::transmute::<*const u8, TangentFn>(f) })
            }
        }
    }
    let memory = Arc::new(Memory(Some(module)));
    let parts = failed.into_iter().zip(value.into_iter().zip(tangent));
    let out = parts
        .enumerate()
        .map(|(i, (why, (value, tangent)))| match why {
            Some(why) => Err(why),
            None => Ok(Arc::new(NativeCode {
                _memory: memory.clone(),
                value,
                tangent,
                spilled: splits[i].spilled,
                instructions: tapes[i].len(),
            })),
        });
    out.collect()
}
