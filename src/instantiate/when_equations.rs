//! The equations of a when-clause in the forms spec 8.3.5 allows besides `v = expr`: an
//! if-equation (nested ones too) whose branches assign the same variables, once each,
//! becomes one equation per variable, `v = if c1 then e1 elseif c2 then e2 else e3`, so the
//! when-clause assigns `v` whichever branch is taken (`Modelica.Blocks.Math.SignalExtrema`).
//! An `assert` in a branch is checked when its branch is taken. Branches that assign
//! different variables are refused (E0436: spec 8.3.4 gives every branch of an if-equation
//! on a non-parameter condition the same equations, and a when-clause assigns the same
//! variables at every event). Other equations are left as they are, for the structural
//! analysis to take or refuse.
//!
//! Reads the flat equations of one branch of a when-equation; returns them rewritten and
//! adds errors.

use crate::flat::{Equation, EquationKind, FlatExpr, Literal, VarId};

use super::Instantiator;
use super::rules::Rule;

/// What one branch of an if-equation inside a when-clause does: the value it gives each
/// variable, in order, and its asserts.
#[derive(Default)]
struct Branch {
    assigned: Vec<(VarId, FlatExpr)>,
    asserts: Vec<Equation>,
}

impl<'a> Instantiator<'a> {
    /// The equations of a branch of a when-equation, if-equations turned into assignments.
    pub(crate) fn when_body(&mut self, body: Vec<Equation>) -> Vec<Equation> {
        let mut out = Vec::new();
        for eq in body {
            match eq.kind {
                EquationKind::If {
                    branches,
                    otherwise,
                } => self.if_in_when(branches, otherwise, eq.origin, &mut out),
                kind => out.push(Equation {
                    kind,
                    origin: eq.origin,
                }),
            }
        }
        out
    }

    fn if_in_when(
        &mut self,
        branches: Vec<(FlatExpr, Vec<Equation>)>,
        otherwise: Vec<Equation>,
        origin: crate::flat::Origin,
        out: &mut Vec<Equation>,
    ) {
        let conditions: Vec<FlatExpr> = branches.iter().map(|(c, _)| c.clone()).collect();
        let bodies: Vec<Vec<Equation>> = (branches.into_iter().map(|(_, b)| b))
            .chain([otherwise])
            .map(|b| self.when_body(b))
            .collect();
        let Some(parts) = bodies
            .iter()
            .map(|b| branch_of(b))
            .collect::<Option<Vec<Branch>>>()
        else {
            // A form the structural analysis refuses with its own message.
            let branches = conditions.into_iter().zip(bodies.clone()).collect();
            let otherwise = bodies.last().cloned().unwrap_or_default();
            let kind = EquationKind::If {
                branches,
                otherwise,
            };
            out.push(Equation { kind, origin });
            return;
        };
        if let Some(message) = self.uneven_branches(&parts) {
            self.broken(Rule::WhenIfBranches, message, origin.span);
            return;
        }
        for (k, part) in parts.iter().enumerate() {
            let guard = branch_taken(&conditions, k);
            out.extend(part.asserts.iter().map(|a| guarded(a, &guard)));
        }
        for (v, _) in &parts[0].assigned {
            // every branch assigns `v` (checked above)
            let value = |p: &Branch| {
                let found = p.assigned.iter().find(|(w, _)| w == v);
                found.map_or(FlatExpr::real(f64::NAN), |(_, e)| e.clone())
            };
            let kind = EquationKind::Equal(
                FlatExpr::Var(*v),
                FlatExpr::If {
                    branches: (conditions.iter().cloned())
                        .zip(parts.iter().map(value))
                        .collect(),
                    otherwise: Box::new(value(parts.last().unwrap())),
                },
            );
            out.push(Equation {
                kind,
                origin: origin.clone(),
            });
        }
    }

    /// Why the branches do not assign the same variables once each, if they do not.
    fn uneven_branches(&self, parts: &[Branch]) -> Option<String> {
        let names = |p: &Branch| -> Vec<String> {
            let mut names: Vec<String> = (p.assigned.iter())
                .map(|(v, _)| format!("`{}`", self.flat.model.variables[v.0 as usize].name))
                .collect();
            names.sort();
            names
        };
        let first = names(&parts[0]);
        let repeated = first.windows(2).any(|w| w[0] == w[1]);
        let uneven = parts.iter().any(|p| names(p) != first);
        if !repeated && !uneven {
            return None;
        }
        let last = parts.len() - 1;
        let listed: Vec<String> = (parts.iter().enumerate())
            .map(|(k, p)| {
                let what = match names(p) {
                    n if n.is_empty() => "nothing".to_string(),
                    n => n.join(", "),
                };
                match k {
                    k if k == last => format!("{what} in the else-branch"),
                    k => format!("{what} in branch {}", k + 1),
                }
            })
            .collect();
        Some(format!(
            "the branches of an if-equation in a when-clause assign different variables: {}",
            listed.join("; ")
        ))
    }
}

/// The assignments and asserts of one branch, or `None` if it has another kind of equation.
fn branch_of(body: &[Equation]) -> Option<Branch> {
    let mut branch = Branch::default();
    for eq in body {
        match &eq.kind {
            EquationKind::Equal(FlatExpr::Var(v), value) => {
                branch.assigned.push((*v, value.clone()))
            }
            EquationKind::Assert { .. } => branch.asserts.push(eq.clone()),
            _ => return None,
        }
    }
    Some(branch)
}

/// Whether branch `k` is the one taken (`k == conditions.len()`: the else-branch).
fn branch_taken(conditions: &[FlatExpr], k: usize) -> FlatExpr {
    let boolean = |b| FlatExpr::Literal(Literal::Boolean(b));
    let mut branches: Vec<(FlatExpr, FlatExpr)> = (conditions[..k].iter())
        .map(|c| (c.clone(), boolean(false)))
        .collect();
    branches.extend(conditions.get(k).map(|c| (c.clone(), boolean(true))));
    FlatExpr::If {
        branches,
        otherwise: Box::new(boolean(k == conditions.len())),
    }
}

/// `assert(guard implies condition)`: an assert of a branch, checked when it is taken.
fn guarded(assert: &Equation, guard: &FlatExpr) -> Equation {
    let mut eq = assert.clone();
    if let EquationKind::Assert { condition, .. } = &mut eq.kind {
        *condition = FlatExpr::If {
            branches: vec![(guard.clone(), condition.clone())],
            otherwise: Box::new(FlatExpr::Literal(Literal::Boolean(true))),
        };
    }
    eq
}
