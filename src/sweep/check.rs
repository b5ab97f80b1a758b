//! The checks of a sweep's axes and measures against the flat model, before any point
//! runs. Reads the flat model; writes nothing.

use super::grid::Axis;
use super::measure::Measure;
use crate::diagnostics::ToolError;
use crate::flat::{Equation, EquationKind, FlatExpr, FlatModel, VarId, Variability};

/// Refuses a swept name that is not a parameter, or a parameter no equation, binding or
/// attribute reads: one that fixed the structure (an array size, a conditional component,
/// an if-equation's condition) was decided during instantiation, so every point would
/// silently be the same model.
pub fn check_axes(flat: &FlatModel, axes: &[Axis]) -> Result<(), ToolError> {
    let read = variables_read(flat);
    for axis in axes {
        let Some(id) = flat.find(&axis.name) else {
            let names = (flat.variables.iter())
                .filter(|v| v.variability == Variability::Parameter)
                .map(|v| v.name.as_str());
            let hint = crate::instantiate::suggestions(&axis.name, names);
            return Err(ToolError::new(
                "E0602",
                format!("--param: the model has no parameter `{}`", axis.name),
            )
            .with_suggestions(&hint));
        };
        if flat.variable(id).variability != Variability::Parameter {
            let message = format!("--param: `{}` is not a parameter", axis.name);
            return Err(ToolError::new("E0602", message));
        }
        if !read[id.0 as usize] {
            let message = format!(
                "--param: no equation reads `{}`: it fixes the structure of the model (or is unused), so sweeping it would repeat one model",
                axis.name
            );
            return Err(ToolError::new("E0602", message).with_note(
                "a parameter used for an array size, a conditional component or an if-equation's condition is decided when the model is instantiated; give it as a modifier of a model that extends this one",
            ));
        }
    }
    Ok(())
}

/// Per flat variable: whether an equation, a binding or an attribute reads it.
fn variables_read(flat: &FlatModel) -> Vec<bool> {
    let mut ids = Vec::new();
    for e in flat.equations.iter().chain(&flat.initial_equations) {
        equation_reads(e, &mut ids);
    }
    for v in &flat.variables {
        let a = &v.attributes;
        let exprs = [&v.binding, &a.start, &a.min, &a.max, &a.nominal];
        exprs
            .into_iter()
            .flatten()
            .for_each(|e| e.variables(&mut ids));
    }
    let mut read = vec![false; flat.variables.len()];
    for VarId(i) in ids {
        read[i as usize] = true;
    }
    read
}

fn equation_reads(e: &Equation, out: &mut Vec<VarId>) {
    let branches = |bs: &[(FlatExpr, Vec<Equation>)], out: &mut Vec<VarId>| {
        for (c, eqs) in bs {
            c.variables(out);
            eqs.iter().for_each(|e| equation_reads(e, out));
        }
    };
    match &e.kind {
        EquationKind::Equal(a, b) => {
            a.variables(out);
            b.variables(out);
        }
        EquationKind::FlowSum(terms) => out.extend(terms.iter().map(|(_, v)| *v)),
        EquationKind::If {
            branches: bs,
            otherwise,
        } => {
            branches(bs, out);
            otherwise.iter().for_each(|e| equation_reads(e, out));
        }
        EquationKind::When { branches: bs } => branches(bs, out),
        EquationKind::Reinit(v, x) => {
            out.push(*v);
            x.variables(out);
        }
        EquationKind::Assert {
            condition, message, ..
        } => {
            condition.variables(out);
            message.variables(out);
        }
        EquationKind::Terminate(m) => m.variables(out),
    }
}

/// Refuses a measure of a variable that is not a result column.
pub fn check_measures(flat: &FlatModel, measures: &[Measure]) -> Result<(), ToolError> {
    for (_, name) in measures.iter().flat_map(|m| &m.calls) {
        let variable = flat.find(name).map(|id| flat.variable(id));
        let message = match variable.map(|v| v.variability) {
            Some(Variability::Continuous | Variability::Discrete) => continue,
            Some(_) => format!("--measure: `{name}` is a parameter or constant, not a result"),
            None => format!("--measure: the model has no variable `{name}`"),
        };
        let names = (flat.variables.iter())
            .filter(|v| {
                matches!(
                    v.variability,
                    Variability::Continuous | Variability::Discrete
                )
            })
            .map(|v| v.name.as_str());
        let hint = crate::instantiate::suggestions(name, names);
        return Err(ToolError::new("E0604", message).with_suggestions(&hint));
    }
    Ok(())
}
