//! `--backend jit` (the default): the solver starts on the tape interpreter at once and
//! each tape runs its native code from the first evaluation after a background thread
//! has compiled it. The thread fills the tapes' shared native slots
//! ([`NativeSlot`](crate::symbolic::NativeSlot)); every evaluation reads its slot once, so
//! it runs wholly native or wholly interpreted, and as the two agree bit for bit
//! (`tests/jit.rs`), a run's results do not depend on when the code arrives
//! (`tests/jit_attach.rs` attaches it before the first step, at step k and never).
//! Nobody waits for the thread: it is detached, and it stops before its next function
//! once every tape it compiles for has been dropped (a run that ended first). It compiles
//! one function after another on its own thread (not on rayon's pool, which a sweep's
//! points may hold), leaving the other core to the solver.
//! Reads the compiled model; writes only its tapes' native slots (and the shared cache).

use std::sync::Arc;
use std::thread::JoinHandle;

use super::native::{NativeCode, PIECE, Threads, compile_tapes_with};
use super::{COMPILED, named_tapes};
use crate::runtime::CompiledModel;
use crate::symbolic::{NativeTape, Tape, WeakSlot};

/// A tape to compile in the background: its name, a copy detached from the model's slot
/// (the copy must not keep the slot alive), and the slot to fill.
struct Pending {
    name: String,
    tape: Tape,
    slot: WeakSlot,
}

/// How a background compile ended.
#[derive(Debug, PartialEq, Eq)]
pub enum Finished {
    /// Every tape was compiled or found in the cache when the compile was asked for.
    Nothing,
    /// The tapes' code was attached (to those still alive); a note per tape left to the
    /// interpreter, naming why.
    Attached { tapes: usize, notes: Vec<String> },
    /// Every tape was dropped before the compile finished: it stopped.
    Cancelled,
}

/// The background compile of one model; dropping it detaches the thread.
pub struct Background(Option<JoinHandle<Finished>>);

impl Background {
    /// Waits for the thread (tests and benches; a run never waits).
    pub fn join(self) -> Finished {
        match self.0 {
            Some(handle) => handle.join().unwrap_or(Finished::Cancelled),
            None => Finished::Nothing,
        }
    }
}

/// Attaches the cached native code of `model`'s tapes now, and starts a thread compiling
/// the rest (those no other background compile is already working on).
pub fn start(model: &CompiledModel) -> Background {
    let mut pending = Vec::new();
    let mut cache = COMPILED.lock().unwrap_or_else(|e| e.into_inner());
    cache.retain(|_, w| w.strong_count() > 0);
    for (name, tape) in named_tapes(model) {
        let slot = tape.native_slot();
        match cache.get(&tape.id()).and_then(|w| w.upgrade()) {
            Some(code) => {
                slot.downgrade().fill(code as Arc<dyn NativeTape>);
            }
            None if !tape.is_native() && slot.request() => pending.push(Pending {
                name,
                tape: detached(tape),
                slot: slot.downgrade(),
            }),
            None => {}
        }
    }
    drop(cache);
    if pending.is_empty() {
        return Background(None);
    }
    let thread = std::thread::Builder::new().name("hydrosim-jit".into());
    Background(thread.spawn(move || compile(pending)).ok())
}

fn detached(tape: &Tape) -> Tape {
    let mut copy = tape.clone();
    copy.set_native(None);
    copy
}

/// The thread: compiles the pending tapes, then fills the slots still held.
fn compile(pending: Vec<Pending>) -> Finished {
    let cancelled = || pending.iter().all(|p| p.slot.is_dropped());
    let tapes: Vec<&Tape> = pending.iter().map(|p| &p.tape).collect();
    let results = match compile_tapes_with(&tapes, PIECE, Threads::One(&cancelled)) {
        Ok(results) => results,
        Err(_) if cancelled() => return Finished::Cancelled,
        Err(e) => {
            let note = format!("--backend jit: the tape interpreter runs every tape: {e}");
            return Finished::Attached {
                tapes: 0,
                notes: vec![note],
            };
        }
    };
    fill(&pending, results)
}

fn fill(
    pending: &[Pending],
    results: Vec<Result<Arc<NativeCode>, super::codegen::Unsupported>>,
) -> Finished {
    let mut cache = COMPILED.lock().unwrap_or_else(|e| e.into_inner());
    let (mut tapes, mut notes) = (0, Vec::new());
    for (p, result) in pending.iter().zip(results) {
        match result {
            Ok(code) => {
                cache.insert(p.tape.id(), Arc::downgrade(&code));
                tapes += usize::from(p.slot.fill(code as Arc<dyn NativeTape>));
            }
            Err(why) => notes.push(format!(
                "--backend jit: {} runs on the tape interpreter: {}",
                p.name, why.0
            )),
        }
    }
    Finished::Attached { tapes, notes }
}

/// Native code compiled for a model's tapes and not attached: [`Attachment::attach`]
/// fills their slots at a moment the caller chooses (tests attach it at step k).
pub struct Attachment(Vec<(WeakSlot, Arc<NativeCode>)>);

/// Compiles every tape of `model` now without attaching the code. `Err`: a tape that
/// does not compile, or no module for this host.
pub fn compile_detached(model: &CompiledModel) -> Result<Attachment, String> {
    let named = named_tapes(model);
    let tapes: Vec<&Tape> = named.iter().map(|(_, t)| *t).collect();
    let results = compile_tapes_with(&tapes, PIECE, Threads::All)?;
    let mut codes = Vec::new();
    for ((name, tape), result) in named.iter().zip(results) {
        let code = result.map_err(|why| format!("{name}: {}", why.0))?;
        codes.push((tape.native_slot().downgrade(), code));
    }
    Ok(Attachment(codes))
}

impl Attachment {
    /// Fills every empty slot still held by a tape: how many it filled.
    pub fn attach(&self) -> usize {
        let filled = self
            .0
            .iter()
            .filter(|(slot, code)| slot.fill(code.clone() as Arc<dyn NativeTape>));
        filled.count()
    }
}
