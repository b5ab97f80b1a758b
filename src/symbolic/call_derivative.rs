//! Derivatives of user-function calls that stay calls (`Node::Call`, not inlined), by the
//! functions' `derivative` annotations (spec 12.7.1). When a call is built, the rules of
//! its function (and of the derivative functions they name, in turn) are registered in the
//! graph; differentiation then replaces `d f(x)` by the derivative function called with the
//! arguments and the derivatives of the arguments the annotation differentiates.
//!
//! Reads the flat model's function definitions (their inputs and their annotations, whose
//! names instantiation resolved to full names); adds rules and nodes to the graph.
//!
//! A derivative function is linear in the derivatives it takes (spec 12.7.1), so one rule
//! gives both the total time derivative and a partial derivative (the argument derivatives
//! are then partials). An annotation `derivative(order = n + 1)` on a function that is
//! itself the nth derivative of another is used for that function's calls made by
//! differentiation: its arguments are appended with the derivatives of the derivatives
//! appended last.

use std::collections::BTreeMap;

use super::diff::DiffError;
use super::expr_graph::ExprGraph;
use super::node::{ExprId, Node};
use crate::eval::function_annotation::{declared, derivative_annotations};
use crate::flat::FlatFunction;
use crate::syntax::ast::Causality;

/// What a derivative function takes for one scalar argument of the call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Role {
    /// Its derivative is appended.
    Differentiated,
    /// `zeroDerivative`: the rule applies only where its derivative is zero.
    Zero,
    /// `noDerivative`, or not a Real: nothing is appended.
    Ignored,
}

#[derive(Clone, Debug, PartialEq)]
struct Rule {
    /// The derivative function, by index in the flat model's functions.
    target: u32,
    order: u32,
    /// Per scalar argument (order 1 only).
    roles: Vec<Role>,
}

#[derive(Clone, Debug, Default, PartialEq)]
struct FunctionRules {
    name: String,
    rules: Vec<Rule>,
    /// When calls of this function are the nth derivative of another function's: n, and
    /// how many trailing arguments are the derivatives appended at the first order.
    derived: Option<(u32, usize)>,
    /// Per scalar argument, whether the function can read it (`call_reads`); `None`: all.
    reads: Option<Vec<bool>>,
    /// The function's `inverse` annotations (spec 12.8).
    inverses: Vec<super::inverse::InverseRule>,
}

/// The derivative rules of the functions called in one graph, by function index.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CallRules {
    by_function: BTreeMap<u32, FunctionRules>,
}

impl CallRules {
    /// The inverse rules of function `f` (none if its rules were not registered).
    pub(super) fn inverse_rules(&self, f: u32) -> &[super::inverse::InverseRule] {
        self.by_function.get(&f).map_or(&[], |r| &r.inverses)
    }
}

impl ExprGraph {
    /// The arguments of the call `f(args)` that the function can read (all of them unless
    /// its rules were registered and its body was scanned): the call's incidences.
    pub fn call_reads<'a>(&self, f: u32, args: &'a [ExprId]) -> impl Iterator<Item = ExprId> + 'a {
        let mask = self.calls.by_function.get(&f).and_then(|r| r.reads.clone());
        let mask = mask.filter(|m| m.len() == args.len());
        args.iter()
            .enumerate()
            .filter(move |(i, _)| mask.as_ref().is_none_or(|m| m[*i]))
            .map(|(_, a)| *a)
    }
}

/// Registers the rules of function `f` (called with `arity` scalar arguments) and of the
/// derivative functions they name. Names that no function of `defs` has are skipped
/// (instantiation refuses them, E0456).
pub(super) fn register(g: &mut ExprGraph, defs: &[FlatFunction], f: u32, arity: usize) {
    let mut pending = vec![(f, Some(arity), None)];
    while let Some((f, arity, derived)) = pending.pop() {
        if g.calls.by_function.contains_key(&f) {
            continue;
        }
        let Some(def) = defs.get(f as usize) else {
            continue;
        };
        let mut entry = FunctionRules {
            name: def.name.clone(),
            rules: Vec::new(),
            derived,
            reads: super::call_reads::reads(&def.definition),
            inverses: super::inverse::rules(defs, def),
        };
        for rule in &entry.inverses {
            pending.push((rule.target, Some(rule.arity()), None));
        }
        for a in derivative_annotations(&def.definition) {
            let Some(target) = defs.iter().position(|d| d.name == a.function) else {
                continue;
            };
            let target = target as u32;
            let roles = roles(def, &a.no_derivative, &a.zero_derivative);
            let next = match (derived, &roles) {
                (_, Some(r)) if a.order == 1 && arity.is_none_or(|n| n == r.len()) => {
                    let k = r.iter().filter(|x| **x == Role::Differentiated).count();
                    Some((1, k))
                }
                (Some((n, k)), _) if a.order == n + 1 => Some((n + 1, k)),
                _ => None,
            };
            let Some(next) = next else { continue };
            pending.push((target, None, Some(next)));
            let roles = roles.unwrap_or_default();
            entry.rules.push(Rule {
                target,
                order: a.order,
                roles,
            });
        }
        g.calls.by_function.insert(f, entry);
    }
}

/// Per scalar argument of `def`'s calls, its role under the annotation; `None` if an
/// input's size is not a literal (its arguments cannot be told apart).
fn roles(def: &FlatFunction, no: &[String], zero: &[String]) -> Option<Vec<Role>> {
    if !def.output_field.is_empty() {
        return None;
    }
    let mut out = Vec::new();
    for input in declared(&def.definition, Causality::Input) {
        let role = if zero.contains(&input.name) {
            Role::Zero
        } else if no.contains(&input.name) || !input.is_real() {
            Role::Ignored
        } else {
            Role::Differentiated
        };
        out.extend(std::iter::repeat_n(role, input.scalars()?));
    }
    Some(out)
}

/// The derivative of the call `f(args)`, given the arguments' derivatives `d` (not all
/// zero): a call of the derivative function the first applicable annotation names.
pub(super) fn call_rule(
    g: &mut ExprGraph,
    f: u32,
    args: &[ExprId],
    d: &[ExprId],
) -> Result<ExprId, DiffError> {
    let fail = |g: &ExprGraph| {
        let name = g.calls.by_function.get(&f).map(|r| r.name.clone());
        DiffError::UserFunction(name.unwrap_or_else(|| format!("#{f}")))
    };
    let Some(entry) = g.calls.by_function.get(&f) else {
        return Err(fail(g));
    };
    let mut appended: Option<(u32, Vec<ExprId>)> = None;
    if let Some((n, k)) = entry.derived {
        let next = entry.rules.iter().find(|r| r.order == n + 1);
        if let (Some(rule), true) = (next, k <= d.len()) {
            appended = Some((rule.target, d[d.len() - k..].to_vec()));
        }
    }
    if appended.is_none() {
        appended = entry
            .rules
            .iter()
            .filter(|r| r.order == 1 && r.roles.len() == args.len())
            .find(|r| zero_where_required(g, &r.roles, d))
            .map(|r| (r.target, differentiated(&r.roles, d)));
    }
    let Some((target, extra)) = appended else {
        return Err(fail(g));
    };
    let mut all = args.to_vec();
    all.extend(extra);
    Ok(g.intern(Node::Call(target, all)))
}

/// Whether every `zeroDerivative` argument has derivative zero.
fn zero_where_required(g: &ExprGraph, roles: &[Role], d: &[ExprId]) -> bool {
    roles
        .iter()
        .zip(d)
        .all(|(r, x)| *r != Role::Zero || g.as_const(*x) == Some(0.0))
}

fn differentiated(roles: &[Role], d: &[ExprId]) -> Vec<ExprId> {
    let pairs = roles.iter().zip(d);
    pairs
        .filter(|(r, _)| **r == Role::Differentiated)
        .map(|(_, x)| *x)
        .collect()
}
