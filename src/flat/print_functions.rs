//! The flat model's functions as flat Modelica that reads back as the same functions: each
//! is named by its full name as one quoted identifier (`'HydroSim.Restrictions.regRoot'`,
//! the `'f#2'` specialisations), and every name its body calls or declares a variable of
//! (a record) is rewritten to the quoted full name it resolves to at run time
//! ([`super::call::resolve_function`], Modelica's lookup through the enclosing classes).
//! A variant keeping one field of a record output (`'f:b:c'`) becomes a small function
//! that calls the plain one and returns that field.
//!
//! Reads the flat functions; changes nothing.

use super::FlatFunction;
use super::call::resolve_function;
use crate::syntax::ast::{
    Binding, CallTarget, Causality, ClassBody, ClassDef, ComponentRef, Element, ElementKind, Expr,
    ExprKind, FunctionArg, FunctionArgs, Ident, ModificationValue, Name, RefPart, Section, Span,
    Statement, StatementKind, Subscript,
};

/// A name as one identifier of flat Modelica: as it is when it is an identifier (or
/// already quoted), else quoted (`'vol.port.p'`, `'p[3]'`).
pub fn quoted(name: &str) -> String {
    let mut chars = name.chars();
    let plain = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    let already = name.len() >= 2
        && name.starts_with('\'')
        && name.ends_with('\'')
        && !name[1..name.len() - 1].contains('\'');
    if plain || already {
        return name.to_string();
    }
    // One pass into one string: this runs for every variable and reference printed.
    let mut text = String::with_capacity(name.len() + 2);
    text.push('\'');
    for c in name.chars() {
        match c {
            '\\' => text.push_str("\\\\"),
            '\'' => text.push_str("\\'"),
            _ => text.push(c),
        }
    }
    text.push('\'');
    text
}

/// Function `k` of `defs` as it is printed.
pub fn printable(defs: &[FlatFunction], k: usize) -> ClassDef {
    let f = &defs[k];
    let mut def = f.definition.clone();
    if !f.output_field.is_empty()
        && let Some(field) = field_function(defs, k)
    {
        def = field;
    } else {
        let rename = |name: &str, global: bool| {
            resolve_function(defs, k, name, global).map(|i| quoted(&defs[i].name))
        };
        rename_in_class(&mut def, &rename);
    }
    let full = quoted(&f.name);
    def.name.name = full.clone().into();
    if let ClassBody::Long { end_name, .. } = &mut def.body {
        end_name.name = full.into();
    }
    def
}

/// `'f:b:c'`: the inputs of the plain function `f`, a protected variable of its output's
/// record type, `r := f(inputs)` and `y := r.b.c`.
fn field_function(defs: &[FlatFunction], k: usize) -> Option<ClassDef> {
    let f = &defs[k];
    let plain = f.name.split(':').next()?;
    let i = defs.iter().position(|d| d.name == plain)?;
    let mut def = printable(defs, i);
    let ClassBody::Long { composition: c, .. } = &mut def.body else {
        return None;
    };
    let mut inputs = Vec::new();
    let mut record = None;
    let public = c
        .elements
        .iter()
        .chain(c.sections.iter().flat_map(|s| match s {
            Section::Public(list) => list.iter(),
            _ => [].iter(),
        }));
    for element in public {
        let ElementKind::Component { clause, .. } = &element.kind else {
            continue;
        };
        match clause.prefix.causality {
            Some(Causality::Input) => {
                inputs.push(element.clone());
            }
            Some(Causality::Output) if record.is_none() => {
                record = Some(clause.type_name.clone());
            }
            _ => {}
        }
    }
    let record = record?;
    let names: Vec<String> = inputs
        .iter()
        .filter_map(|e| match &e.kind {
            ElementKind::Component { clause, .. } => Some(clause.components.iter()),
            _ => None,
        })
        .flatten()
        .map(|d| d.name.name.to_string())
        .collect();
    let text = field_text(&def.name.name, &names, &record.dotted(), &f.output_field);
    // `record` is the printed plain function's output type: already renamed.
    let file = crate::syntax::parser::parse(&text, 0).ok()?;
    let mut field = file.classes.into_iter().next()?.class;
    if let ClassBody::Long { composition, .. } = &mut field.body {
        composition.elements.splice(0..0, inputs);
    }
    Some(field)
}

fn field_text(plain: &str, inputs: &[String], record: &str, path: &[String]) -> String {
    format!(
        "function F\n  output Real y;\nprotected\n  {record} r;\nalgorithm\n  r := {plain}({});\n  \
         y := r.{};\nend F;\n",
        inputs.join(", "),
        path.join(".")
    )
}

type Rename<'r> = dyn Fn(&str, bool) -> Option<String> + 'r;

fn rename_in_class(def: &mut ClassDef, rename: &Rename) {
    let ClassBody::Long { composition: c, .. } = &mut def.body else {
        return;
    };
    let lists =
        std::iter::once(&mut c.elements).chain(c.sections.iter_mut().filter_map(|s| match s {
            Section::Public(list) | Section::Protected(list) => Some(list),
            _ => None,
        }));
    for list in lists {
        list.iter_mut().for_each(|e| rename_in_element(e, rename));
    }
    for section in &mut c.sections {
        if let Section::Algorithm { statements, .. } = section {
            rename_in_statements(statements, rename);
        }
    }
}

fn rename_in_element(element: &mut Element, rename: &Rename) {
    let ElementKind::Component { clause, .. } = &mut element.kind else {
        return;
    };
    let parts: Vec<&str> = clause
        .type_name
        .parts
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    if let Some(full) = rename(&parts.join("."), clause.type_name.global) {
        clause.type_name = Name {
            global: false,
            parts: vec![ident(full)],
            span: clause.type_name.span,
        };
    }
    rename_in_subscripts(&mut clause.subscripts, rename);
    for decl in &mut clause.components {
        rename_in_subscripts(&mut decl.subscripts, rename);
        let binding = decl.modification.as_mut().and_then(|m| m.binding.as_mut());
        if let Some(Binding {
            value: ModificationValue::Expr(e),
            ..
        }) = binding
        {
            rename_in_expr(e, rename);
        }
    }
}

fn rename_in_statements(statements: &mut [Statement], rename: &Rename) {
    for s in statements {
        match &mut s.kind {
            StatementKind::Assign { value, .. } => rename_in_expr(value, rename),
            StatementKind::Call { function, args }
            | StatementKind::MultiAssign { function, args, .. } => {
                rename_ref(function, rename);
                rename_in_args(args, rename);
            }
            StatementKind::If {
                branches,
                otherwise,
            } => {
                for (c, body) in branches {
                    rename_in_expr(c, rename);
                    rename_in_statements(body, rename);
                }
                if let Some(body) = otherwise {
                    rename_in_statements(body, rename);
                }
            }
            StatementKind::When { branches } => {
                for (c, body) in branches {
                    rename_in_expr(c, rename);
                    rename_in_statements(body, rename);
                }
            }
            StatementKind::For { indices, body } => {
                for range in indices.iter_mut().filter_map(|i| i.range.as_mut()) {
                    rename_in_expr(range, rename);
                }
                rename_in_statements(body, rename);
            }
            StatementKind::While { condition, body } => {
                rename_in_expr(condition, rename);
                rename_in_statements(body, rename);
            }
            StatementKind::Break | StatementKind::Return => {}
        }
    }
}

fn rename_in_args(args: &mut FunctionArgs, rename: &Rename) {
    let named = args.named.iter_mut().map(|n| &mut n.value);
    for a in args.positional.iter_mut().chain(named) {
        if let FunctionArg::Expr(e) = a {
            rename_in_expr(e, rename);
        }
    }
    for range in args.comprehension.iter_mut().flatten() {
        if let Some(e) = &mut range.range {
            rename_in_expr(e, rename);
        }
    }
}

fn rename_in_expr(e: &mut Expr, rename: &Rename) {
    match &mut e.kind {
        ExprKind::Call { function, args } => {
            if let CallTarget::Ref(r) = function {
                rename_ref(r, rename);
            }
            rename_in_args(args, rename);
        }
        ExprKind::Unary { operand, .. } => rename_in_expr(operand, rename),
        ExprKind::Binary { lhs, rhs, .. } => {
            rename_in_expr(lhs, rename);
            rename_in_expr(rhs, rename);
        }
        ExprKind::Range { start, step, stop } => {
            rename_in_expr(start, rename);
            if let Some(step) = step {
                rename_in_expr(step, rename);
            }
            rename_in_expr(stop, rename);
        }
        ExprKind::If {
            branches,
            otherwise,
        } => {
            for (c, v) in branches {
                rename_in_expr(c, rename);
                rename_in_expr(v, rename);
            }
            rename_in_expr(otherwise, rename);
        }
        ExprKind::Tuple(items) => items
            .iter_mut()
            .flatten()
            .for_each(|x| rename_in_expr(x, rename)),
        ExprKind::Index { base, subscripts } => {
            rename_in_expr(base, rename);
            rename_in_subscripts(subscripts, rename);
        }
        ExprKind::Array(items) => items.iter_mut().for_each(|x| rename_in_expr(x, rename)),
        ExprKind::Matrix(rows) => rows
            .iter_mut()
            .flatten()
            .for_each(|x| rename_in_expr(x, rename)),
        ExprKind::ArrayComprehension { body, indices } => {
            rename_in_expr(body, rename);
            for range in indices.iter_mut().filter_map(|i| i.range.as_mut()) {
                rename_in_expr(range, rename);
            }
        }
        ExprKind::Ref(r) => r
            .parts
            .iter_mut()
            .for_each(|p| rename_in_subscripts(&mut p.subscripts, rename)),
        ExprKind::Integer(_)
        | ExprKind::Real(_)
        | ExprKind::String(_)
        | ExprKind::Bool(_)
        | ExprKind::End => {}
    }
}

fn rename_in_subscripts(subscripts: &mut [Subscript], rename: &Rename) {
    for s in subscripts {
        if let Subscript::Expr(e) = s {
            rename_in_expr(e, rename);
        }
    }
}

/// A called name replaced by the quoted full name it resolves to (subscripts of a called
/// name do not occur).
fn rename_ref(r: &mut ComponentRef, rename: &Rename) {
    let dotted: Vec<&str> = r.parts.iter().map(|p| p.ident.name.as_str()).collect();
    if let Some(full) = rename(&dotted.join("."), r.global) {
        r.global = false;
        r.parts = vec![RefPart {
            ident: ident(full),
            subscripts: Vec::new(),
        }];
    }
}

fn ident(name: String) -> Ident {
    Ident {
        name: name.into(),
        span: Span::default(),
    }
}

#[cfg(test)]
mod tests {
    use super::quoted;

    #[test]
    fn quoted_escapes_backslashes_then_quotes() {
        assert_eq!(quoted("x_1"), "x_1");
        assert_eq!(quoted("'a.b'"), "'a.b'");
        assert_eq!(quoted("vol.port.p"), "'vol.port.p'");
        assert_eq!(quoted("p[3]"), "'p[3]'");
        assert_eq!(quoted("a\\'b"), "'a\\\\\\'b'");
        assert_eq!(quoted("'a'b'"), "'\\'a\\'b\\''");
        assert_eq!(quoted(""), "''");
    }
}
