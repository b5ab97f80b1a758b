//! The structural passes in order: lowering, alias elimination, causalization. Reads the
//! flat model; returns everything the runtime and `--emit blt` need.

use super::alias::{Alias, eliminate_aliases};
use super::causalize::{SortedSystem, causalize};
use super::dae::WhenAction;
use super::dae::{Dae, Role};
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
    always_states_can_be_states(&dae, &sorted, model)?;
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

/// `stateSelect = StateSelect.always` asks for a state (spec 4.9.7.1). It contradicts the
/// model (E0512) on a variable assigned in a when-clause, and on one the state selection
/// left out whose value depends on no state (`x = time`): no choice of states makes it
/// one. A variable computed from states that hydrosim did not choose is not refused.
fn always_states_can_be_states(
    dae: &Dae,
    sorted: &SortedSystem,
    model: &FlatModel,
) -> Result<(), StructureError> {
    let n = model.variables.len();
    let always = |v: usize| {
        dae.state_select[v] == crate::flat::StateSelect::Always
            && matches!(dae.roles[v], Role::Unknown | Role::Discrete)
            && !sorted.states.contains(&crate::flat::VarId(v as u32))
    };
    let wanted: Vec<usize> = (0..n).filter(|&v| always(v)).collect();
    if wanted.is_empty() {
        return Ok(());
    }
    let on_states = depends_on_states(dae, sorted, n);
    let contradiction = |v: &usize| dae.roles[*v] == Role::Discrete || !on_states[*v];
    match wanted.into_iter().find(contradiction) {
        Some(v) => {
            let var = &model.variables[v];
            let kind = StructureErrorKind::AlwaysNotState {
                name: var.name.clone(),
            };
            Err(StructureError::new(kind, var.origin.clone()))
        }
        None => Ok(()),
    }
}

/// Per variable: whether the sorted blocks compute it from a state (directly or through
/// the blocks before it). The states themselves are.
fn depends_on_states(dae: &Dae, sorted: &SortedSystem, n: usize) -> Vec<bool> {
    let mut on = vec![false; n];
    for s in &sorted.states {
        on[s.0 as usize] = true;
    }
    for block in &sorted.blocks {
        let (unknowns, exprs) = super::continuity::block_parts(block);
        let mut reads = false;
        for e in exprs {
            dae.graph.visit(e, &mut |node| {
                if let crate::symbolic::Node::Var(v) | crate::symbolic::Node::Der(v) = node {
                    reads |= on.get(v.0 as usize).copied().unwrap_or(false);
                }
            });
        }
        for u in unknowns {
            if let super::unknowns::Unknown::Var(v) = u
                && let Some(flag) = on.get_mut(v.0 as usize)
            {
                *flag |= reads;
            }
        }
    }
    on
}
