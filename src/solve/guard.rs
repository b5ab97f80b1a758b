//! Panics inside the numeric library become run failures: [`guarded`] runs a closure,
//! catches a panic, and returns its message (with the source location) as data. While a
//! guarded closure runs on a thread, the panic hook stays silent for it (the failure is
//! reported as a diagnostic instead); panics elsewhere reach the previous hook unchanged.
//! Reads and changes nothing else.

use std::cell::{Cell, RefCell};
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

thread_local! {
    static GUARDED: Cell<bool> = const { Cell::new(false) };
    static MESSAGE: RefCell<Option<String>> = const { RefCell::new(None) };
}

static HOOK: Once = Once::new();

fn install_hook() {
    HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !GUARDED.with(Cell::get) {
                return previous(info);
            }
            let payload = info.payload();
            let text = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".into());
            let place = info
                .location()
                .map(|l| format!(" (at {}:{})", short_path(l.file()), l.line()))
                .unwrap_or_default();
            MESSAGE.with(|m| *m.borrow_mut() = Some(format!("{text}{place}")));
        }));
    });
}

/// The part of a source path from the crate directory on (`diffsol-0.19.0/src/...`):
/// the registry's absolute path says nothing to a user.
fn short_path(file: &str) -> &str {
    file.rfind("/diffsol-").map_or(file, |i| &file[i + 1..])
}

/// Runs `f`; a panic inside it is returned as `Err(message)`.
pub(crate) fn guarded<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    install_hook();
    let was = GUARDED.with(|g| g.replace(true));
    let result = panic::catch_unwind(AssertUnwindSafe(f));
    GUARDED.with(|g| g.set(was));
    result.map_err(|_| {
        MESSAGE
            .with(|m| m.borrow_mut().take())
            .unwrap_or_else(|| "a panic without a message".into())
    })
}

#[cfg(test)]
mod tests {
    use super::guarded;

    #[test]
    fn a_panic_becomes_its_message() {
        let r: Result<(), String> = guarded(|| panic!("boom {}", 7));
        let message = r.unwrap_err();
        assert!(message.starts_with("boom 7 (at "), "{message}");
    }

    #[test]
    fn a_value_passes_through() {
        assert_eq!(guarded(|| 41 + 1), Ok(42));
    }
}
