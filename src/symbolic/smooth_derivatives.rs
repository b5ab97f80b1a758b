//! The derivative functions of `smoothOrder` functions (spec 12.7.2, 18.3), added to a flat
//! model after instantiation. Reads the flat model's functions; adds, for each function
//! with `smoothOrder >= 1`, no `derivative` annotation and a body the expression graph
//! cannot inline (it stays a call), a derivative function made by forward-mode
//! differentiation of its algorithm ([`super::smooth_order`]), and names it in a
//! `derivative` annotation of the function. The derivative has `smoothOrder - 1`, so it is
//! visited and differentiated in turn. Runs here, not in instantiation, because whether a
//! body inlines is the inliner's decision (a later stage than instantiation).

use super::expr_graph::ExprGraph;
use super::inline::inline_call;
use super::smooth_order::{derivative_function, smooth_order};
use crate::eval::function_annotation::{add_derivative, declared, derivative_annotations};
use crate::flat::{FlatFunction, FlatModel, VarId};
use crate::syntax::ast::Causality;

/// The most functions a model may hold, generated derivatives included (as instantiation's).
const MAX_FUNCTIONS: usize = 1024;

/// Adds the derivative functions of `model`'s `smoothOrder` functions that stay calls.
pub fn add_smooth_derivatives(model: &mut FlatModel) {
    let mut i = 0;
    while i < model.functions.len() && i < MAX_FUNCTIONS {
        if let Some(derivative) = smooth_derivative(&model.functions, i) {
            let full = derivative.name.clone();
            model.functions.push(derivative);
            add_derivative(&mut model.functions[i].definition, &full);
        }
        i += 1;
    }
}

fn smooth_derivative(functions: &[FlatFunction], i: usize) -> Option<FlatFunction> {
    let f = &functions[i];
    let order = smooth_order(&f.definition)?;
    let annotated = !derivative_annotations(&f.definition).is_empty();
    if order < 1.0 || annotated || !f.output_field.is_empty() || f.name.contains(':') {
        return None;
    }
    if inlines(functions, i)? {
        return None;
    }
    let mut name = format!("{}_der", f.name);
    while functions.iter().any(|g| g.name == name) {
        name.push('_');
    }
    let definition = derivative_function(&f.definition, &name)?;
    Some(FlatFunction {
        name,
        definition,
        output_field: Vec::new(),
    })
}

/// Whether a call of function `i` is inlined into the expression graph (then its body is
/// differentiated there); `None` if its inputs' sizes are not literals.
fn inlines(functions: &[FlatFunction], i: usize) -> Option<bool> {
    let inputs = declared(&functions[i].definition, Causality::Input);
    let arity: usize = inputs.iter().map(|d| d.scalars()).sum::<Option<usize>>()?;
    let mut g = ExprGraph::new();
    let args: Vec<_> = (0..arity).map(|k| g.var(VarId(k as u32))).collect();
    Some(inline_call(&mut g, functions, i as u32, &args).is_some())
}
