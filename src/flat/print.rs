//! The flat model as flat Modelica text: one `model ... end` in which every variable and
//! equation appears, connection equations included, after the functions it calls and the
//! enumeration types it uses. The text is valid Modelica that reads back as the same model:
//! a name that is not an identifier (`vol.port.p`, `p[3]`, a function's full name) is one
//! quoted identifier (`'vol.port.p'`). Expressions are printed through the syntax printer,
//! so parenthesisation follows the same precedence rules. Reads the flat model only.

use std::fmt::Write as _;

use super::print_functions::quoted;
use super::{
    Attributes, Equation, EquationKind, FlatExpr, FlatModel, Literal, ScalarType, Variability,
    Variable,
};
use crate::syntax::ast::{
    self, CallTarget, ComponentRef, Expr, ExprKind, FunctionArg, FunctionArgs, Ident, RefPart, Span,
};
use crate::syntax::printer::print_expr;

pub fn print(model: &FlatModel) -> String {
    let mut out = String::new();
    out.push_str(&enumerations(model));
    for k in 0..model.functions.len() {
        let definition = super::print_functions::printable(&model.functions, k);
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
    let name = quoted(&model.name);
    writeln!(out, "model {name}").unwrap();
    for v in &model.variables {
        writeln!(out, "  {};", declaration(model, v)).unwrap();
    }
    if !model.initial_equations.is_empty() {
        out.push_str("initial equation\n");
        equations(model, &model.initial_equations, 1, &mut out);
    }
    out.push_str("equation\n");
    equations(model, &model.equations, 1, &mut out);
    out.push_str(&experiment(&model.experiment));
    writeln!(out, "end {name};").unwrap();
    out
}

/// The `experiment` annotation the model was simulated with, if it had one.
fn experiment(e: &super::Experiment) -> String {
    let settings = [
        ("StartTime", e.start_time),
        ("StopTime", e.stop_time),
        ("Interval", e.interval),
        ("Tolerance", e.tolerance),
    ];
    let given: Vec<String> = settings
        .iter()
        .filter_map(|(name, value)| value.map(|v| format!("{name} = {}", real_text(v))))
        .collect();
    if given.is_empty() {
        return String::new();
    }
    format!("  annotation(experiment({}));\n", given.join(", "))
}

/// The enumeration types the variables have, declared under their full names, quoted.
fn enumerations(model: &FlatModel) -> String {
    let mut out = String::new();
    let mut declared: Vec<&str> = Vec::new();
    for v in &model.variables {
        if let ScalarType::Enumeration { name, literals } = &v.ty
            && !declared.contains(&name.as_str())
            && !PREDEFINED_ENUMERATIONS.contains(&name.as_str())
        {
            declared.push(name);
            let literals = literals.iter().map(|l| quoted(l)).collect::<Vec<_>>();
            let name = quoted(name);
            writeln!(out, "type {name} = enumeration({});\n", literals.join(", ")).unwrap();
        }
    }
    out
}

/// The enumerations every Modelica model knows (spec 4.9.7).
const PREDEFINED_ENUMERATIONS: &[&str] = &["StateSelect", "AssertionLevel"];

/// A variable's declaration. `flow` and `stream` are not written: the connections are
/// equations of the flat model already, and read back a `flow` variable of the top level
/// would get the equation of an unconnected flow once more.
fn declaration(model: &FlatModel, v: &Variable) -> String {
    let mut words = Vec::new();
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
    words.push(format!("{}{attributes}", quoted(&v.name)));
    let mut text = words.join(" ");
    if let Some(b) = &v.binding {
        write!(text, " = {}", flat_expr(model, b)).unwrap();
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
        ScalarType::Enumeration { name, .. } => quoted(name),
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
            parts.push(format!("{name} = {}", flat_expr(model, value)));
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
            EquationKind::Equal(l, r) => writeln!(
                out,
                "{indent}{} = {};",
                flat_expr(model, l),
                flat_expr(model, r)
            )
            .unwrap(),
            EquationKind::FlowSum(terms) => {
                writeln!(out, "{indent}{} = 0.0;", flow_sum(model, terms)).unwrap()
            }
            EquationKind::If {
                branches,
                otherwise,
            } => {
                for (k, (c, body)) in branches.iter().enumerate() {
                    let keyword = if k == 0 { "if" } else { "elseif" };
                    writeln!(out, "{indent}{keyword} {} then", flat_expr(model, c)).unwrap();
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
                    writeln!(out, "{indent}{keyword} {} then", flat_expr(model, c)).unwrap();
                    equations(model, body, depth + 1, out);
                }
                writeln!(out, "{indent}end when;").unwrap();
            }
            EquationKind::Reinit(v, value) => writeln!(
                out,
                "{indent}reinit({}, {});",
                quoted(&model.variable(*v).name),
                flat_expr(model, value)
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
                    flat_expr(model, condition),
                    flat_expr(model, message)
                )
                .unwrap()
            }
            EquationKind::Terminate(message) => {
                writeln!(out, "{indent}terminate({});", flat_expr(model, message)).unwrap()
            }
        }
    }
}

fn flow_sum(model: &FlatModel, terms: &[(f64, super::VarId)]) -> String {
    let mut text = String::new();
    for (k, (sign, v)) in terms.iter().enumerate() {
        let name = &quoted(&model.variable(*v).name);
        match (k, *sign < 0.0) {
            (0, false) => text.push_str(name),
            (0, true) => write!(text, "-{name}").unwrap(),
            (_, false) => write!(text, " + {name}").unwrap(),
            (_, true) => write!(text, " - {name}").unwrap(),
        }
    }
    text
}

/// A flat expression as text, through the syntax printer (names as the flat model
/// writes them: `vol.port.p`, for messages).
pub fn expr(model: &FlatModel, e: &FlatExpr) -> String {
    print_expr(&to_syntax(model, e, false))
}

/// A flat expression as flat Modelica: names that are not identifiers quoted.
fn flat_expr(model: &FlatModel, e: &FlatExpr) -> String {
    print_expr(&to_syntax(model, e, true))
}

fn to_syntax(model: &FlatModel, e: &FlatExpr, quote: bool) -> Expr {
    let to_syntax = |e: &FlatExpr| to_syntax(model, e, quote);
    let name = |n: &str| if quote { quoted(n) } else { n.to_string() };
    let kind = match e {
        FlatExpr::Literal(l) => return literal(l, quote),
        FlatExpr::Var(v) => ExprKind::Ref(reference(&name(&model.variable(*v).name))),
        FlatExpr::Time => ExprKind::Ref(reference("time")),
        FlatExpr::Unary(op, a) => ExprKind::Unary {
            op: *op,
            operand: Box::new(to_syntax(a)),
        },
        FlatExpr::Binary(op, a, b) => ExprKind::Binary {
            op: *op,
            lhs: Box::new(to_syntax(a)),
            rhs: Box::new(to_syntax(b)),
        },
        FlatExpr::If {
            branches,
            otherwise,
        } => ExprKind::If {
            branches: branches
                .iter()
                .map(|(c, v)| (to_syntax(c), to_syntax(v)))
                .collect(),
            otherwise: Box::new(to_syntax(otherwise)),
        },
        FlatExpr::Builtin(b, args) => call(CallTarget::Ref(reference(b.name())), args, &to_syntax),
        FlatExpr::Call(f, args) => call(CallTarget::Ref(reference(&name(f))), args, &to_syntax),
    };
    Expr::new(kind, Span::default())
}

fn call(
    function: CallTarget,
    args: &[FlatExpr],
    to_syntax: &dyn Fn(&FlatExpr) -> Expr,
) -> ExprKind {
    let positional = args
        .iter()
        .map(|a| FunctionArg::Expr(to_syntax(a)))
        .collect();
    ExprKind::Call {
        function,
        args: Box::new(FunctionArgs {
            positional,
            ..FunctionArgs::default()
        }),
    }
}

fn literal(l: &Literal, quote: bool) -> Expr {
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
        } if quote && !PREDEFINED_ENUMERATIONS.contains(&type_name.as_str()) => (
            ExprKind::Ref(reference(&format!(
                "{}.{}",
                quoted(type_name),
                quoted(literal)
            ))),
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
        name: name.into(),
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
