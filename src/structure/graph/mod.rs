//! Structural graph algorithms on integer ids (no expressions): reads incidence structures
//! (equation -> variables, in preference order) built by the caller and returns matchings,
//! singularity diagnoses, BLT blocks in evaluation order, torn algebraic loops and the
//! structural index reduction (Pantelides) with dummy-derivative state selection.
//!
//! Everything is deterministic (no hash-order dependence; ties go to the lowest index) and
//! iterative (explicit stacks), since systems reach ~200,000 equations.
//!
//! Typical use: build an [`Incidence`] (rows in explicit-solve preference order), run
//! [`pantelides()`] and [`select_states`] for index reduction, then on the resulting
//! square system [`maximum_matching`] (diagnose with [`singular_parts`] when it is not
//! perfect), [`blt()`] for the blocks in evaluation order and [`tear`] for each block with
//! more than one equation.

pub mod blt;
pub mod dummy;
pub mod incidence;
pub mod matching;
pub mod pantelides;
pub mod singular;
pub mod tearing;

pub use blt::{Block, blt};
pub use dummy::{StateSelection, select_states};
pub use incidence::Incidence;
pub use matching::{Matching, Visited, extend_matching, maximum_matching};
pub use pantelides::{IndexReduction, StructurallySingular, pantelides};
pub use singular::{Singularity, singular_parts};
pub use tearing::{TornBlock, tear};

#[cfg(test)]
mod testutil;
