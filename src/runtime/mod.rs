//! The runtime: the sorted system compiled to tapes and run for the integrator. Reads the
//! structural analysis' output; the integrator (`solve`) drives it through [`SimModel`],
//! which implements `solve::OdeModel`.

mod compile;
mod delay;
mod diagnose;
mod events;
mod fold;
mod initialize;
mod loop_relations;
mod model;
mod slopes;
mod sparsity;
mod system;
mod timing;
mod tuning;

pub use compile::{Column, CompiledModel, compile};
pub use diagnose::{DomainViolation, NonFiniteSite};
pub use model::{EventFailure, SimModel};
pub use system::EvalFailure;
pub use tuning::{RetuneError, Tuning};
