//! Restrictions of records and connectors on their elements (spec 3.6.7, 4.7): no element
//! of a record is `inner` or `outer`, and `time`, the independent variable of models and
//! blocks, is not read in a record's or connector's declarations (their values come from
//! the model that uses them).
//!
//! Reads the definition of each class of the instance tree (called from `class_rules`);
//! adds errors.

use super::Rule;
use super::classes::kind_name;
use crate::instantiate::Instantiator;
use crate::instantiate::lookup::elements;
use crate::syntax::ast::{
    Argument, ClassDef, ClassKind, ElementKind, Expr, ExprKind, FunctionArg, Modification,
    ModificationValue, Span, Subscript,
};

impl<'a> Instantiator<'a> {
    /// The restrictions of this module on the class `name` defined by `def`.
    pub(super) fn record_restrictions(&mut self, name: &str, def: &'a ClassDef) {
        let record = matches!(def.kind, ClassKind::Record | ClassKind::OperatorRecord);
        let connector = matches!(
            def.kind,
            ClassKind::Connector | ClassKind::ExpandableConnector
        );
        if !record && !connector {
            return;
        }
        let what = kind_name(def.kind);
        let declares_time = elements(def).iter().any(|(e, _)| match &e.kind {
            ElementKind::Component { clause, .. } => {
                clause.components.iter().any(|d| d.name.name == "time")
            }
            _ => false,
        });
        for (element, _) in elements(def) {
            let ElementKind::Component {
                prefixes, clause, ..
            } = &element.kind
            else {
                continue;
            };
            for decl in &clause.components {
                if record && (prefixes.inner || prefixes.outer) {
                    let prefix = if prefixes.inner { "inner" } else { "outer" };
                    let message = format!(
                        "the element `{}` of the {what} `{name}` is declared `{prefix}`",
                        decl.name.name
                    );
                    self.broken(Rule::InnerOuterInRecord, message, element.span);
                }
                let time = decl.modification.as_ref().and_then(modification_time);
                if let Some(span) = time.filter(|_| !declares_time) {
                    let message = format!(
                        "the declaration of `{}` in the {what} `{name}` reads `time`",
                        decl.name.name
                    );
                    self.broken(Rule::TimeInRecord, message, span);
                }
            }
        }
    }
}

/// Where a modification (its binding or an argument's, at any depth) reads `time`.
fn modification_time(m: &Modification) -> Option<Span> {
    if let Some(ModificationValue::Expr(e)) = m.binding.as_ref().map(|b| &b.value)
        && let Some(span) = expr_time(e)
    {
        return Some(span);
    }
    let arguments = m.arguments.as_ref().map_or(&[][..], |c| &c.arguments[..]);
    arguments.iter().find_map(|a| match a {
        Argument::Modify(m) => m.modification.as_ref().and_then(modification_time),
        _ => None,
    })
}

/// Where an expression reads `time`, if it does.
fn expr_time(e: &Expr) -> Option<Span> {
    match &e.kind {
        ExprKind::Ref(r) => {
            let [part] = r.parts.as_slice() else {
                return None;
            };
            let time = part.ident.name == "time" && part.subscripts.is_empty() && !r.global;
            time.then_some(e.span)
        }
        ExprKind::Call { args, .. } => {
            let mut values = (args.positional.iter()).chain(args.named.iter().map(|n| &n.value));
            values.find_map(|a| match a {
                FunctionArg::Expr(e) => expr_time(e),
                FunctionArg::Partial { .. } => None,
            })
        }
        ExprKind::Unary { operand, .. } => expr_time(operand),
        ExprKind::Binary { lhs, rhs, .. } => expr_time(lhs).or_else(|| expr_time(rhs)),
        ExprKind::Range { start, step, stop } => {
            first_time([&**start, &**stop].into_iter().chain(step.as_deref()))
        }
        ExprKind::If {
            branches,
            otherwise,
        } => first_time(
            branches
                .iter()
                .flat_map(|(c, v)| [c, v])
                .chain([&**otherwise]),
        ),
        ExprKind::Tuple(items) => first_time(items.iter().flatten()),
        ExprKind::Index { base, subscripts } => {
            expr_time(base).or_else(|| subscripts_time(subscripts))
        }
        ExprKind::Array(items) => first_time(items.iter()),
        ExprKind::ArrayComprehension { body, .. } => expr_time(body),
        ExprKind::Matrix(rows) => first_time(rows.iter().flatten()),
        _ => None,
    }
}

fn first_time<'e>(mut items: impl Iterator<Item = &'e Expr>) -> Option<Span> {
    items.find_map(expr_time)
}

fn subscripts_time(subscripts: &[Subscript]) -> Option<Span> {
    subscripts.iter().find_map(|s| match s {
        Subscript::Expr(e) => expr_time(e),
        Subscript::All(_) => None,
    })
}
