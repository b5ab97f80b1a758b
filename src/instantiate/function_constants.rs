//! The package constants a called function's body reads, written into its flat definition
//! as literals. The run time calls a flat function knowing only the flat model's functions
//! (no library), so `Celsius := Kelvin + Modelica.Constants.T_zero` would be an unknown name
//! at the first call; a constant's value is fixed when compiling (spec 4.5), so its value
//! is the same.
//!
//! Reads the library through the evaluator (each name looked up from the function's own
//! class, spec 5.3); returns a changed copy of the definition. A name that is one of the
//! function's own components or loop indices is left alone, and so is one that is not a
//! package constant of a number or Boolean type (the evaluator reports it at the call).

use std::collections::BTreeSet;

use crate::eval::Value;
use crate::library::ClassId;
use crate::syntax::ast::{
    ClassBody, ClassDef, ComponentRef, ElementKind, Expr, ExprKind, FunctionArg, FunctionArgs,
    Modification, ModificationValue, Section, Statement, StatementKind, Subscript, UnaryOp,
};

use super::Instantiator;
use super::expr::Locals;
use super::modifier::Scope;

impl<'a> Instantiator<'a> {
    /// `def` (function `class`) with the package constants it reads replaced by their values.
    pub(crate) fn with_package_constants(&self, class: ClassId, mut def: ClassDef) -> ClassDef {
        let local = local_names(&def);
        let ClassBody::Long { composition, .. } = &mut def.body else {
            return def;
        };
        let mut rewrite = |e: &mut Expr| self.constant_literal(class, &local, e);
        let sections = composition.sections.iter_mut();
        for section in sections {
            match section {
                Section::Public(list) | Section::Protected(list) => {
                    for element in list {
                        element_exprs(element, &mut rewrite);
                    }
                }
                Section::Algorithm { statements, .. } => {
                    statements_exprs(statements, &mut rewrite);
                }
                Section::Equations { .. } => {}
            }
        }
        for element in &mut composition.elements {
            element_exprs(element, &mut rewrite);
        }
        def
    }

    /// Replaces `e`, a reference to a package constant, by its value; walks into others.
    fn constant_literal(&self, class: ClassId, local: &BTreeSet<String>, e: &mut Expr) {
        let ExprKind::Ref(r) = &e.kind else {
            return;
        };
        if r.parts.is_empty() || local.contains(r.parts[0].ident.name.as_str()) {
            return;
        }
        let scope = Scope {
            instance: None,
            class,
        };
        let literal = match self.evaluate_quietly(e, scope, &Locals::default()) {
            Ok(value) => literal_expr(&value, e.span),
            Err(_) => None,
        };
        if let Some(literal) = literal {
            *e = literal;
        }
    }
}

/// The value as an expression: a number, a Boolean, or an array of them.
fn literal_expr(value: &Value, span: crate::syntax::ast::Span) -> Option<Expr> {
    let unsigned = |kind: ExprKind, negative: bool| {
        let e = Expr::new(kind, span);
        if negative {
            Expr::new(
                ExprKind::Unary {
                    op: UnaryOp::Minus,
                    operand: Box::new(e),
                },
                span,
            )
        } else {
            e
        }
    };
    let kind = match value {
        Value::Real(x) if x.is_finite() => {
            return Some(unsigned(ExprKind::Real(format!("{:e}", x.abs())), *x < 0.0));
        }
        Value::Integer(i) => {
            let text = i.unsigned_abs().to_string();
            return Some(unsigned(ExprKind::Integer(text), *i < 0));
        }
        Value::Boolean(b) => ExprKind::Bool(*b),
        Value::Array(a) if a.dims().len() == 1 => {
            let items = a.elements().iter().map(|v| literal_expr(v, span));
            ExprKind::Array(items.collect::<Option<Vec<_>>>()?)
        }
        _ => return None,
    };
    Some(Expr::new(kind, span))
}

/// The names a function declares (its components) and its loop indices.
fn local_names(def: &ClassDef) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let Some(c) = def.composition() else {
        return out;
    };
    let listed = c.sections.iter().filter_map(|s| match s {
        Section::Public(list) | Section::Protected(list) => Some(list.iter()),
        _ => None,
    });
    for element in c.elements.iter().chain(listed.flatten()) {
        if let ElementKind::Component { clause, .. } = &element.kind {
            out.extend(clause.components.iter().map(|d| d.name.name.to_string()));
        }
    }
    for section in &c.sections {
        if let Section::Algorithm { statements, .. } = section {
            loop_indices(statements, &mut out);
        }
    }
    out
}

fn loop_indices(statements: &[Statement], out: &mut BTreeSet<String>) {
    for s in statements {
        match &s.kind {
            StatementKind::For { indices, body } => {
                out.extend(indices.iter().map(|i| i.name.name.to_string()));
                loop_indices(body, out);
            }
            StatementKind::If {
                branches,
                otherwise,
            } => {
                branches.iter().for_each(|(_, b)| loop_indices(b, out));
                loop_indices(otherwise.as_deref().unwrap_or_default(), out);
            }
            StatementKind::While { body, .. } => loop_indices(body, out),
            StatementKind::When { branches } => {
                branches.iter().for_each(|(_, b)| loop_indices(b, out));
            }
            _ => {}
        }
    }
}

/// Every expression of a component declaration: sizes, modifiers and binding.
fn element_exprs(element: &mut crate::syntax::ast::Element, f: &mut dyn FnMut(&mut Expr)) {
    let ElementKind::Component { clause, .. } = &mut element.kind else {
        return;
    };
    subscripts_exprs(&mut clause.subscripts, f);
    for decl in &mut clause.components {
        subscripts_exprs(&mut decl.subscripts, f);
        if let Some(m) = &mut decl.modification {
            modification_exprs(m, f);
        }
    }
}

fn modification_exprs(m: &mut Modification, f: &mut dyn FnMut(&mut Expr)) {
    if let Some(args) = &mut m.arguments {
        for argument in &mut args.arguments {
            if let crate::syntax::ast::Argument::Modify(inner) = argument
                && let Some(inner) = &mut inner.modification
            {
                modification_exprs(inner, f);
            }
        }
    }
    if let Some(ModificationValue::Expr(e)) = m.binding.as_mut().map(|b| &mut b.value) {
        expr_exprs(e, f);
    }
}

fn statements_exprs(statements: &mut [Statement], f: &mut dyn FnMut(&mut Expr)) {
    for s in statements {
        match &mut s.kind {
            StatementKind::Assign { target, value } => {
                ref_subscripts(target, f);
                expr_exprs(value, f);
            }
            StatementKind::Call { args, .. } => args_exprs(args, f),
            StatementKind::MultiAssign { targets, args, .. } => {
                targets.iter_mut().flatten().for_each(|t| expr_exprs(t, f));
                args_exprs(args, f);
            }
            StatementKind::If {
                branches,
                otherwise,
            } => {
                for (condition, body) in branches {
                    expr_exprs(condition, f);
                    statements_exprs(body, f);
                }
                statements_exprs(otherwise.as_deref_mut().unwrap_or_default(), f);
            }
            StatementKind::When { branches } => {
                for (condition, body) in branches {
                    expr_exprs(condition, f);
                    statements_exprs(body, f);
                }
            }
            StatementKind::For { indices, body } => {
                for index in indices.iter_mut().filter_map(|i| i.range.as_mut()) {
                    expr_exprs(index, f);
                }
                statements_exprs(body, f);
            }
            StatementKind::While { condition, body } => {
                expr_exprs(condition, f);
                statements_exprs(body, f);
            }
            StatementKind::Break | StatementKind::Return => {}
        }
    }
}

fn ref_subscripts(r: &mut ComponentRef, f: &mut dyn FnMut(&mut Expr)) {
    for part in &mut r.parts {
        subscripts_exprs(&mut part.subscripts, f);
    }
}

fn subscripts_exprs(subscripts: &mut [Subscript], f: &mut dyn FnMut(&mut Expr)) {
    for s in subscripts {
        if let Subscript::Expr(e) = s {
            expr_exprs(e, f);
        }
    }
}

fn args_exprs(args: &mut FunctionArgs, f: &mut dyn FnMut(&mut Expr)) {
    let named = args.named.iter_mut().map(|n| &mut n.value);
    for arg in args.positional.iter_mut().chain(named) {
        if let FunctionArg::Expr(e) = arg {
            expr_exprs(e, f);
        }
    }
    for index in args.comprehension.iter_mut().flatten() {
        if let Some(r) = &mut index.range {
            expr_exprs(r, f);
        }
    }
}

/// Calls `f` on every expression in `e` that is a reference, innermost parts first.
fn expr_exprs(e: &mut Expr, f: &mut dyn FnMut(&mut Expr)) {
    match &mut e.kind {
        ExprKind::Ref(r) => {
            ref_subscripts(r, f);
            f(e);
        }
        ExprKind::Call { args, .. } => args_exprs(args, f),
        ExprKind::Unary { operand, .. } => expr_exprs(operand, f),
        ExprKind::Binary { lhs, rhs, .. } => {
            expr_exprs(lhs, f);
            expr_exprs(rhs, f);
        }
        ExprKind::Range { start, step, stop } => {
            expr_exprs(start, f);
            if let Some(s) = step {
                expr_exprs(s, f);
            }
            expr_exprs(stop, f);
        }
        ExprKind::If {
            branches,
            otherwise,
        } => {
            for (c, v) in branches {
                expr_exprs(c, f);
                expr_exprs(v, f);
            }
            expr_exprs(otherwise, f);
        }
        ExprKind::Tuple(items) => items.iter_mut().flatten().for_each(|x| expr_exprs(x, f)),
        ExprKind::Index { base, subscripts } => {
            expr_exprs(base, f);
            subscripts_exprs(subscripts, f);
        }
        ExprKind::Array(items) => items.iter_mut().for_each(|x| expr_exprs(x, f)),
        ExprKind::ArrayComprehension { body, indices } => {
            expr_exprs(body, f);
            for index in indices.iter_mut().filter_map(|i| i.range.as_mut()) {
                expr_exprs(index, f);
            }
        }
        ExprKind::Matrix(rows) => rows.iter_mut().flatten().for_each(|x| expr_exprs(x, f)),
        ExprKind::Integer(_)
        | ExprKind::Real(_)
        | ExprKind::String(_)
        | ExprKind::Bool(_)
        | ExprKind::End => {}
    }
}
