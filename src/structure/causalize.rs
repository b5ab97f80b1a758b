//! Causalization: reads the DAE after alias elimination and writes the [`SortedSystem`]:
//! which variables are states, and the blocks that compute every other unknown (and the
//! derivatives of the states) from the states, the discrete variables and time, in
//! evaluation order. Structural work is on integer ids (`graph`); expressions are touched
//! only to decide solvability and to solve.

use super::dae::{Dae, Role};
use super::error::{Culprit, StructureError, StructureErrorKind as Kind};
use super::graph::{self, Incidence, Matching};
use super::unknowns::{Unknown, Unknowns};
use crate::flat::{FlatModel, Origin};
use crate::symbolic::{ExprId, Solvability, solve_for_node};

/// One block of the sorted system.
#[derive(Clone, Debug, PartialEq)]
pub enum SolvedBlock {
    /// `unknown := value`.
    Explicit {
        unknown: Unknown,
        value: ExprId,
        equation: usize,
    },
    /// `residual(unknown) = 0`, solved by Newton's method in one variable.
    Implicit {
        unknown: Unknown,
        residual: ExprId,
        equation: usize,
    },
    /// An algebraic loop: Newton on the tearing variables; the inner assignments are
    /// evaluated in order for given tearing values, then the residuals.
    Torn(TornSystem),
}

#[derive(Clone, Debug, PartialEq)]
pub struct TornSystem {
    pub tear: Vec<Unknown>,
    pub inner: Vec<(Unknown, ExprId, usize)>,
    pub residuals: Vec<(ExprId, usize)>,
    /// Every equation of the loop is linear in the loop's unknowns: Newton's first step is
    /// the exact solution.
    pub linear: bool,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct SortedSystem {
    /// The continuous states, in the order of the state vector.
    pub states: Vec<crate::flat::VarId>,
    pub blocks: Vec<SolvedBlock>,
}

/// Sorts the continuous equations of `dae`.
pub fn causalize(dae: &mut Dae, model: &FlatModel) -> Result<SortedSystem, StructureError> {
    let states = dae.state_flags();
    let unknowns = Unknowns::new(dae, &states);
    let incidence = incidence(dae, &unknowns);
    let matching = graph::maximum_matching(&incidence);
    if !matching.is_perfect() || incidence.n_eqs() != incidence.n_vars {
        return Err(singular(dae, model, &unknowns, &incidence, &matching));
    }
    let mut blocks = Vec::new();
    for block in graph::blt(&incidence, &matching) {
        blocks.push(solve_block(dae, &unknowns, &incidence, &block));
    }
    let states = (0..dae.roles.len())
        .filter(|v| states[*v] && dae.roles[*v] == Role::Unknown)
        .map(|v| crate::flat::VarId(v as u32))
        .collect();
    Ok(SortedSystem { states, blocks })
}

/// Equation → unknowns, each row with the unknowns the equation can be solved for
/// explicitly (linear, constant coefficient) first.
fn incidence(dae: &mut Dae, unknowns: &Unknowns) -> Incidence {
    let mut inc = Incidence::new(unknowns.len());
    let mut stamp = vec![u32::MAX; dae.graph.len()];
    for e in 0..dae.equations.len() {
        let expr = dae.equations[e].expr;
        let found = unknowns.in_expression(&dae.graph, expr, &mut stamp, e as u32);
        let mut ranked: Vec<(u8, u32)> = found.iter().map(|u| (rank(dae, expr, unknowns.node(*u)), *u)).collect();
        ranked.sort_by_key(|(r, u)| (std::cmp::Reverse(*r), *u));
        let found: Vec<u32> = ranked.into_iter().map(|(_, u)| u).collect();
        inc.push_row(found);
    }
    inc
}

/// How well `residual` can be solved for `unknown`: 2 linear with a constant coefficient,
/// 1 linear, 0 not.
fn rank(dae: &mut Dae, residual: ExprId, unknown: ExprId) -> u8 {
    match solve_for_node(&mut dae.graph, residual, unknown) {
        Solvability::Linear { coefficient, .. } if dae.graph.as_const(coefficient).is_some() => 2,
        Solvability::Linear { .. } => 1,
        _ => 0,
    }
}

fn solve_block(dae: &mut Dae, unknowns: &Unknowns, inc: &Incidence, block: &graph::Block) -> SolvedBlock {
    if let ([e], [u]) = (block.eqs.as_slice(), block.vars.as_slice()) {
        let residual = dae.equations[*e as usize].expr;
        let unknown = unknowns.get(*u);
        return match solve_for_node(&mut dae.graph, residual, unknowns.node(*u)) {
            Solvability::Linear { value, .. } => SolvedBlock::Explicit {
                unknown,
                value,
                equation: *e as usize,
            },
            _ => SolvedBlock::Implicit {
                unknown,
                residual,
                equation: *e as usize,
            },
        };
    }
    SolvedBlock::Torn(tear_block(dae, unknowns, inc, block))
}

fn tear_block(dae: &mut Dae, unknowns: &Unknowns, inc: &Incidence, block: &graph::Block) -> TornSystem {
    let mut solved = std::collections::BTreeMap::new();
    for (&e, row) in block.eqs.iter().map(|e| (e, &inc.rows[*e as usize])) {
        for &u in row.iter().filter(|u| block.vars.contains(u)) {
            let residual = dae.equations[e as usize].expr;
            if let Solvability::Linear { value, .. } = solve_for_node(&mut dae.graph, residual, unknowns.node(u)) {
                solved.insert((e, u), value);
            }
        }
    }
    let linear = block.eqs.iter().all(|&e| {
        let row = &inc.rows[e as usize];
        row.iter().filter(|u| block.vars.contains(u)).all(|u| solved.contains_key(&(e, *u)))
    });
    let solvable = |e: u32, u: u32| solved.contains_key(&(e, u));
    let priority = |u: u32| unknowns.tear_priority(dae, u);
    let torn = graph::tear(block, inc, &solvable, &priority);
    TornSystem {
        tear: torn.tear_vars.iter().map(|u| unknowns.get(*u)).collect(),
        inner: torn
            .inner
            .iter()
            .map(|&(e, u)| (unknowns.get(u), solved[&(e, u)], e as usize))
            .collect(),
        residuals: torn
            .residual_eqs
            .iter()
            .map(|&e| (dae.equations[e as usize].expr, e as usize))
            .collect(),
        linear,
    }
}

/// The structural singularity as an error: the over-determined equations and the
/// under-determined unknowns.
fn singular(dae: &Dae, model: &FlatModel, unknowns: &Unknowns, inc: &Incidence, m: &Matching) -> StructureError {
    let parts = graph::singular_parts(inc, m);
    let equation = |e: &u32| Culprit {
        text: super::text::equation_text(dae, model, dae.equations[*e as usize].expr),
        origin: dae.equations[*e as usize].origin.clone(),
    };
    let variable = |u: &u32| Culprit {
        text: unknowns.name(model, *u),
        origin: model.variable(unknowns.get(*u).var()).origin.clone(),
    };
    let over_equations: Vec<Culprit> = parts.over_determined_eqs.iter().map(equation).collect();
    let under_variables: Vec<Culprit> = parts.under_determined_vars.iter().map(variable).collect();
    let origin = over_equations
        .first()
        .or(under_variables.first())
        .map(|c| c.origin.clone())
        .unwrap_or_else(Origin::default);
    StructureError::new(
        Kind::Singular {
            over_equations,
            under_variables,
        },
        origin,
    )
}
