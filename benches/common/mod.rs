//! Shared by the bench binaries.

use std::time::{Duration, Instant};

/// The best of `runs` timed runs of `f`: the least disturbed by the rest of the machine.
pub fn best_of(runs: usize, mut f: impl FnMut()) -> Duration {
    (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .min()
        .unwrap()
}
