//! Lowering: reads the flat model, writes the [`Dae`]: parameter and constant values
//! computed, every continuous equation as one residual `lhs - rhs` in the expression
//! graph (if-equations with time-varying conditions become if-expressions per equation),
//! when-clauses as lists of discrete assignments and reinits, asserts kept for checking.
//! With tunable parameters ([`lower_tunable`]) it also writes how their dependents and the
//! start and nominal values that read them are computed, and why the model cannot take
//! new values of them (a `min`/`max` that reads one). It changes nothing in the flat model.

use super::dae::{
    AssertCheck, Attribute, Dae, Residual, Role, TunedAttribute, WhenAction, WhenBranch, WhenClause,
};
use super::error::{StructureError, StructureErrorKind as Kind};
use super::expr::ExprLowering;
use crate::flat::{
    Equation, EquationKind, FlatExpr, FlatModel, Literal, Origin, VarId, Variability,
};

/// Lowers `model`. The first error found is returned.
pub fn lower(model: &FlatModel) -> Result<Dae, StructureError> {
    lower_tunable(model, &vec![false; model.variables.len()])
}

/// [`lower`], the parameters flagged in `tunable` kept as `Param` leaves.
pub fn lower_tunable(model: &FlatModel, tunable: &[bool]) -> Result<Dae, StructureError> {
    let mut lowering = ExprLowering::with_tunable(model, tunable.to_vec());
    lowering.evaluate_parameters()?;
    let mut dae = Dae::new(model);
    dae.tunable = tunable.to_vec();
    dae.tuned_bindings = lowering.tuned_bindings();
    let when_assigned = when_assigned_variables(model);
    for (i, var) in model.variables.iter().enumerate() {
        let id = VarId(i as u32);
        dae.roles[i] = if lowering.value(id).is_some() || var.ty == crate::flat::ScalarType::String
        {
            Role::Parameter
        } else if when_assigned.contains(&id) || free_parameter(var) {
            Role::Discrete
        } else {
            Role::Unknown
        };
        // A parameter bound to a `fixed = false` one is solved with its binding equation.
        let bound = var.binding.is_some();
        if var.variability == Variability::Parameter && dae.roles[i] == Role::Unknown && !bound {
            return Err(StructureError::new(
                Kind::Unsupported {
                    construct: format!("parameter `{}` without a value (fixed = false)", var.name),
                },
                var.origin.clone(),
            ));
        }
    }
    lower_attributes(&mut lowering, model, &mut dae)?;
    for eq in binding_equations(model, &dae) {
        lower_equation(&mut lowering, &eq, &mut dae, false)?;
    }
    for eq in &model.equations {
        lower_equation(&mut lowering, eq, &mut dae, false)?;
    }
    for eq in &model.initial_equations {
        lower_equation(&mut lowering, eq, &mut dae, true)?;
    }
    discrete_reals_in_when_clauses(model, &dae)?;
    dae.values = lowering.values();
    dae.graph = lowering.into_graph();
    Ok(dae)
}

/// A Real declared `discrete` is assigned in a when-clause (spec 4.5): one that no
/// when-clause assigns is an unknown of the continuous equations (E0511). Checked after
/// the equations, whose own errors (a when-equation not of the form `v = e`) come first.
fn discrete_reals_in_when_clauses(model: &FlatModel, dae: &Dae) -> Result<(), StructureError> {
    let outside = model.variables.iter().enumerate().find(|(i, var)| {
        var.variability == Variability::Discrete
            && var.ty == crate::flat::ScalarType::Real
            && dae.roles[*i] == Role::Unknown
    });
    match outside {
        Some((_, var)) => {
            let kind = Kind::DiscreteOutsideWhen {
                name: var.name.clone(),
            };
            Err(StructureError::new(kind, var.origin.clone()))
        }
        None => Ok(()),
    }
}

/// A parameter with `fixed = false` and no binding (spec 8.6): an unknown of the
/// initialization that initial equations determine, constant during the run — as a
/// discrete variable that no when-clause assigns.
fn free_parameter(var: &crate::flat::Variable) -> bool {
    var.variability == Variability::Parameter
        && var.binding.is_none()
        && var.attributes.fixed == Some(false)
}

/// The declaration equations of unknowns: `Real q = k * dp;` is the equation `q = k * dp`
/// (Modelica spec 4.4.1), with the declaration as its origin.
fn binding_equations(model: &FlatModel, dae: &Dae) -> Vec<Equation> {
    model
        .variables
        .iter()
        .enumerate()
        .filter(|(i, _)| dae.roles[*i] != Role::Parameter)
        .filter_map(|(i, var)| {
            let binding = var.binding.clone()?;
            Some(Equation {
                kind: EquationKind::Equal(FlatExpr::Var(VarId(i as u32)), binding),
                origin: var.origin.clone(),
            })
        })
        .collect()
}

/// `start`, `fixed`, `nominal`, `min`, `max` and `stateSelect` of every non-parameter variable; start
/// and nominal values must be parameter expressions.
fn lower_attributes(
    l: &mut ExprLowering,
    model: &FlatModel,
    dae: &mut Dae,
) -> Result<(), StructureError> {
    for (i, var) in model.variables.iter().enumerate() {
        if dae.roles[i] == Role::Parameter {
            continue;
        }
        let a = &var.attributes;
        let id = VarId(i as u32);
        dae.start[i] = constant_attribute(l, a.start.as_ref(), (id, Attribute::Start), dae)?;
        dae.nominal[i] = constant_attribute(l, a.nominal.as_ref(), (id, Attribute::Nominal), dae)?;
        dae.min[i] = range_bound(l, a.min.as_ref(), "min", var, dae);
        dae.max[i] = range_bound(l, a.max.as_ref(), "max", var, dae);
        // Modelica (spec 4.9): `fixed` defaults to false for every variable; a discrete one
        // without it is an unknown of the initialization that defaults to its start value.
        dae.fixed[i] = a.fixed.unwrap_or(false);
        dae.state_select[i] = a.state_select.unwrap_or(crate::flat::StateSelect::Default);
    }
    Ok(())
}

/// A `min` or `max` that is a parameter expression; any other bound is not checked (the
/// check is a safety net against diverging runs, not a part of the model's equations).
/// One that reads a tunable parameter makes the model untunable: the compiled ranges are
/// fixed.
fn range_bound(
    l: &mut ExprLowering,
    e: Option<&FlatExpr>,
    what: &str,
    var: &crate::flat::Variable,
    dae: &mut Dae,
) -> Option<f64> {
    let lowered = l.lower(e?, &var.origin).ok()?;
    if l.graph().is_tunable(lowered) {
        let reason = format!("the {what} of `{}` reads a swept parameter", var.name);
        dae.untunable.push(reason);
    }
    l.graph().as_const(lowered).filter(|b| !b.is_nan())
}

/// A `start` or `nominal` value: a parameter expression. One that reads tunable parameters
/// is computed at their current values and its expression kept in `dae`.
fn constant_attribute(
    l: &mut ExprLowering,
    e: Option<&FlatExpr>,
    (id, attribute): (VarId, Attribute),
    dae: &mut Dae,
) -> Result<Option<f64>, StructureError> {
    let Some(e) = e else { return Ok(None) };
    let var = l.model().variable(id);
    let what = match attribute {
        Attribute::Start => "start",
        Attribute::Nominal => "nominal",
    };
    let lowered = l.lower(e, &var.origin)?;
    if l.graph().is_tunable(lowered) {
        let value = l.run_constant(lowered, &var.name, &var.origin)?;
        let expr = lowered;
        dae.tuned_attributes.push(TunedAttribute {
            var: id,
            attribute,
            expr,
        });
        return Ok(value);
    }
    match l.graph().as_const(lowered) {
        Some(x) => Ok(Some(x)),
        None => Err(StructureError::new(
            Kind::Unsupported {
                construct: format!(
                    "a {what} value of `{}` that is not a parameter expression",
                    var.name
                ),
            },
            var.origin.clone(),
        )),
    }
}

/// The variables assigned by `v = expr` inside some when-clause: they keep their value
/// between events, so the continuous system reads them as known.
fn when_assigned_variables(model: &FlatModel) -> Vec<VarId> {
    let mut out = Vec::new();
    for eq in &model.equations {
        if let EquationKind::When { branches } = &eq.kind {
            for (_, body) in branches {
                for e in body {
                    if let EquationKind::Equal(FlatExpr::Var(v), _) = &e.kind {
                        out.push(*v);
                    }
                }
            }
        }
    }
    out.sort();
    out.dedup();
    out
}

fn lower_equation(
    l: &mut ExprLowering,
    eq: &Equation,
    dae: &mut Dae,
    initial: bool,
) -> Result<(), StructureError> {
    match &eq.kind {
        EquationKind::When { branches } if !initial => {
            let clause = lower_when(l, branches)?;
            dae.whens.push(clause);
        }
        EquationKind::Reinit(..) => {
            return Err(StructureError::new(
                Kind::ReinitOutsideWhen,
                eq.origin.clone(),
            ));
        }
        EquationKind::Assert {
            condition,
            message,
            warning,
        } => {
            let check = AssertCheck {
                condition: l.lower(condition, &eq.origin)?,
                message: message_text(l.model(), message),
                warning: *warning,
                origin: eq.origin.clone(),
            };
            dae.asserts.push(check);
        }
        _ => {
            for residual in residuals(l, eq)? {
                let r = Residual {
                    expr: residual,
                    origin: eq.origin.clone(),
                };
                if initial {
                    dae.initial.push(r);
                } else {
                    dae.equations.push(r);
                }
            }
        }
    }
    Ok(())
}

/// The residuals of an equation that is not a when-clause or an assert, in order.
fn residuals(
    l: &mut ExprLowering,
    eq: &Equation,
) -> Result<Vec<crate::symbolic::ExprId>, StructureError> {
    match &eq.kind {
        EquationKind::Equal(lhs, rhs) => {
            let a = l.lower(lhs, &eq.origin)?;
            let b = l.lower(rhs, &eq.origin)?;
            Ok(vec![l.graph().sub(a, b)])
        }
        EquationKind::FlowSum(terms) => {
            let g = l.graph();
            let mut sum = g.constant(0.0);
            for (coefficient, v) in terms {
                let (c, x) = (g.constant(*coefficient), g.var(*v));
                let term = g.mul(c, x);
                sum = g.add(sum, term);
            }
            Ok(vec![sum])
        }
        EquationKind::If {
            branches,
            otherwise,
        } => lower_if(l, branches, otherwise, &eq.origin),
        EquationKind::When { .. } => Err(unsupported("when-clause in an initial equation", eq)),
        EquationKind::Terminate(_) => Err(unsupported("terminate outside a when-clause", eq)),
        EquationKind::Reinit(..) | EquationKind::Assert { .. } => Err(StructureError::new(
            Kind::ReinitOutsideWhen,
            eq.origin.clone(),
        )),
    }
}

fn unsupported(what: &str, eq: &Equation) -> StructureError {
    StructureError::new(
        Kind::Unsupported {
            construct: what.to_string(),
        },
        eq.origin.clone(),
    )
}

/// `if c1 then A elseif c2 then B else C end if` → residual i is
/// `if c1 then A[i] elseif c2 then B[i] else C[i]`; every branch needs as many equations.
fn lower_if(
    l: &mut ExprLowering,
    branches: &[(FlatExpr, Vec<Equation>)],
    otherwise: &[Equation],
    origin: &Origin,
) -> Result<Vec<crate::symbolic::ExprId>, StructureError> {
    let mut lowered = Vec::new();
    for (condition, body) in branches {
        let c = l.lower(condition, origin)?;
        lowered.push((c, branch_residuals(l, body)?));
    }
    let mut result = branch_residuals(l, otherwise)?;
    let counts: Vec<usize> = lowered
        .iter()
        .map(|(_, r)| r.len())
        .chain([result.len()])
        .collect();
    if counts.iter().any(|n| *n != result.len()) {
        return Err(StructureError::new(
            Kind::IfBranchSizes { counts },
            origin.clone(),
        ));
    }
    for (c, branch) in lowered.into_iter().rev() {
        for (r, b) in result.iter_mut().zip(branch) {
            *r = l.graph().if_(c, b, *r);
        }
    }
    Ok(result)
}

fn branch_residuals(
    l: &mut ExprLowering,
    body: &[Equation],
) -> Result<Vec<crate::symbolic::ExprId>, StructureError> {
    let mut out = Vec::new();
    for eq in body {
        if let EquationKind::Assert { .. } = eq.kind {
            continue; // asserts inside if-branches are not checked yet
        }
        out.extend(residuals(l, eq)?);
    }
    Ok(out)
}

fn lower_when(
    l: &mut ExprLowering,
    branches: &[(FlatExpr, Vec<Equation>)],
) -> Result<WhenClause, StructureError> {
    let mut clause = WhenClause {
        branches: Vec::new(),
    };
    for (condition, body) in branches {
        let origin = body.first().map(|e| e.origin.clone()).unwrap_or_default();
        let condition = l.lower(condition, &origin)?;
        let mut actions = Vec::new();
        for eq in body {
            actions.push(when_action(l, eq)?);
        }
        clause.branches.push(WhenBranch { condition, actions });
    }
    Ok(clause)
}

fn when_action(l: &mut ExprLowering, eq: &Equation) -> Result<WhenAction, StructureError> {
    let origin = eq.origin.clone();
    Ok(match &eq.kind {
        EquationKind::Equal(FlatExpr::Var(v), rhs) => {
            WhenAction::Assign(*v, l.lower(rhs, &origin)?, origin)
        }
        EquationKind::Reinit(v, value) => WhenAction::Reinit(*v, l.lower(value, &origin)?, origin),
        EquationKind::Terminate(message) => {
            WhenAction::Terminate(message_text(l.model(), message), origin)
        }
        EquationKind::Assert {
            condition,
            message,
            warning,
        } => WhenAction::Assert(AssertCheck {
            condition: l.lower(condition, &origin)?,
            message: message_text(l.model(), message),
            warning: *warning,
            origin,
        }),
        _ => return Err(StructureError::new(Kind::WhenEquationForm, origin)),
    })
}

/// The text of an assert or terminate message: the string itself (escapes undone) if it is
/// a literal, else the expression as written.
fn message_text(model: &FlatModel, message: &FlatExpr) -> String {
    match message {
        FlatExpr::Literal(Literal::String(s)) => crate::eval::unescape(s),
        other => crate::flat::print_expr(model, other),
    }
}
