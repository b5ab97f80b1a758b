//! Solving `r = 0` for an unknown `u` that is an argument of a user-function call
//! `f(.., u, ..)` by the function's `inverse` annotation (spec 12.8): when `r` holds `u`
//! only as that argument and is linear in the call's value, `c = f(.., u, ..)` is solved
//! for (`c = v`), and `u = f_inv(..)` with `v` for the output and the call's other
//! arguments for the inputs the annotation names.
//!
//! Reads the flat functions' annotations (names resolved by instantiation) when a call's
//! rules are registered; adds nodes to the graph when solving.

use super::expr_graph::ExprGraph;
use super::node::{ExprId, Node};
use super::walk::{contains, reachable, substitute};
use crate::eval::function_annotation::declared;
use crate::eval::function_inverse::inverse_annotations;
use crate::flat::FlatFunction;
use crate::syntax::ast::Causality;

/// Where an argument of the inverse function comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Source {
    /// The value of the call (the function's output).
    Output,
    /// The call's argument at this position.
    Argument(usize),
}

/// `args[input] = target(sources)` solves `y = f(args)`.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct InverseRule {
    input: usize,
    pub(super) target: u32,
    sources: Vec<Source>,
}

impl InverseRule {
    /// How many arguments a call of the inverse function has.
    pub(super) fn arity(&self) -> usize {
        self.sources.len()
    }
}

/// The inverse rules of `def` (scalar inputs and one scalar output only: the call's
/// arguments are then its inputs, one each).
pub(super) fn rules(defs: &[FlatFunction], def: &FlatFunction) -> Vec<InverseRule> {
    let inputs = declared(&def.definition, Causality::Input);
    let outputs = declared(&def.definition, Causality::Output);
    let scalar = |d: &crate::eval::function_annotation::Declared| d.scalars() == Some(1);
    if !def.output_field.is_empty() || outputs.len() != 1 || !inputs.iter().all(scalar) {
        return Vec::new();
    }
    let mut out = Vec::new();
    for a in inverse_annotations(&def.definition) {
        let Some(target) = defs.iter().position(|d| d.name == a.function) else {
            continue;
        };
        let Some(input) = inputs.iter().position(|d| d.name == a.input) else {
            continue;
        };
        let source = |n: &String| match inputs.iter().position(|d| &d.name == n) {
            Some(k) => Some(Source::Argument(k)),
            None => (outputs[0].name == *n).then_some(Source::Output),
        };
        let Some(sources) = a.args.iter().map(source).collect::<Option<Vec<_>>>() else {
            continue;
        };
        out.push(InverseRule {
            input,
            target: target as u32,
            sources,
        });
    }
    out
}

/// `unknown` from `residual = 0` by an inverse rule, if `unknown` occurs only as an
/// argument of one call whose function has a rule for that argument.
pub(super) fn solve(g: &mut ExprGraph, residual: ExprId, unknown: ExprId) -> Option<ExprId> {
    let (call, f, args) = only_call(g, residual, unknown)?;
    let rules = g.calls.inverse_rules(f).to_vec();
    let rule = rules.iter().find(|r| args.get(r.input) == Some(&unknown))?;
    if args
        .iter()
        .enumerate()
        .any(|(k, a)| k != rule.input && contains(g, *a, unknown))
    {
        return None;
    }
    let placeholder = g.var(crate::flat::VarId(u32::MAX));
    let replaced = substitute(g, residual, call, placeholder);
    if contains(g, replaced, unknown) {
        return None;
    }
    let super::isolate::Solvability::Linear { value, .. } =
        super::isolate::solve_for_node(g, replaced, placeholder)
    else {
        return None;
    };
    if contains(g, value, placeholder) {
        return None;
    }
    let inverse_args = (rule.sources.iter())
        .map(|s| match s {
            Source::Output => value,
            Source::Argument(k) => args[*k],
        })
        .collect();
    Some(g.intern(Node::Call(rule.target, inverse_args)))
}

/// The one call node of `residual` that reads `unknown`; `None` if there are several or
/// the unknown also occurs outside calls.
fn only_call(
    g: &ExprGraph,
    residual: ExprId,
    unknown: ExprId,
) -> Option<(ExprId, u32, Vec<ExprId>)> {
    let order = reachable(g, &[residual]);
    let mut found = None;
    for &id in &order {
        if let Node::Call(f, args) = g.node(id)
            && args.contains(&unknown)
        {
            if found.is_some() {
                return None;
            }
            found = Some((id, *f, args.clone()));
        }
    }
    found
}
