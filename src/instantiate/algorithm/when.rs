//! When-statements at the top of a model's algorithm section (spec 11.2.7): each becomes a
//! when-equation whose branches assign the variables their statements assign, starting
//! from `pre(v)`; two when-statements assigning the same variables are one when-equation.
//!
//! Reads the statements through `algorithm`'s symbolic execution; adds to its state.

use std::collections::BTreeSet;

use crate::flat::{EquationKind, FlatExpr, VarId};
use crate::syntax::ast::Statement;

use super::State;
use crate::instantiate::Instantiator;
use crate::instantiate::expr::Locals;
use crate::instantiate::modifier::Scope;

impl<'a> Instantiator<'a> {
    /// A when-statement at the top of the section: one when-equation, each branch
    /// assigning the variables its statements assign (from `pre(v)`, spec 11.2.7).
    pub(super) fn when_statement(
        &mut self,
        branches: &'a [(crate::syntax::ast::Expr, Vec<Statement>)],
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        let mut flat = Vec::new();
        for (condition, body) in branches {
            // `when {a, b}` (or a Boolean vector) acts when any element becomes true: one
            // branch per element with the same body (spec 11.2.7, as in equations).
            let conditions = self.translate(condition, scope, locals)?;
            if conditions.dims.len() > 1 {
                let what = "a when-condition that is a Boolean matrix";
                self.unsupported(what, condition.span);
                return None;
            }
            let mut inner = State {
                values: state.values.clone(),
                in_when: true,
                ..State::default()
            };
            inner.assigned = state
                .assigned
                .union(&state.when_assigned)
                .copied()
                .collect();
            self.statements(body, scope, locals, &mut inner)?;
            if inner.order.iter().any(|v| state.assigned.contains(v)) {
                let what = "a variable assigned both inside and outside a when-statement";
                self.unsupported(what, condition.span);
                return None;
            }
            // the assignments, then the asserts and terminates of the branch (checked
            // when the when-clause acts, with the values it assigns)
            let assigned = (inner.order.iter())
                .map(|v| EquationKind::Equal(FlatExpr::Var(*v), inner.values[v].clone()));
            let equations: Vec<crate::flat::Equation> = (assigned.chain(inner.whens.clone()))
                .map(|kind| crate::flat::Equation {
                    kind,
                    origin: crate::flat::Origin::default(),
                })
                .collect();
            state.when_assigned.extend(inner.order.iter().copied());
            for c in conditions.elements {
                flat.push((self.current(c, state), equations.clone()));
            }
        }
        keep_unassigned(&mut flat, |v| self.initial_value(v, true));
        // Two when-statements of the section that assign the same variables are one
        // equation each (spec 11.1.2): the later one first, as it wins when both act.
        // Ones that assign nothing (asserts only) stay apart: each acts on its own.
        let targets = when_targets(&flat);
        let earlier = state.whens.iter_mut().find_map(|w| match w {
            EquationKind::When { branches }
                if !targets.is_empty() && when_targets(branches) == targets =>
            {
                Some(branches)
            }
            _ => None,
        });
        match earlier {
            Some(branches) => {
                flat.append(branches);
                *branches = flat;
            }
            None => state.whens.push(EquationKind::When { branches: flat }),
        }
        Some(())
    }
}

/// Every branch assigns every variable some branch assigns: one the branch's statements
/// leave alone keeps its value, `v = pre(v)` (spec 11.2.7), so `when a then x := 1;
/// elsewhen b then y := 2; end when;` is one when-equation for `x` and `y`.
fn keep_unassigned(
    branches: &mut [(FlatExpr, Vec<crate::flat::Equation>)],
    previous: impl Fn(VarId) -> FlatExpr,
) {
    let targets = when_targets(branches);
    for (_, body) in branches.iter_mut() {
        let own = when_targets(&[(FlatExpr::Time, body.clone())]);
        for &v in targets.difference(&own) {
            body.push(crate::flat::Equation {
                kind: EquationKind::Equal(FlatExpr::Var(v), previous(v)),
                origin: crate::flat::Origin::default(),
            });
        }
    }
}

/// The variables the branches of a when-equation built from a when-statement assign.
fn when_targets(branches: &[(FlatExpr, Vec<crate::flat::Equation>)]) -> BTreeSet<VarId> {
    let assigned = branches
        .iter()
        .flat_map(|(_, body)| body)
        .filter_map(|e| match &e.kind {
            EquationKind::Equal(FlatExpr::Var(v), _) => Some(*v),
            _ => None,
        });
    assigned.collect()
}
