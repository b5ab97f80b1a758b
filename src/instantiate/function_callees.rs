//! The functions and record constructors a flat function's body calls (and the records its
//! variables are declared with), added to the flat model with it: the run time calls a function knowing only the flat model's functions
//! (`flat::call`), so `y := R(a = x)` or a call of a helper function inside a function
//! called during the simulation needs those definitions there too (found by their full
//! names from the caller's enclosing classes, as the run time looks them up).
//!
//! Reads a function's definition (its bindings and algorithm statements) and the library;
//! adds flat functions.

use crate::flat::FlatFunction;
use crate::library::ClassId;
use crate::syntax::ast::{
    CallTarget, ClassDef, ClassKind, ComponentRef, ElementKind, Expr, ExprKind, FunctionArg,
    FunctionArgs, ModificationValue, Section, Statement, StatementKind, Subscript,
};

use super::Instantiator;
use super::lookup::{TypeRef, elements};

/// How many functions one call may bring in (a guard against runaway libraries).
const MAX_CALLEES: usize = 256;

impl<'a> Instantiator<'a> {
    /// Adds the functions and records `definition` (of class `class`) calls, and theirs,
    /// to the flat model's functions, each once.
    pub(crate) fn add_callees(&mut self, class: ClassId, definition: &ClassDef) {
        let mut pending = vec![(class, called_names(definition))];
        let mut added = 0;
        while let Some((from, names)) = pending.pop() {
            for name in names {
                let Some(TypeRef::Class(callee)) = self.lookup.class(Some(from), &name) else {
                    continue;
                };
                let full = self.library.full_name(callee);
                if added >= MAX_CALLEES {
                    continue;
                }
                let Some(def) = self.callable_definition(callee) else {
                    continue;
                };
                if let Some(known) = self.flat.model.functions.iter().find(|f| f.name == full) {
                    if known.definition != def {
                        self.called_in_two_packages(&full, name.span);
                    }
                    continue;
                }
                pending.push((callee, called_names(&def)));
                self.flat.model.functions.push(FlatFunction {
                    name: full,
                    definition: def,
                    output_field: Vec::new(),
                });
                added += 1;
            }
        }
    }

    /// A callee added once by its full name reads one package's constants: called again
    /// from a function reached through another package that inherits it (`Other.twice`
    /// calling `scaled` written in `Base`, after `Gas.twice` did; in the MSL, two media
    /// whose functions call `PartialMedium.setState_pTX` with their own `reference_X`),
    /// it would silently read the first package's. Refused until callees are named per
    /// package.
    fn called_in_two_packages(&mut self, full: &str, span: crate::syntax::ast::Span) {
        let what = format!(
            "`{full}` called from functions reached through two packages that give it \
             different constants"
        );
        self.unsupported(&what, span);
    }

    /// A function's self-contained definition, or a record's (its constructor).
    fn callable_definition(&self, class: ClassId) -> Option<ClassDef> {
        let def = match self.library.def(class)?.kind {
            ClassKind::Function { .. } => {
                // Its package constants as literals, like the function called directly.
                self.with_package_constants(class, self.self_contained_function(class)?)
            }
            ClassKind::Record => self.library.def(class).cloned()?,
            _ => return None,
        };
        Some(self.with_plain_types(class, def))
    }
}

/// The names of the classes called in a definition's bindings and algorithms, and of its
/// components' types (records).
fn called_names(def: &ClassDef) -> Vec<crate::syntax::ast::Name> {
    let mut out = Vec::new();
    let mut names: Vec<crate::syntax::ast::Name> = Vec::new();
    for (element, _) in elements(def) {
        if let ElementKind::Component { clause, .. } = &element.kind {
            names.push(clause.type_name.clone());
            for decl in &clause.components {
                let binding = decl.modification.as_ref().and_then(|m| m.binding.as_ref());
                if let Some(ModificationValue::Expr(e)) = binding.map(|b| &b.value) {
                    expr_calls(e, &mut out);
                }
            }
        }
    }
    for section in def.composition().map_or(&[][..], |c| &c.sections[..]) {
        if let Section::Algorithm { statements, .. } = section {
            statements_calls(statements, &mut out);
        }
    }
    names.extend(out.into_iter().map(|r| r.as_name(r.parts.len())));
    let mut unique: Vec<crate::syntax::ast::Name> = Vec::new();
    for name in names {
        if !unique.iter().any(|n| n.dotted() == name.dotted()) {
            unique.push(name);
        }
    }
    unique
}

fn statements_calls<'e>(statements: &'e [Statement], out: &mut Vec<&'e ComponentRef>) {
    for s in statements {
        match &s.kind {
            StatementKind::Assign { value, .. } => expr_calls(value, out),
            StatementKind::Call { function, args }
            | StatementKind::MultiAssign { function, args, .. } => {
                out.push(function);
                args_calls(args, out);
            }
            StatementKind::If {
                branches,
                otherwise,
            } => {
                for (c, body) in branches {
                    expr_calls(c, out);
                    statements_calls(body, out);
                }
                statements_calls(otherwise.as_deref().unwrap_or(&[]), out);
            }
            StatementKind::When { branches } => branches.iter().for_each(|(c, body)| {
                expr_calls(c, out);
                statements_calls(body, out);
            }),
            StatementKind::For { indices, body } => {
                indices
                    .iter()
                    .filter_map(|i| i.range.as_ref())
                    .for_each(|e| expr_calls(e, out));
                statements_calls(body, out);
            }
            StatementKind::While { condition, body } => {
                expr_calls(condition, out);
                statements_calls(body, out);
            }
            StatementKind::Break | StatementKind::Return => {}
        }
    }
}

fn args_calls<'e>(args: &'e FunctionArgs, out: &mut Vec<&'e ComponentRef>) {
    let named = args.named.iter().map(|n| &n.value);
    for a in args.positional.iter().chain(named) {
        if let FunctionArg::Expr(e) = a {
            expr_calls(e, out);
        }
    }
    for i in args.comprehension.iter().flatten() {
        if let Some(e) = &i.range {
            expr_calls(e, out);
        }
    }
}

fn all_calls<'e>(items: impl Iterator<Item = &'e Expr>, out: &mut Vec<&'e ComponentRef>) {
    items.for_each(|x| expr_calls(x, out));
}

fn expr_calls<'e>(e: &'e Expr, out: &mut Vec<&'e ComponentRef>) {
    match &e.kind {
        ExprKind::Call { function, args } => {
            if let CallTarget::Ref(r) = function {
                out.push(r);
            }
            args_calls(args, out);
        }
        ExprKind::Unary { operand, .. } => expr_calls(operand, out),
        ExprKind::Binary { lhs, rhs, .. } => all_calls([&**lhs, &**rhs].into_iter(), out),
        ExprKind::Range { start, step, stop } => {
            all_calls([&**start, &**stop].into_iter().chain(step.as_deref()), out)
        }
        ExprKind::If {
            branches,
            otherwise,
        } => {
            let values = branches.iter().flat_map(|(c, v)| [c, v]);
            all_calls(values.chain([&**otherwise]), out)
        }
        ExprKind::Tuple(items) => all_calls(items.iter().flatten(), out),
        ExprKind::Index { base, subscripts } => {
            expr_calls(base, out);
            subscripts_calls(subscripts, out);
        }
        ExprKind::Array(items) => all_calls(items.iter(), out),
        ExprKind::Matrix(rows) => all_calls(rows.iter().flatten(), out),
        ExprKind::ArrayComprehension { body, indices } => {
            expr_calls(body, out);
            indices
                .iter()
                .filter_map(|i| i.range.as_ref())
                .for_each(|e| expr_calls(e, out));
        }
        ExprKind::Ref(r) => r
            .parts
            .iter()
            .for_each(|p| subscripts_calls(&p.subscripts, out)),
        ExprKind::Integer(_)
        | ExprKind::Real(_)
        | ExprKind::String(_)
        | ExprKind::Bool(_)
        | ExprKind::End => {}
    }
}

fn subscripts_calls<'e>(subscripts: &'e [Subscript], out: &mut Vec<&'e ComponentRef>) {
    for s in subscripts {
        if let Subscript::Expr(e) = s {
            expr_calls(e, out);
        }
    }
}
