//! The functions a flat function's body calls, so they go into the flat model with it.
//!
//! The run time calls a flat function knowing only the flat model's functions
//! (`flat::call::Functions`): a function called only from another function's body
//! (`exlin2` calling `exlin`, `linearTemperatureDependency` calling `convertAlpha` in the
//! Modelica Standard Library) would be an unknown function (E0302) at the first call, and
//! the equation reading it NaN.
//!
//! Reads a function definition (its declarations' bindings and modifiers, its algorithm
//! sections) and the library through `Lookup`; adds definitions to the flat model's
//! functions, each once, looked up from the calling function's class (spec 5.3).

use crate::library::ClassId;
use crate::syntax::ast::{
    CallTarget, ClassDef, ClassModification, ComponentRef, Element, ElementKind, Equation,
    EquationKind, Expr, ExprKind, FunctionArg, FunctionArgs, Modification, ModificationValue,
    Section, Statement, StatementKind, Subscript,
};

use super::Instantiator;
use super::lookup::TypeRef;

impl<'a> Instantiator<'a> {
    /// Adds `class`'s definition to the flat model's functions (once), then the functions
    /// its body calls, transitively.
    pub(crate) fn add_flat_function(&mut self, class: ClassId) -> Option<()> {
        let mut pending = vec![class];
        let mut first = true;
        while let Some(class) = pending.pop() {
            let full = self.library.full_name(class);
            if self.flat.model.functions.iter().any(|f| f.name == full) {
                first = false;
                continue;
            }
            let Some(definition) = self.self_contained_function(class) else {
                if first {
                    return None;
                }
                continue;
            };
            first = false;
            let mut called = Vec::new();
            calls_in_class(&definition, &mut called);
            for r in called {
                if let Some(callee) = self.called_function(class, r) {
                    pending.push(callee);
                }
            }
            self.flat.model.functions.push(crate::flat::FlatFunction {
                name: full,
                definition,
            });
        }
        Some(())
    }

    /// The function a call inside function `from` names, if it is one of the library's.
    fn called_function(&self, from: ClassId, r: &ComponentRef) -> Option<ClassId> {
        let name = r.as_name(r.parts.len());
        let Some(TypeRef::Class(c)) = self.class_in_scope(None, from, &name) else {
            return None;
        };
        let def = self.library.def(c)?;
        matches!(def.kind, crate::syntax::ast::ClassKind::Function { .. }).then_some(c)
    }
}

/// The call targets in a function definition (with repeats).
fn calls_in_class<'d>(def: &'d ClassDef, out: &mut Vec<&'d ComponentRef>) {
    let Some(c) = def.composition() else { return };
    let elements = c.sections.iter().filter_map(|s| match s {
        Section::Public(list) | Section::Protected(list) => Some(list.iter()),
        _ => None,
    });
    for element in c.elements.iter().chain(elements.flatten()) {
        calls_in_element(element, out);
    }
    for section in &c.sections {
        match section {
            Section::Algorithm { statements, .. } => statements_calls(statements, out),
            Section::Equations { equations, .. } => equations_calls(equations, out),
            _ => {}
        }
    }
}

fn calls_in_element<'d>(element: &'d Element, out: &mut Vec<&'d ComponentRef>) {
    let ElementKind::Component { clause, .. } = &element.kind else {
        return;
    };
    subscripts_calls(&clause.subscripts, out);
    for decl in &clause.components {
        subscripts_calls(&decl.subscripts, out);
        if let Some(m) = &decl.modification {
            modification_calls(m, out);
        }
    }
}

fn modification_calls<'d>(m: &'d Modification, out: &mut Vec<&'d ComponentRef>) {
    if let Some(arguments) = &m.arguments {
        class_modification_calls(arguments, out);
    }
    if let Some(ModificationValue::Expr(e)) = m.binding.as_ref().map(|b| &b.value) {
        expr_calls(e, out);
    }
}

fn class_modification_calls<'d>(m: &'d ClassModification, out: &mut Vec<&'d ComponentRef>) {
    for argument in &m.arguments {
        if let crate::syntax::ast::Argument::Modify(em) = argument
            && let Some(m) = &em.modification
        {
            modification_calls(m, out);
        }
    }
}

fn statements_calls<'d>(statements: &'d [Statement], out: &mut Vec<&'d ComponentRef>) {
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
                for (condition, body) in branches {
                    expr_calls(condition, out);
                    statements_calls(body, out);
                }
                statements_calls(otherwise.as_deref().unwrap_or_default(), out);
            }
            StatementKind::For { indices, body } => {
                indices
                    .iter()
                    .flat_map(|i| &i.range)
                    .for_each(|r| expr_calls(r, out));
                statements_calls(body, out);
            }
            StatementKind::While { condition, body } => {
                expr_calls(condition, out);
                statements_calls(body, out);
            }
            StatementKind::When { branches } => {
                for (condition, body) in branches {
                    expr_calls(condition, out);
                    statements_calls(body, out);
                }
            }
            StatementKind::Break | StatementKind::Return => {}
        }
    }
}

/// Equations have no place in a function; read anyway, so nothing they call is missed.
fn equations_calls<'d>(equations: &'d [Equation], out: &mut Vec<&'d ComponentRef>) {
    for e in equations {
        if let EquationKind::Simple { lhs, rhs } = &e.kind {
            expr_calls(lhs, out);
            expr_calls(rhs, out);
        }
    }
}

fn args_calls<'d>(args: &'d FunctionArgs, out: &mut Vec<&'d ComponentRef>) {
    let named = args.named.iter().map(|n| &n.value);
    for arg in args.positional.iter().chain(named) {
        if let FunctionArg::Expr(e) = arg {
            expr_calls(e, out);
        }
    }
    let ranges = args.comprehension.iter().flatten().flat_map(|i| &i.range);
    ranges.for_each(|r| expr_calls(r, out));
}

fn subscripts_calls<'d>(subscripts: &'d [Subscript], out: &mut Vec<&'d ComponentRef>) {
    for s in subscripts {
        if let Subscript::Expr(e) = s {
            expr_calls(e, out);
        }
    }
}

fn expr_calls<'d>(e: &'d Expr, out: &mut Vec<&'d ComponentRef>) {
    match &e.kind {
        ExprKind::Call { function, args } => {
            if let CallTarget::Ref(r) = function {
                out.push(r);
            }
            args_calls(args, out);
        }
        ExprKind::Ref(r) => r
            .parts
            .iter()
            .for_each(|p| subscripts_calls(&p.subscripts, out)),
        ExprKind::Unary { operand, .. } => expr_calls(operand, out),
        ExprKind::Binary { lhs, rhs, .. } => {
            expr_calls(lhs, out);
            expr_calls(rhs, out);
        }
        ExprKind::Range { start, step, stop } => {
            expr_calls(start, out);
            step.iter().for_each(|s| expr_calls(s, out));
            expr_calls(stop, out);
        }
        ExprKind::If {
            branches,
            otherwise,
        } => {
            for (condition, value) in branches {
                expr_calls(condition, out);
                expr_calls(value, out);
            }
            expr_calls(otherwise, out);
        }
        ExprKind::Tuple(items) => items.iter().flatten().for_each(|i| expr_calls(i, out)),
        ExprKind::Index { base, subscripts } => {
            expr_calls(base, out);
            subscripts_calls(subscripts, out);
        }
        ExprKind::Array(items) => items.iter().for_each(|i| expr_calls(i, out)),
        ExprKind::ArrayComprehension { body, indices } => {
            expr_calls(body, out);
            indices
                .iter()
                .flat_map(|i| &i.range)
                .for_each(|r| expr_calls(r, out));
        }
        ExprKind::Matrix(rows) => rows.iter().flatten().for_each(|i| expr_calls(i, out)),
        ExprKind::Integer(_)
        | ExprKind::Real(_)
        | ExprKind::String(_)
        | ExprKind::Bool(_)
        | ExprKind::End => {}
    }
}
