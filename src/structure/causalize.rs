//! Causalization: reads the DAE after alias elimination and writes the [`SortedSystem`]:
//! which variables are states, and the blocks that compute every other unknown (and the
//! derivatives of the states) from the states, the discrete variables and time, in
//! evaluation order. Structural work is on integer ids (`graph`); expressions are touched
//! only to decide solvability and to solve.

use super::dae::{Dae, Role};
use super::error::{Culprit, StructureError, StructureErrorKind as Kind};
use super::graph::{self, Incidence, Matching};
use super::index::reduce_index;
use super::unknowns::{Unknown, Unknowns};
use crate::flat::{FlatModel, VarId};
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
    /// The derivative variables index reduction added (`der(x)` where `der(der(x))` is
    /// needed), with ids after the model's variables: the model extended by them
    /// ([`super::with_auxiliary`]) names every variable of the system.
    pub auxiliary: Vec<crate::flat::Variable>,
}

/// Sorts the continuous equations of `dae`.
/// Sorts the continuous equations of `dae`; when they cannot be matched, reduces the
/// index first (which appends differentiated equations to `dae`).
pub fn causalize(dae: &mut Dae, model: &FlatModel) -> Result<SortedSystem, StructureError> {
    let flags = dae.state_flags();
    let mut unknowns = Unknowns::new(dae, &flags);
    let mut states: Vec<VarId> = (0..dae.roles.len())
        .filter(|v| flags[*v] && dae.roles[*v] == Role::Unknown)
        .map(|v| VarId(v as u32))
        .collect();
    let mut solutions = Solutions::default();
    let mut incidence = incidence(dae, &unknowns, &mut solutions);
    let mut matching = graph::maximum_matching(&incidence);
    let mut auxiliary = Vec::new();
    if !is_regular(&incidence, &matching) {
        if let Some(reduced) = reduce_index(dae, model, &flags)? {
            unknowns = Unknowns::from_list(dae, reduced.unknowns);
            states = reduced.states;
            auxiliary = reduced.auxiliary;
            solutions.clear();
            incidence = self::incidence(dae, &unknowns, &mut solutions);
            matching = graph::maximum_matching(&incidence);
        }
        if !is_regular(&incidence, &matching) {
            let model = super::with_auxiliary(model, &auxiliary);
            return Err(singular(dae, &model, &unknowns, &incidence, &matching));
        }
    }
    let mut blocks = Vec::new();
    for block in graph::blt(&incidence, &matching) {
        blocks.push(solve_block(dae, &unknowns, &incidence, &block, &solutions));
    }
    Ok(SortedSystem {
        states,
        blocks,
        auxiliary,
    })
}

fn is_regular(incidence: &Incidence, matching: &Matching) -> bool {
    matching.is_perfect() && incidence.n_eqs() == incidence.n_vars
}

/// How each equation can be solved for each unknown in it, found once (solving is the
/// expensive part of causalization). Only looked up, so hash order never matters.
type Solutions = rustc_hash::FxHashMap<(u32, u32), Solvability>;

/// Equation → unknowns, each row with the unknowns the equation can be solved for
/// explicitly (linear, constant coefficient) first.
fn incidence(dae: &mut Dae, unknowns: &Unknowns, solutions: &mut Solutions) -> Incidence {
    let mut inc = Incidence::new(unknowns.len());
    let mut stamp = vec![u32::MAX; dae.graph.len()];
    let (mut inner, mut counter) = (vec![u32::MAX; dae.graph.len()], 0u32);
    for e in 0..dae.equations.len() {
        let expr = dae.equations[e].expr;
        let found = unknowns.in_expression(&dae.graph, expr, &mut stamp, e as u32);
        let mut ranked: Vec<(u8, u32)> = Vec::with_capacity(found.len());
        for &u in &found {
            counter += 1;
            let solution = match explicit_form(dae, unknowns, expr, u, &mut inner, counter) {
                Some(solution) => solution,
                None => solve_for_node(&mut dae.graph, expr, unknowns.node(u)),
            };
            ranked.push((rank(dae, &solution), u));
            solutions.insert((e as u32, u), solution);
        }
        ranked.sort_by_key(|(r, u)| (std::cmp::Reverse(*r), *u));
        let found: Vec<u32> = ranked.into_iter().map(|(_, u)| u).collect();
        inc.push_row(found);
    }
    inc
}

/// The common shapes `u - b`, `b - u`, `u + b` and `c*u - b` (c a nonzero constant, `u` not
/// in `b`) solved without the general method: most equations of a circuit look like this,
/// and the general method costs several graph walks per (equation, unknown) pair.
fn explicit_form(
    dae: &mut Dae,
    unknowns: &Unknowns,
    residual: ExprId,
    u: u32,
    stamp: &mut Vec<u32>,
    mark: u32,
) -> Option<Solvability> {
    use crate::symbolic::Node;
    let node = unknowns.node(u);
    let g = &dae.graph;
    let (scale, other, negate) = match *g.node(residual) {
        Node::Sub(a, b) if a == node => (1.0, b, false),
        Node::Sub(a, b) if b == node => (1.0, a, false),
        Node::Add(a, b) if a == node => (1.0, b, true),
        Node::Add(a, b) if b == node => (1.0, a, true),
        Node::Sub(a, b) => match *g.node(a) {
            Node::Mul(c, x) if x == node && g.as_const(c).is_some_and(|c| c != 0.0) => {
                (g.as_const(c)?, b, false)
            }
            // A tunable coefficient, as a constant one (divided by at run time).
            Node::Mul(c, x) if x == node && g.is_tunable(c) => {
                return tunable_form(dae, unknowns, (u, c, b), stamp, mark);
            }
            _ => return None,
        },
        _ => return None,
    };
    // `mark` is new for every call, so the walk visits `other` afresh.
    if unknowns.in_expression(g, other, stamp, mark).contains(&u) {
        return None;
    }
    let g = &mut dae.graph;
    let value = if negate { g.neg(other) } else { other };
    let coefficient = g.constant(scale);
    let value = if scale == 1.0 {
        value
    } else {
        g.div(value, coefficient)
    };
    Some(Solvability::Linear { value, coefficient })
}

/// `c*u - b` with `c` a tunable parameter expression: `u = b / c`, as [`explicit_form`]
/// solves it for a constant `c`.
fn tunable_form(
    dae: &mut Dae,
    unknowns: &Unknowns,
    (u, coefficient, other): (u32, ExprId, ExprId),
    stamp: &mut Vec<u32>,
    mark: u32,
) -> Option<Solvability> {
    if unknowns
        .in_expression(&dae.graph, other, stamp, mark)
        .contains(&u)
    {
        return None;
    }
    let value = dae.graph.div(other, coefficient);
    Some(Solvability::Linear { value, coefficient })
}

/// How well an equation can be solved for an unknown: 2 linear with a coefficient fixed
/// during a run (a constant or tunable parameters), 1 linear, 0 not.
fn rank(dae: &Dae, solution: &Solvability) -> u8 {
    match *solution {
        Solvability::Linear { coefficient, .. } if dae.graph.is_run_constant(coefficient) => 2,
        Solvability::Linear { .. } => 1,
        _ => 0,
    }
}

fn solve_block(
    dae: &Dae,
    unknowns: &Unknowns,
    inc: &Incidence,
    block: &graph::Block,
    solutions: &Solutions,
) -> SolvedBlock {
    if let ([e], [u]) = (block.eqs.as_slice(), block.vars.as_slice()) {
        let residual = dae.equations[*e as usize].expr;
        let unknown = unknowns.get(*u);
        return match solutions
            .get(&(*e, *u))
            .copied()
            .unwrap_or(Solvability::Nonlinear)
        {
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
    SolvedBlock::Torn(tear_block(dae, unknowns, inc, block, solutions))
}

fn tear_block(
    dae: &Dae,
    unknowns: &Unknowns,
    inc: &Incidence,
    block: &graph::Block,
    solutions: &Solutions,
) -> TornSystem {
    let in_block: std::collections::BTreeSet<u32> = block.vars.iter().copied().collect();
    let mut solved = std::collections::BTreeMap::new();
    let mut safe = std::collections::BTreeSet::new();
    for (&e, row) in block.eqs.iter().map(|e| (e, &inc.rows[*e as usize])) {
        for &u in row.iter().filter(|u| in_block.contains(u)) {
            if let Some(Solvability::Linear { value, coefficient }) = solutions.get(&(e, u)) {
                solved.insert((e, u), *value);
                if divides_safely(dae, *coefficient) {
                    safe.insert((e, u));
                }
            }
        }
    }
    let linear = block.eqs.iter().all(|&e| {
        let row = &inc.rows[e as usize];
        row.iter()
            .filter(|u| in_block.contains(u))
            .all(|u| solved.contains_key(&(e, *u)))
    });
    let solvable = |e: u32, u: u32| safe.contains(&(e, u));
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

/// Whether the loop may solve an equation for an unknown by dividing by `coefficient`: only
/// a coefficient fixed during the run. One that reads the loop's own unknowns is 0 wherever
/// they are (`p = v*i` solved for `i` divides by `v`, a tearing variable that starts at 0);
/// one computed outside the loop can be 0 too (a rotation matrix's `sin(phi)` at phi = 0,
/// the MSL's `Rotator` in a motor model): an infinite residual, where Newton cannot begin.
/// Such an equation is a residual or solved for another unknown; the loop's linear solve
/// pivots instead of dividing blindly.
fn divides_safely(dae: &Dae, coefficient: ExprId) -> bool {
    dae.graph.is_run_constant(coefficient)
}

/// The structural singularity as an error: the over-determined equations and the
/// under-determined unknowns.
fn singular(
    dae: &Dae,
    model: &FlatModel,
    unknowns: &Unknowns,
    inc: &Incidence,
    m: &Matching,
) -> StructureError {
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
        .unwrap_or_default();
    StructureError::new(
        Kind::Singular {
            over_equations,
            under_variables,
        },
        origin,
    )
}
