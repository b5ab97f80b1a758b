//! A function's `inverse` annotations (spec 12.8): `inverse(u = f_inv(y, p))` on
//! `function f(input u, input p, output y)` says that `u = f_inv(y, p)` solves `y = f(u, p)`
//! for `u`. Reads the class annotation; the names of the inverse function are rewritten by
//! instantiation to full names (as those of `derivative` annotations). Changes nothing else.

use crate::syntax::ast::{
    Argument, CallTarget, ClassDef, ClassModification, ExprKind, FunctionArg, ModificationValue,
    Span,
};

/// One `u = f_inv(args)` of an `inverse(...)` annotation.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseAnnotation {
    /// The input it solves for.
    pub input: String,
    /// The inverse function as written (dotted), or as resolved (the full name).
    pub function: String,
    /// Its arguments: names of the function's inputs and output, in order; an argument
    /// that is not a plain name is an empty string.
    pub args: Vec<String>,
    pub span: Span,
}

fn inverse_entries(def: &ClassDef) -> Vec<&crate::syntax::ast::ElementModification> {
    let Some(annotation) = super::function_annotation::class_annotation(def) else {
        return Vec::new();
    };
    let inverses = annotation.arguments.iter().filter_map(|a| match a {
        Argument::Modify(m) if m.name.dotted() == "inverse" => m.modification.as_ref(),
        _ => None,
    });
    let lists = inverses.filter_map(|m| m.arguments.as_ref());
    lists
        .flat_map(|l: &ClassModification| l.arguments.iter())
        .filter_map(|a| match a {
            Argument::Modify(m) => Some(m),
            _ => None,
        })
        .collect()
}

/// Every `u = f_inv(...)` of `def`'s `inverse` annotations, in the order written; an entry
/// whose value is not a call of a named function has an empty `function`.
pub fn inverse_annotations(def: &ClassDef) -> Vec<InverseAnnotation> {
    let entries = inverse_entries(def).into_iter();
    entries
        .map(|m| {
            let (function, args) = call_of(m).unwrap_or_default();
            InverseAnnotation {
                input: m.name.dotted(),
                function,
                args,
                span: m.span,
            }
        })
        .collect()
}

/// The function name and the argument names of an entry's value.
fn call_of(m: &crate::syntax::ast::ElementModification) -> Option<(String, Vec<String>)> {
    let binding = m.modification.as_ref()?.binding.as_ref()?;
    let ModificationValue::Expr(e) = &binding.value else {
        return None;
    };
    let ExprKind::Call {
        function: CallTarget::Ref(r),
        args,
    } = &e.kind
    else {
        return None;
    };
    let function: Vec<&str> = r.parts.iter().map(|p| p.ident.name.as_str()).collect();
    let args = args.positional.iter().map(|a| match a {
        FunctionArg::Expr(x) => match &x.kind {
            ExprKind::Ref(n) if n.parts.len() == 1 && n.parts[0].subscripts.is_empty() => {
                n.parts[0].ident.name.to_string()
            }
            _ => String::new(),
        },
        FunctionArg::Partial { .. } => String::new(),
    });
    Some((function.join("."), args.collect()))
}

/// Replaces the function name of the `index`th inverse entry of `def` by the global
/// reference `.full`.
pub fn resolve_inverse_name(def: &mut ClassDef, index: usize, full: &str) {
    use crate::syntax::ast::ClassBody;
    let (ClassBody::Long { composition, .. } | ClassBody::Extends { composition, .. }) =
        &mut def.body
    else {
        return;
    };
    let Some(annotation) = composition.annotation.as_mut() else {
        return;
    };
    let inverses = annotation.arguments.iter_mut().filter_map(|a| match a {
        Argument::Modify(m) if m.name.dotted() == "inverse" => m.modification.as_mut(),
        _ => None,
    });
    let entries = inverses
        .filter_map(|m| m.arguments.as_mut())
        .flat_map(|l| l.arguments.iter_mut())
        .filter_map(|a| match a {
            Argument::Modify(m) => Some(m),
            _ => None,
        });
    let Some(m) = entries.into_iter().nth(index) else {
        return;
    };
    let binding = m.modification.as_mut().and_then(|x| x.binding.as_mut());
    let Some(ModificationValue::Expr(e)) = binding.map(|b| &mut b.value) else {
        return;
    };
    if let ExprKind::Call {
        function: CallTarget::Ref(r),
        ..
    } = &mut e.kind
    {
        let span = r.span;
        let parts = full.split('.').map(|p| crate::syntax::ast::RefPart {
            ident: crate::syntax::ast::Ident {
                name: p.into(),
                span,
            },
            subscripts: Vec::new(),
        });
        r.parts = parts.collect();
        r.global = true;
    }
}
