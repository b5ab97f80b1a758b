//! The flat model as flat Modelica text: one `model ... end` in which every variable and
//! equation appears, connection equations included. Expressions are printed through the
//! syntax printer, so parenthesisation follows the same precedence rules.

use std::fmt::Write as _;

use super::{
    Attributes, Connection, Equation, EquationKind, FlatExpr, FlatModel, Literal, ScalarType,
    Variability, Variable,
};
use crate::syntax::ast::{
    self, CallTarget, ComponentRef, Expr, ExprKind, FunctionArg, FunctionArgs, Ident, RefPart, Span,
};
use crate::syntax::printer::print_expr;

pub fn print(model: &FlatModel) -> String {
    let mut out = String::new();
    for f in &model.functions {
        let mut definition = f.definition.clone();
        rename(&mut definition, &f.name);
        let file = ast::StoredDefinition {
            within: None,
            classes: vec![ast::StoredClass {
                is_final: false,
                class: definition,
            }],
            span: Span::default(),
        };
        out.push_str(&crate::syntax::printer::print(&file));
        out.push('\n');
    }
    writeln!(out, "model {}", model.name).unwrap();
    for v in &model.variables {
        writeln!(out, "  {};", declaration(model, v)).unwrap();
    }
    if !model.initial_equations.is_empty() {
        out.push_str("initial equation\n");
        equations(model, &model.initial_equations, 1, &mut out);
    }
    out.push_str("equation\n");
    equations(model, &model.equations, 1, &mut out);
    writeln!(out, "end {};", model.name).unwrap();
    out
}

/// A function printed under its full name, so the flat model names it as its calls do.
fn rename(def: &mut ast::ClassDef, full: &str) {
    def.name.name = full.to_string();
    if let ast::ClassBody::Long { end_name, .. } = &mut def.body {
        end_name.name = full.to_string();
    }
}

fn declaration(model: &FlatModel, v: &Variable) -> String {
    let mut words = Vec::new();
    match v.connection {
        Connection::Flow => words.push("flow".to_string()),
        Connection::Stream => words.push("stream".to_string()),
        Connection::Potential => {}
    }
    match v.variability {
        Variability::Constant => words.push("constant".into()),
        Variability::Parameter => words.push("parameter".into()),
        Variability::Discrete => words.push("discrete".into()),
        Variability::Continuous => {}
    }
    match v.causality {
        Some(ast::Causality::Input) => words.push("input".into()),
        Some(ast::Causality::Output) => words.push("output".into()),
        None => {}
    }
    words.push(type_name(&v.ty));
    let attributes = attributes(model, &v.attributes);
    words.push(format!("{}{attributes}", v.name));
    let mut text = words.join(" ");
    if let Some(b) = &v.binding {
        write!(text, " = {}", expr(model, b)).unwrap();
    }
    if !v.description.is_empty() {
        write!(text, " \"{}\"", v.description).unwrap();
    }
    text
}

fn type_name(ty: &ScalarType) -> String {
    match ty {
        ScalarType::Real => "Real".into(),
        ScalarType::Integer => "Integer".into(),
        ScalarType::Boolean => "Boolean".into(),
        ScalarType::String => "String".into(),
        ScalarType::Enumeration { name, .. } => name.clone(),
    }
}

fn attributes(model: &FlatModel, a: &Attributes) -> String {
    let mut parts = Vec::new();
    let quoted = [
        ("quantity", &a.quantity),
        ("unit", &a.unit),
        ("displayUnit", &a.display_unit),
    ];
    for (name, value) in quoted {
        if let Some(value) = value {
            parts.push(format!("{name} = \"{value}\""));
        }
    }
    for (name, value) in [
        ("min", &a.min),
        ("max", &a.max),
        ("start", &a.start),
        ("nominal", &a.nominal),
    ] {
        if let Some(value) = value {
            parts.push(format!("{name} = {}", expr(model, value)));
        }
    }
    if let Some(fixed) = a.fixed {
        parts.push(format!("fixed = {fixed}"));
    }
    if let Some(s) = a.state_select {
        parts.push(format!(
            "stateSelect = StateSelect.{}",
            format!("{s:?}").to_lowercase()
        ));
    }
    if parts.is_empty() {
        String::new()
    } else {
        format!("({})", parts.join(", "))
    }
}

fn equations(model: &FlatModel, list: &[Equation], depth: usize, out: &mut String) {
    let indent = "  ".repeat(depth);
    for e in list {
        match &e.kind {
            EquationKind::Equal(l, r) => {
                writeln!(out, "{indent}{} = {};", expr(model, l), expr(model, r)).unwrap()
            }
            EquationKind::FlowSum(terms) => {
                writeln!(out, "{indent}{} = 0.0;", flow_sum(model, terms)).unwrap()
            }
            EquationKind::If {
                branches,
                otherwise,
            } => {
                for (k, (c, body)) in branches.iter().enumerate() {
                    let keyword = if k == 0 { "if" } else { "elseif" };
                    writeln!(out, "{indent}{keyword} {} then", expr(model, c)).unwrap();
                    equations(model, body, depth + 1, out);
                }
                if !otherwise.is_empty() {
                    writeln!(out, "{indent}else").unwrap();
                    equations(model, otherwise, depth + 1, out);
                }
                writeln!(out, "{indent}end if;").unwrap();
            }
            EquationKind::When { branches } => {
                for (k, (c, body)) in branches.iter().enumerate() {
                    let keyword = if k == 0 { "when" } else { "elsewhen" };
                    writeln!(out, "{indent}{keyword} {} then", expr(model, c)).unwrap();
                    equations(model, body, depth + 1, out);
                }
                writeln!(out, "{indent}end when;").unwrap();
            }
            EquationKind::Reinit(v, value) => writeln!(
                out,
                "{indent}reinit({}, {});",
                model.variable(*v).name,
                expr(model, value)
            )
            .unwrap(),
            EquationKind::Assert {
                condition,
                message,
                warning,
            } => {
                let level = if *warning {
                    ", AssertionLevel.warning"
                } else {
                    ""
                };
                writeln!(
                    out,
                    "{indent}assert({}, {}{level});",
                    expr(model, condition),
                    expr(model, message)
                )
                .unwrap()
            }
            EquationKind::Terminate(message) => {
                writeln!(out, "{indent}terminate({});", expr(model, message)).unwrap()
            }
        }
    }
}

fn flow_sum(model: &FlatModel, terms: &[(f64, super::VarId)]) -> String {
    let mut text = String::new();
    for (k, (sign, v)) in terms.iter().enumerate() {
        let name = &model.variable(*v).name;
        match (k, *sign < 0.0) {
            (0, false) => text.push_str(name),
            (0, true) => write!(text, "-{name}").unwrap(),
            (_, false) => write!(text, " + {name}").unwrap(),
            (_, true) => write!(text, " - {name}").unwrap(),
        }
    }
    text
}

/// A flat expression as text, through the syntax printer.
pub fn expr(model: &FlatModel, e: &FlatExpr) -> String {
    print_expr(&to_syntax(model, e))
}

fn to_syntax(model: &FlatModel, e: &FlatExpr) -> Expr {
    let kind = match e {
        FlatExpr::Literal(l) => return literal(l),
        FlatExpr::Var(v) => ExprKind::Ref(reference(&model.variable(*v).name)),
        FlatExpr::Time => ExprKind::Ref(reference("time")),
        FlatExpr::Unary(op, a) => ExprKind::Unary {
            op: *op,
            operand: Box::new(to_syntax(model, a)),
        },
        FlatExpr::Binary(op, a, b) => ExprKind::Binary {
            op: *op,
            lhs: Box::new(to_syntax(model, a)),
            rhs: Box::new(to_syntax(model, b)),
        },
        FlatExpr::If {
            branches,
            otherwise,
        } => ExprKind::If {
            branches: branches
                .iter()
                .map(|(c, v)| (to_syntax(model, c), to_syntax(model, v)))
                .collect(),
            otherwise: Box::new(to_syntax(model, otherwise)),
        },
        FlatExpr::Builtin(b, args) => call(CallTarget::Ref(reference(b.name())), model, args),
        FlatExpr::Call(name, args) => call(CallTarget::Ref(reference(name)), model, args),
    };
    Expr::new(kind, Span::default())
}

fn call(function: CallTarget, model: &FlatModel, args: &[FlatExpr]) -> ExprKind {
    let positional = args
        .iter()
        .map(|a| FunctionArg::Expr(to_syntax(model, a)))
        .collect();
    ExprKind::Call {
        function,
        args: FunctionArgs {
            positional,
            ..FunctionArgs::default()
        },
    }
}

fn literal(l: &Literal) -> Expr {
    let (kind, negative) = match l {
        Literal::Real(x) => (
            ExprKind::Real(real_text(x.abs())),
            x.is_sign_negative() && *x != 0.0,
        ),
        Literal::Integer(i) => (ExprKind::Integer(i.unsigned_abs().to_string()), *i < 0),
        Literal::Boolean(b) => (ExprKind::Bool(*b), false),
        Literal::String(s) => (
            ExprKind::String(ast::StringLit {
                raw: s.clone(),
                span: Span::default(),
            }),
            false,
        ),
        Literal::Enum {
            type_name, literal, ..
        } => (
            ExprKind::Ref(reference(&format!("{type_name}.{literal}"))),
            false,
        ),
    };
    let e = Expr::new(kind, Span::default());
    if negative {
        Expr::new(
            ExprKind::Unary {
                op: ast::UnaryOp::Minus,
                operand: Box::new(e),
            },
            Span::default(),
        )
    } else {
        e
    }
}

/// A Real literal that reads back as the same number and as a Real (`1.0`, `1e-5`).
fn real_text(x: f64) -> String {
    let text = format!("{x:?}");
    if text.contains(['.', 'e', 'E']) || !x.is_finite() {
        text
    } else {
        format!("{text}.0")
    }
}

/// A reference that prints as the flat name, e.g. `vol.port.p` or `p[3]`.
fn reference(name: &str) -> ComponentRef {
    let ident = Ident {
        name: name.to_string(),
        span: Span::default(),
    };
    ComponentRef {
        global: false,
        parts: vec![RefPart {
            ident,
            subscripts: Vec::new(),
        }],
        span: Span::default(),
    }
}
