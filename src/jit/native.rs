//! Compiling a batch of tapes into one Cranelift JIT module, and running the result as a
//! [`NativeTape`]. Reads the tapes; the machine code lives until the last tape using it is
//! dropped.

use std::sync::Arc;

use cranelift_codegen::ir::UserFuncName;
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::FunctionBuilderContext;
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{FuncId, Module, default_libcall_names};

use super::codegen::{self, Kind, Unsupported};
use super::env::Env;
use crate::symbolic::{Ctx, NativeTape, Tape};

type ValueFn = unsafe extern "C" fn(*mut Env, *mut f64, *mut f64);
type TangentFn = unsafe extern "C" fn(*mut Env, *mut f64, *mut f64, *mut f64, *mut f64);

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

/// A tape's two native functions.
pub struct NativeCode {
    _memory: Arc<Memory>,
    value: ValueFn,
    tangent: TangentFn,
    instructions: usize,
}

impl std::fmt::Debug for NativeCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "NativeCode({} instructions)", self.instructions)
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
        let mut env = Env::new(ctx, crossings);
        unsafe { (self.value)(&mut env, values.as_mut_ptr(), outputs.as_mut_ptr()) };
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
        let mut env = Env::new(ctx, None);
        let (v, t) = (values.as_mut_ptr(), tangents.as_mut_ptr());
        let (o, ot) = (outputs.as_mut_ptr(), output_tangents.as_mut_ptr());
        unsafe { (self.tangent)(&mut env, v, t, o, ot) };
        env.finish();
    }
}

/// Cranelift's optimisation level: `none`, measured against `speed` (benches/simulate.rs,
/// see the module `jit`): the tapes are already free of common subexpressions (a
/// hash-consed graph), so the e-graph pass gained no measurable run time and cost compile
/// time.
const OPT_LEVEL: &str = "none";

/// A JIT module for the host, optimising, without the IR verifier (the IR is built from
/// a checked tape; the verifier doubles the compile time of large tapes).
fn module() -> Result<JITModule, String> {
    let mut flags = settings::builder();
    for (name, value) in [
        ("opt_level", OPT_LEVEL),
        ("enable_verifier", "false"),
        ("is_pic", "false"),
    ] {
        flags.set(name, value).map_err(|e| e.to_string())?;
    }
    let isa = cranelift_native::builder()
        .map_err(|e| format!("the host is not supported: {e}"))?
        .finish(settings::Flags::new(flags))
        .map_err(|e| e.to_string())?;
    Ok(JITModule::new(JITBuilder::with_isa(
        isa,
        default_libcall_names(),
    )))
}

/// Compiles `tapes` into one module: per tape its native code, or why it stays with the
/// interpreter. `Err`: no module could be made for this host.
pub fn compile_tapes(tapes: &[&Tape]) -> Result<Vec<Result<Arc<NativeCode>, Unsupported>>, String> {
    let mut module = module()?;
    let mut ids = Vec::new();
    let mut fctx = FunctionBuilderContext::new();
    for tape in tapes {
        let value = define(&mut module, &mut fctx, tape, Kind::Value);
        let tangent =
            value.and_then(|v| Ok((v, define(&mut module, &mut fctx, tape, Kind::Tangent)?)));
        ids.push(tangent);
    }
    module.finalize_definitions().map_err(|e| e.to_string())?;
    let functions: Vec<_> = ids
        .into_iter()
        .map(|r| {
            r.map(|(v, t)| {
                (
                    module.get_finalized_function(v),
                    module.get_finalized_function(t),
                )
            })
        })
        .collect();
    let memory = Arc::new(Memory(Some(module)));
    let out = functions.into_iter().zip(tapes).map(|(r, tape)| {
        r.map(|(v, t)| {
            Arc::new(NativeCode {
                _memory: memory.clone(),
                value: unsafe { std::mem::transmute::<*const u8, ValueFn>(v) },
                tangent: unsafe { std::mem::transmute::<*const u8, TangentFn>(t) },
                instructions: tape.len(),
            })
        })
    });
    Ok(out.collect())
}

fn define(
    module: &mut JITModule,
    fctx: &mut FunctionBuilderContext,
    tape: &Tape,
    kind: Kind,
) -> Result<FuncId, Unsupported> {
    let config = module.target_config();
    let cc = module.isa().default_call_conv();
    let sig = codegen::signature(kind, config.pointer_type(), cc);
    let mut ctx = module.make_context();
    ctx.func.signature = sig.clone();
    ctx.func.name = UserFuncName::user(0, tape.id() as u32);
    codegen::build(tape, kind, &mut ctx.func, fctx, config)?;
    let failed = |e: String| Unsupported(format!("Cranelift could not compile it: {e}"));
    let id = module
        .declare_anonymous_function(&sig)
        .map_err(|e| failed(e.to_string()))?;
    module
        .define_function(id, &mut ctx)
        .map_err(|e| failed(e.to_string()))?;
    module.clear_context(&mut ctx);
    Ok(id)
}
