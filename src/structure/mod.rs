//! Structural analysis: reads the flat model, writes a sorted, solvable system (states,
//! blocks in evaluation order, torn loops, the initialization system).
pub mod graph;

mod alias;
mod analyse;
mod blt_print;
mod causalize;
mod continuity;
mod dae;
mod derivatives;
mod error;
mod expr;
mod index;
mod init;
mod init_blocks;
mod lower;
mod text;
mod tunable;
mod unknowns;

pub use alias::{Alias, AliasValue, eliminate_aliases};
pub use analyse::with_auxiliary;
pub use analyse::{Analysis, analyse, analyse_tunable};
pub use blt_print::emit_blt;
pub use causalize::{SolvedBlock, SortedSystem, TornSystem, causalize};
pub use continuity::{reads_varying, varies_between_events};
pub use dae::{
    AssertCheck, Attribute, Dae, Residual, Role, TunedAttribute, WhenAction, WhenBranch, WhenClause,
};
pub use error::{Culprit, ParameterProblem, StructureError, StructureErrorKind};
pub use init::InitSystem;
pub use init_blocks::InitBlock;
pub use lower::{lower, lower_tunable};
pub use text::{equation_text, expr_text};
pub use tunable::tunable_parameters;
pub use unknowns::Unknown;
