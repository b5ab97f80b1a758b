//! The structural passes in order: lowering, alias elimination, causalization. Reads the
//! flat model; returns everything the runtime and `--emit blt` need.

use super::alias::{Alias, eliminate_aliases};
use super::causalize::{SortedSystem, causalize};
use super::dae::Dae;
use super::error::StructureError;
use super::init::{InitSystem, initialization};
use super::lower::lower;
use crate::flat::FlatModel;

pub struct Analysis {
    pub dae: Dae,
    pub aliases: Vec<Alias>,
    pub sorted: SortedSystem,
    pub init: InitSystem,
}

pub fn analyse(model: &FlatModel) -> Result<Analysis, StructureError> {
    let mut dae = lower(model)?;
    let aliases = eliminate_aliases(&mut dae, model)?;
    let sorted = causalize(&mut dae, model)?;
    let init = initialization(&mut dae, &sorted, model)?;
    Ok(Analysis {
        dae,
        aliases,
        sorted,
        init,
    })
}
