//! The native backend (`--backend jit`): every tape of a compiled model (the segments'
//! right-hand sides and torn-block residuals, the discrete tape with its zero-crossings and
//! asserts, the initial equations) compiled by Cranelift to machine code over the same slot
//! arrays the interpreter uses, and attached to the tape ([`Tape::set_native`]), which then
//! runs it in place of the interpreter. The interpreter stays the portable fallback and the
//! oracle: the native code computes the same IEEE operations in the same order (Cranelift
//! neither fuses multiply-adds nor reassociates), and everything not inline calls the
//! interpreter's own functions (`env`), so both agree bit for bit (`tests/jit.rs`).
//! The default backend compiles in the background while the run starts on the interpreter
//! and attaches the code to each tape when ready (`background`); `jit-sync` compiles first.
//!
//! Shape, chosen by measurement (benches/simulate.rs, the orifice/volume chain): per tape
//! and kind (values; values with tangents) one function, registers as SSA values; a tape
//! longer than `PIECE` instructions is cut into several run in order (`split`), because
//! Cranelift's compile time grows faster than the function (docs/performance.md 3.1), and
//! the pieces are compiled in parallel. The RHS per call, measured on 2 shared cores (load 10-25, so absolute
//! numbers vary 2x between runs; the ratios are within one run): tape/JIT 6-8x at 100 to
//! 10,000 volumes, JIT/hand-written 2.3x at 100 and 5x at 10,000 volumes (the rest is the
//! engine around the tape: the state copied into 3n slots, the segments' loop). The cost is
//! the compile time, about linear in the tape: 78 ms at 100 volumes, 0.65 s at 1,000, 4.7 s
//! at 10,000 (opt_level none with constants materialised at their uses: 2-3x less than
//! opt_level speed with constants at the entry, for equal run time within the noise).
//! Reads the compiled model; writes only its tapes' native code.

mod background;
mod codegen;
mod env;
mod native;
mod split;
#[cfg(test)]
mod tests;

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, Weak};

pub use background::{Attachment, Background, Finished, compile_detached, start as background};
pub use native::{NativeCode, PIECE, compile_tapes, compile_tapes_cut};

use crate::runtime::CompiledModel;
use crate::symbolic::{NativeTape, Tape};

/// How tapes are evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Backend {
    /// The interpreter (`symbolic::tape_eval`).
    Tape,
    /// Native code compiled by Cranelift on a background thread, attached to each tape
    /// when ready; until then the interpreter runs it (the default: ready at once, and
    /// faster once attached; the same results, see `background`).
    #[default]
    Jit,
    /// Native code compiled before the run starts (benches; notes name any tape left to
    /// the interpreter).
    JitSync,
}

/// Native code already compiled, by tape id: the copies of one compiled model a sweep runs
/// (the same tapes, cloned) share it.
static COMPILED: Mutex<BTreeMap<u64, Weak<NativeCode>>> = Mutex::new(BTreeMap::new());

/// Attaches native code of `backend` to every tape of `model` (or, for [`Backend::Tape`],
/// removes it; for [`Backend::Jit`], starts compiling it in the background). Returns a
/// note for each tape left to the interpreter, naming why (none in the background).
pub fn select(model: &mut CompiledModel, backend: Backend) -> Vec<String> {
    match backend {
        Backend::Tape => {
            named_tapes_mut(model).for_each(|(_, t)| t.set_native(None));
            Vec::new()
        }
        Backend::JitSync => attach(named_tapes_mut(model).collect()),
        Backend::Jit => {
            drop(background::start(model));
            Vec::new()
        }
    }
}

/// Every tape of `model` with its name in notes: the segments', the discrete tape, the
/// initial equations.
fn named_tapes(model: &CompiledModel) -> Vec<(String, &Tape)> {
    let segments = model.segments.iter().enumerate();
    let mut tapes: Vec<(String, &Tape)> = segments
        .map(|(i, s)| (format!("segment {i}"), &s.tape))
        .collect();
    tapes.push(("the discrete tape".to_string(), &model.discrete));
    tapes.push(("the initial equations".to_string(), &model.initial));
    tapes
}

/// [`named_tapes`], to change.
fn named_tapes_mut(model: &mut CompiledModel) -> impl Iterator<Item = (String, &mut Tape)> {
    let segments = model.segments.iter_mut().enumerate();
    let segments = segments.map(|(i, s)| (format!("segment {i}"), &mut s.tape));
    segments.chain([
        ("the discrete tape".to_string(), &mut model.discrete),
        ("the initial equations".to_string(), &mut model.initial),
    ])
}

fn attach(mut tapes: Vec<(String, &mut Tape)>) -> Vec<String> {
    let mut cache = COMPILED.lock().unwrap_or_else(|e| e.into_inner());
    cache.retain(|_, w| w.strong_count() > 0);
    let mut missing = Vec::new();
    for (i, (_, tape)) in tapes.iter_mut().enumerate() {
        match cache.get(&tape.id()).and_then(Weak::upgrade) {
            Some(code) => tape.set_native(Some(code as Arc<dyn NativeTape>)),
            None if !tape.is_native() => missing.push(i),
            None => {}
        }
    }
    let batch: Vec<&Tape> = missing.iter().map(|&i| &*tapes[i].1).collect();
    let mut notes = Vec::new();
    match compile_tapes(&batch) {
        Ok(results) => {
            for (&i, result) in missing.iter().zip(results) {
                let (name, tape) = &mut tapes[i];
                match result {
                    Ok(code) => {
                        cache.insert(tape.id(), Arc::downgrade(&code));
                        tape.set_native(Some(code as Arc<dyn NativeTape>));
                    }
                    Err(why) => notes.push(format!(
                        "--backend jit: {name} runs on the tape interpreter: {}",
                        why.0
                    )),
                }
            }
        }
        Err(e) => notes.push(format!(
            "--backend jit: the tape interpreter runs every tape: {e}"
        )),
    }
    notes
}
