//! The when-clauses of the clocked partitions: each equation of a partition is oriented
//! `v = expression` (for the variable of its partition it determines), and all partitions of
//! one base clock share one when-clause on `sample` of the finest grid of their ticks, each
//! assignment guarded by its own partition's ticks. Sharing one clause makes a sub-clock
//! that ticks with its source read the source's value of the same tick: the assignments are
//! sorted so that each reads the values the others give at this tick.
//!
//! Reads the oriented equations and the clocks; returns the when-equations or a fault.

use super::rewrite::{clocked, reads_now, ticking};
use super::scan::{Clock, Fault};
use super::ticks::{Rat, Ticks};
use crate::flat::{BuiltinCall as B, Equation, EquationKind, FlatExpr, Origin, VarId};

/// One equation of a clocked partition, oriented.
pub(super) struct Assignment {
    pub var: VarId,
    pub value: FlatExpr,
    pub clock: Clock,
    pub origin: Origin,
}

fn unsupported(what: &str) -> Fault {
    Fault::Unsupported(what.to_string())
}

/// The when-equations of all assignments, one per base clock, in order of first appearance.
pub(super) fn when_clauses(assignments: Vec<Assignment>) -> Result<Vec<Equation>, (Fault, Origin)> {
    let mut groups: Vec<(FlatExpr, Vec<Assignment>)> = Vec::new();
    for a in assignments {
        match groups.iter_mut().find(|(base, _)| *base == a.clock.base) {
            Some((_, members)) => members.push(a),
            None => groups.push((a.clock.base.clone(), vec![a])),
        }
    }
    groups
        .into_iter()
        .map(|(base, members)| clause(base, members))
        .collect()
}

/// The when-equation of the partitions on one base clock.
fn clause(base: FlatExpr, members: Vec<Assignment>) -> Result<Equation, (Fault, Origin)> {
    let origin = members[0].origin.clone();
    let fail = |f: Fault| (f, origin.clone());
    let grid = grid(&members).ok_or_else(|| {
        fail(unsupported(
            "clock factors whose ticks overflow 64-bit rationals",
        ))
    })?;
    if grid.start < Rat::ZERO {
        return Err(fail(unsupported(
            "`backSample` ticking before the first tick of its base clock",
        )));
    }
    let grid = Clock { base, ticks: grid };
    let mut body = Vec::new();
    for a in &members {
        let mut value = a.value.clone();
        clocked(&mut value, &a.clock);
        if a.clock.ticks != grid.ticks {
            // Between this partition's own ticks the variable keeps its value.
            value = FlatExpr::If {
                branches: vec![(ticking(&a.clock), value)],
                otherwise: Box::new(FlatExpr::Builtin(B::Pre, vec![FlatExpr::Var(a.var)])),
            };
        }
        body.push((a.var, value, a.origin.clone()));
    }
    let body = sorted(body).map_err(fail)?;
    let body = body
        .into_iter()
        .map(|(v, value, origin)| Equation {
            kind: EquationKind::Equal(FlatExpr::Var(v), value),
            origin,
        })
        .collect();
    let condition = ticking(&grid);
    Ok(Equation {
        kind: EquationKind::When {
            branches: vec![(condition, body)],
        },
        origin,
    })
}

/// The coarsest ticks on which every member's ticks lie.
fn grid(members: &[Assignment]) -> Option<Ticks> {
    let mut start = members[0].clock.ticks.start;
    let mut step = Rat::ZERO;
    for a in members {
        let t = a.clock.ticks;
        start = start.min(t.start);
        step = step.gcd(t.interval)?;
    }
    for a in members {
        step = step.gcd(a.clock.ticks.start.sub(start)?)?;
    }
    Some(Ticks {
        start,
        interval: step,
    })
}

type Assign = (VarId, FlatExpr, Origin);

/// The assignments in an order where each comes after those whose variables it reads at
/// this tick (original order among independent ones).
fn sorted(body: Vec<Assign>) -> Result<Vec<Assign>, Fault> {
    let n = body.len();
    let deps: Vec<Vec<usize>> = body
        .iter()
        .map(|(_, value, _)| {
            let mut reads = Vec::new();
            reads_now(value, &mut reads);
            let mut d: Vec<usize> = (0..n).filter(|j| reads.contains(&body[*j].0)).collect();
            d.dedup();
            d
        })
        .collect();
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = (0..n).find(|&i| !done[i] && deps[i].iter().all(|&j| done[j] || j == i));
        let Some(i) = next else {
            return Err(unsupported(
                "algebraic loops in a clocked partition (equations that read each other's value at one tick)",
            ));
        };
        if deps[i].contains(&i) {
            return Err(unsupported(
                "implicit equations of a clocked partition (a variable that its own equation reads at the tick)",
            ));
        }
        done[i] = true;
        order.push(i);
    }
    let mut slots: Vec<Option<Assign>> = body.into_iter().map(Some).collect();
    Ok(order.into_iter().filter_map(|i| slots[i].take()).collect())
}

/// Orients the equations `lhs = rhs` of the clocked partitions: each determines one
/// variable of its partition, written alone on one side. Forced choices first (one side
/// left open), then the left side.
pub(super) fn orient(
    equations: Vec<(FlatExpr, FlatExpr, Clock, Origin, Vec<VarId>)>,
) -> Result<Vec<Assignment>, (Fault, Origin)> {
    let mut assigned: Vec<VarId> = Vec::new();
    let mut out: Vec<Option<Assignment>> = equations.iter().map(|_| None).collect();
    let side = |e: &FlatExpr, own: &[VarId], assigned: &[VarId]| match e {
        FlatExpr::Var(v) if own.contains(v) && !assigned.contains(v) => Some(*v),
        _ => None,
    };
    loop {
        let open: Vec<usize> = (0..equations.len()).filter(|i| out[*i].is_none()).collect();
        let Some(&first) = open.first() else { break };
        let options = |i: usize, assigned: &[VarId]| {
            let (l, r, _, _, own) = &equations[i];
            [side(l, own, assigned), side(r, own, assigned)]
        };
        let forced = open.iter().copied().find(|&i| {
            let [l, r] = options(i, &assigned);
            l.is_some() != r.is_some()
        });
        let pick = forced.or_else(|| {
            open.iter()
                .copied()
                .find(|&i| options(i, &assigned)[0].is_some())
        });
        let Some(i) = pick else {
            let origin = equations[first].3.clone();
            return Err((
                unsupported(
                    "clocked equations not of the form `v = expression` (an implicit equation of a clocked partition)",
                ),
                origin,
            ));
        };
        let (l, r, clock, origin, _) = &equations[i];
        let [left, right] = options(i, &assigned);
        let Some(var) = left.or(right) else { break };
        let value = if left.is_some() { r.clone() } else { l.clone() };
        assigned.push(var);
        out[i] = Some(Assignment {
            var,
            value,
            clock: clock.clone(),
            origin: origin.clone(),
        });
    }
    Ok(out.into_iter().flatten().collect())
}
