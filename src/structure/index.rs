//! Index reduction: reads the DAE when its equations cannot be matched to the unknowns
//! (`der(x)` of states and the algebraic variables); runs Pantelides' algorithm on the
//! structure, appends the time derivatives of the equations it asks for to the DAE's
//! equations, and selects dummy derivatives by `stateSelect` (Mattsson–Söderlind). A
//! state whose derivative becomes a dummy is then an algebraic unknown, and so is the
//! dummy derivative. Where a variable is needed beyond its first derivative (index 3 and
//! higher), its derivatives become auxiliary variables of the DAE (`derivatives`), each
//! defined by an equation. Returns the new list of unknowns and states, and the new
//! variables.

use super::dae::{Dae, Role};
use super::derivatives::{Chains, Level};
use super::error::{StructureError, StructureErrorKind as Kind};
use super::graph::{self, Incidence};
use super::unknowns::Unknown;
use crate::flat::{FlatModel, StateSelect, VarId, Variable};
use crate::symbolic::{ExprId, Node, diff_time_with};

/// The unknowns and states after index reduction, and the auxiliary derivative variables
/// it added (their ids follow the model's variables).
pub struct Reduced {
    pub unknowns: Vec<Unknown>,
    pub states: Vec<VarId>,
    pub auxiliary: Vec<Variable>,
}

/// Pantelides' variables: `x` for every unknown and `der(x)` for every state.
fn structural_variables(dae: &Dae, states: &[bool]) -> (Vec<Level>, Vec<Option<u32>>) {
    let mut list = Vec::new();
    let mut der = Vec::new();
    for (v, role) in dae.roles.iter().enumerate() {
        if *role != Role::Unknown {
            continue;
        }
        let var = VarId(v as u32);
        list.push(Level { var, level: 0 });
        if states[v] {
            der.push(Some(list.len() as u32));
            list.push(Level { var, level: 1 });
            der.push(None);
        } else {
            der.push(None);
        }
    }
    (list, der)
}

fn leaf_of(l: Level) -> Node {
    match l.level {
        0 => Node::Var(l.var),
        _ => Node::Der(l.var),
    }
}

fn incidence(dae: &mut Dae, list: &[Level]) -> Incidence {
    let ids: Vec<ExprId> = list.iter().map(|l| dae.graph.intern(leaf_of(*l))).collect();
    let mut by_node = vec![u32::MAX; dae.graph.len()];
    for (i, id) in ids.iter().enumerate() {
        by_node[id.0 as usize] = i as u32;
    }
    let mut inc = Incidence::new(list.len());
    for eq in &dae.equations {
        let reachable = crate::symbolic::reachable_read(&dae.graph, &[eq.expr]);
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
        let below = list[of as usize];
        list.push(Level {
            var: below.var,
            level: below.level + 1,
        });
    }
    let chains = Chains::new(&list, dae, model);
    chains.rename_all(dae);
    differentiate_equations(dae, &red.eq_derivative_of, &chains)?;
    let links = chains.link_equations(dae, model);
    let selection = graph::select_states(&red, &|v| {
        priority(dae.state_select[list[v as usize].var.0 as usize])
    });
    let dummy: std::collections::BTreeSet<u32> = selection.dummy.iter().copied().collect();
    let mut unknowns = Vec::new();
    let mut chosen = Vec::new();
    for (id, l) in list.iter().enumerate() {
        match red.der[id] {
            Some(d) if !dummy.contains(&d) => chosen.push(chains.state(*l)),
            _ => unknowns.push(chains.unknown(*l)),
        }
    }
    unknowns.extend(links);
    Ok(Some(Reduced {
        unknowns,
        states: chosen,
        auxiliary: chains.variables,
    }))
}

/// How often equation `e` is differentiated: the length of its chain of `derivative_of`.
fn times_differentiated(derivative_of: &[Option<u32>], e: usize) -> usize {
    let mut k = 0;
    let mut at = e;
    while let Some(p) = derivative_of[at] {
        k += 1;
        at = p as usize;
    }
    k
}

/// Appends `d/dt` of the equations Pantelides differentiated, in its order. Discrete
/// variables are constant between events: their derivatives are zero; `der` of a variable
/// that has an auxiliary variable is that variable.
fn differentiate_equations(
    dae: &mut Dae,
    derivative_of: &[Option<u32>],
    chains: &Chains,
) -> Result<(), StructureError> {
    let roles = dae.roles.clone();
    for (e, source) in derivative_of.iter().enumerate() {
        let Some(source) = source else { continue };
        debug_assert_eq!(e, dae.equations.len());
        let original = dae.equations[*source as usize].clone();
        let mut second = |g: &mut crate::symbolic::ExprGraph, v: VarId| chains.second(g, v);
        let derivative =
            diff_time_with(&mut dae.graph, original.expr, &mut second).map_err(|err| {
                let k = times_differentiated(derivative_of, e);
                let reason = format!(
                    "{err} (index reduction differentiates this equation {k} time{})",
                    if k == 1 { "" } else { "s" }
                );
                StructureError::new(Kind::Derivative { reason }, original.origin.clone())
            })?;
        let mut map = |g: &mut crate::symbolic::ExprGraph, n: &Node| match n {
            Node::Der(v) if roles[v.0 as usize] != Role::Unknown => Some(g.constant(0.0)),
            _ => chains.rename(g, n),
        };
        let derivative = dae.graph.rewrite(&[derivative], &mut map)[0];
        dae.equations.push(super::dae::Residual {
            expr: derivative,
            origin: original.origin,
        });
    }
    Ok(())
}
