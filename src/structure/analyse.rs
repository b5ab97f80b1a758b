//! The structural passes in order: lowering, alias elimination, causalization. Reads the
//! flat model; returns everything the runtime and `--emit blt` need.

use super::alias::{Alias, eliminate_aliases};
use super::causalize::{SortedSystem, causalize};
use super::dae::Dae;
use super::dae::WhenAction;
use super::error::{StructureError, StructureErrorKind};
use super::init::{InitSystem, initialization};
use super::lower::lower_tunable;
use crate::flat::FlatModel;

pub struct Analysis {
    pub dae: Dae,
    pub aliases: Vec<Alias>,
    pub sorted: SortedSystem,
    pub init: InitSystem,
}

pub fn analyse(model: &FlatModel) -> Result<Analysis, StructureError> {
    analyse_tunable(model, &vec![false; model.variables.len()])
}

/// [`analyse`], the parameters flagged in `tunable` kept as `Param` leaves (a sweep's).
pub fn analyse_tunable(model: &FlatModel, tunable: &[bool]) -> Result<Analysis, StructureError> {
    let mut dae = lower_tunable(model, tunable)?;
    let aliases = eliminate_aliases(&mut dae, model)?;
    let sorted = causalize(&mut dae, model)?;
    let model = &with_auxiliary(model, &sorted.auxiliary);
    reinit_targets_are_states(&dae, &sorted, model)?;
    let init = initialization(&mut dae, &sorted, model)?;
    Ok(Analysis {
        dae,
        aliases,
        sorted,
        init,
    })
}

/// `model` with the derivative variables index reduction added; a copy only when there
/// are some.
pub fn with_auxiliary<'m>(
    model: &'m FlatModel,
    auxiliary: &[crate::flat::Variable],
) -> std::borrow::Cow<'m, FlatModel> {
    if auxiliary.is_empty() {
        return std::borrow::Cow::Borrowed(model);
    }
    let mut extended = model.clone();
    extended.variables.extend(auxiliary.iter().cloned());
    std::borrow::Cow::Owned(extended)
}

/// `reinit(v, e)` sets a state at an event; of any other variable it would do nothing, so it
/// is an error (E0507). Runs after causalization, which chose the states.
fn reinit_targets_are_states(
    dae: &Dae,
    sorted: &SortedSystem,
    model: &FlatModel,
) -> Result<(), StructureError> {
    for branch in dae.whens.iter().flat_map(|c| &c.branches) {
        for action in &branch.actions {
            if let WhenAction::Reinit(v, _, origin) = action
                && !sorted.states.contains(v)
            {
                let name = model.variables[v.0 as usize].name.clone();
                let kind = StructureErrorKind::ReinitNotState { name };
                return Err(StructureError::new(kind, origin.clone()));
            }
        }
    }
    Ok(())
}
