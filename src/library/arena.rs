//! An append-only arena: entries added through a shared reference keep their addresses, so
//! the classes and parsed files of a library can grow while instantiation holds references
//! into them.
//!
//! Reads nothing; changes only itself. Entry `i` lives in a chunk that never moves: chunk
//! `k` holds `FIRST << k` entries, each a `OnceCell` set once. No `unsafe`.

use std::cell::{Cell, OnceCell};

/// Entries in the first chunk; each later chunk is twice the one before.
const FIRST: usize = 64;
/// Chunks: room for `FIRST * (2^CHUNKS - 1)` entries.
const CHUNKS: usize = 40;

pub(crate) struct Arena<T> {
    chunks: [OnceCell<Box<[OnceCell<T>]>>; CHUNKS],
    len: Cell<usize>,
}

impl<T> Default for Arena<T> {
    fn default() -> Arena<T> {
        Arena {
            chunks: std::array::from_fn(|_| OnceCell::new()),
            len: Cell::new(0),
        }
    }
}

/// The chunk of entry `index`, and its place in that chunk.
fn locate(index: usize) -> (usize, usize) {
    let slot = index / FIRST + 1;
    let chunk = (usize::BITS - 1 - slot.leading_zeros()) as usize;
    (chunk, index - FIRST * ((1 << chunk) - 1))
}

impl<T> Arena<T> {
    pub fn len(&self) -> usize {
        self.len.get()
    }

    /// Adds an entry; returns its index.
    pub fn push(&self, value: T) -> usize {
        let index = self.len.get();
        let (chunk, at) = locate(index);
        let cells = self.chunks[chunk]
            .get_or_init(|| (0..FIRST << chunk).map(|_| OnceCell::new()).collect());
        if cells[at].set(value).is_err() {
            unreachable!("arena slot {index} filled twice");
        }
        self.len.set(index + 1);
        index
    }

    /// Entry `index`; panics past the end, like a slice.
    pub fn get(&self, index: usize) -> &T {
        let (chunk, at) = locate(index);
        let cells = self.chunks[chunk].get().expect("arena index in bounds");
        cells[at].get().expect("arena index in bounds")
    }
}

impl<T: std::fmt::Debug> std::fmt::Debug for Arena<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list()
            .entries((0..self.len()).map(|i| self.get(i)))
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_keep_their_place_while_the_arena_grows() {
        let arena = Arena::default();
        let first: &String = {
            arena.push("zero".to_string());
            arena.get(0)
        };
        for i in 1..10_000 {
            assert_eq!(arena.push(i.to_string()), i);
        }
        assert_eq!(first, "zero");
        assert_eq!(arena.get(9_999), "9999");
        assert_eq!(arena.get(64), "64");
        assert_eq!(arena.len(), 10_000);
    }

    #[test]
    fn chunks_double() {
        assert_eq!(locate(0), (0, 0));
        assert_eq!(locate(63), (0, 63));
        assert_eq!(locate(64), (1, 0));
        assert_eq!(locate(191), (1, 127));
        assert_eq!(locate(192), (2, 0));
    }
}
