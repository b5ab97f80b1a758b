//! Index reduction: reads the DAE when its equations cannot be matched to the unknowns
//! (`der(x)` of states and the algebraic variables); runs Pantelides' algorithm on the
//! structure, appends the time derivatives of the equations it asks for to the DAE's
//! equations, and selects dummy derivatives by `stateSelect` (Mattsson–Söderlind). A
//! state whose derivative becomes a dummy is then an algebraic unknown, and so is the
//! dummy derivative. Returns the new list of unknowns and states.

use super::dae::{Dae, Role};
use super::error::{StructureError, StructureErrorKind as Kind};
use super::graph::{self, Incidence};
use super::unknowns::Unknown;
use crate::flat::{FlatModel, StateSelect, VarId};
use crate::symbolic::{ExprId, Node, diff_time_with};

/// The unknowns and states after index reduction.
pub struct Reduced {
    pub unknowns: Vec<Unknown>,
    pub states: Vec<VarId>,
}

/// Pantelides' variables: `Var(v)` for every unknown and `Der(v)` for every state.
fn structural_variables(dae: &Dae, states: &[bool]) -> (Vec<Unknown>, Vec<Option<u32>>) {
    let mut list = Vec::new();
    let mut der = Vec::new();
    for (v, role) in dae.roles.iter().enumerate() {
        if *role != Role::Unknown {
            continue;
        }
        let id = VarId(v as u32);
        list.push(Unknown::Var(id));
        if states[v] {
            der.push(Some(list.len() as u32));
            list.push(Unknown::Der(id));
            der.push(None);
        } else {
            der.push(None);
        }
    }
    (list, der)
}

fn leaf_of(u: Unknown) -> Node {
    match u {
        Unknown::Var(v) => Node::Var(v),
        Unknown::Der(v) => Node::Der(v),
    }
}

fn incidence(dae: &mut Dae, list: &[Unknown]) -> Incidence {
    let ids: Vec<ExprId> = list.iter().map(|u| dae.graph.intern(leaf_of(*u))).collect();
    let mut by_node = vec![u32::MAX; dae.graph.len()];
    for (i, id) in ids.iter().enumerate() {
        by_node[id.0 as usize] = i as u32;
    }
    let mut inc = Incidence::new(list.len());
    for eq in &dae.equations {
        let reachable = crate::symbolic::reachable(&dae.graph, &[eq.expr]);
        let mut row: Vec<u32> = reachable
            .iter()
            .filter_map(|n| {
                by_node
                    .get(n.0 as usize)
                    .copied()
                    .filter(|u| *u != u32::MAX)
            })
            .collect();
        row.sort_unstable();
        inc.push_row(row);
    }
    inc
}

fn priority(s: StateSelect) -> i32 {
    match s {
        StateSelect::Never => -2,
        StateSelect::Avoid => -1,
        StateSelect::Default => 0,
        StateSelect::Prefer => 1,
        StateSelect::Always => 2,
    }
}

pub fn reduce_index(
    dae: &mut Dae,
    model: &FlatModel,
    states: &[bool],
) -> Result<Option<Reduced>, StructureError> {
    let (mut list, mut der) = structural_variables(dae, states);
    let inc = incidence(dae, &list);
    let Ok(red) = graph::pantelides(&inc, &mut der) else {
        return Ok(None);
    };
    if red.eq_derivative_of.iter().all(Option::is_none) {
        return Ok(None);
    }
    for &(new, of) in &red.new_vars {
        debug_assert_eq!(new as usize, list.len());
        match list[of as usize] {
            Unknown::Var(v) => list.push(Unknown::Der(v)),
            Unknown::Der(v) => return Err(second_derivative(model, v)),
        }
    }
    differentiate_equations(dae, &red.eq_derivative_of)?;
    let selection = graph::select_states(&red, &|v| {
        priority(dae.state_select[list[v as usize].var().0 as usize])
    });
    let dummy: std::collections::BTreeSet<u32> = selection.dummy.iter().copied().collect();
    let mut unknowns = Vec::new();
    let mut chosen = Vec::new();
    for (id, u) in list.iter().enumerate() {
        match red.der[id] {
            Some(d) if !dummy.contains(&d) => chosen.push(u.var()),
            _ => unknowns.push(*u),
        }
    }
    Ok(Some(Reduced {
        unknowns,
        states: chosen,
    }))
}

fn second_derivative(model: &FlatModel, v: VarId) -> StructureError {
    let name = &model.variable(v).name;
    StructureError::new(
        Kind::Unsupported {
            construct: format!(
                "index reduction needs the second derivative of `{name}` (index > 2)"
            ),
        },
        model.variable(v).origin.clone(),
    )
}

/// Appends `d/dt` of the equations Pantelides differentiated, in its order. Discrete
/// variables are constant between events: their derivatives are zero.
fn differentiate_equations(
    dae: &mut Dae,
    derivative_of: &[Option<u32>],
) -> Result<(), StructureError> {
    let roles = dae.roles.clone();
    for (e, source) in derivative_of.iter().enumerate() {
        let Some(source) = source else { continue };
        debug_assert_eq!(e, dae.equations.len());
        let original = dae.equations[*source as usize].clone();
        let mut no_second = |_: &mut crate::symbolic::ExprGraph, _: VarId| None;
        let derivative =
            diff_time_with(&mut dae.graph, original.expr, &mut no_second).map_err(|err| {
                StructureError::new(
                    Kind::Derivative {
                        reason: err.to_string(),
                    },
                    original.origin.clone(),
                )
            })?;
        let mut zero_discrete = |g: &mut crate::symbolic::ExprGraph, n: &Node| match n {
            Node::Der(v) if roles[v.0 as usize] != Role::Unknown => Some(g.constant(0.0)),
            _ => None,
        };
        let derivative = dae.graph.rewrite(&[derivative], &mut zero_discrete)[0];
        dae.equations.push(super::dae::Residual {
            expr: derivative,
            origin: original.origin,
        });
    }
    Ok(())
}
