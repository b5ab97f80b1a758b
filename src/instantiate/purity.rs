//! Purity (spec 12.3): an `impure` function may be called only from impure functions,
//! when-equations and when-statements, initial equations and algorithms, bindings of
//! parameters and constants, and inside `pure(...)`. A function declared `pure` that calls
//! an impure one is refused (E0492), and so is a function declared `impure` called in an
//! equation or algorithm of a model outside those places (E0493) or in an attribute
//! modifier such as `start = f()` (E0495: an attribute is no binding). A function without a
//! prefix is not checked: the MSL's such functions call impure ones (they are taken as
//! impure, as other tools do, but their calls are not refused).
//!
//! Reads the classes of the instance tree (with their bases), their equation and algorithm
//! sections and component bindings, and the functions they call, transitively, found
//! through the library from the class that writes each call; adds errors, changes nothing
//! else. Calls whose name does not resolve to a function are left to the other checks.

use std::collections::BTreeSet;

use super::Instantiator;
use super::error::InstErrorKind;
use super::lookup::{TypeRef, elements};
use super::tree::InstanceKind;
use crate::library::ClassId;
use crate::syntax::ast::{
    Argument, CallTarget, ClassDef, ClassKind, ComponentRef, ElementKind, Equation, EquationKind,
    Expr, ExprKind, FunctionArg, FunctionArgs, ModificationValue, Purity, Section, Statement,
    StatementKind, Subscript, Variability,
};

/// What is wrong with a call of an impure function.
#[derive(Clone, Debug, PartialEq)]
pub enum PurityFault {
    /// The pure function `caller` calls it (E0492).
    CalledFromPure { caller: String },
    /// It is called in an equation or algorithm outside when-clauses and initial sections
    /// (E0493).
    CalledInEquation,
    /// It is called in an attribute modifier (`start = f()`), which is no binding (E0495).
    CalledInModifier,
}

impl PurityFault {
    pub fn code(&self) -> &'static str {
        match self {
            PurityFault::CalledFromPure { .. } => "E0492",
            PurityFault::CalledInEquation => "E0493",
            PurityFault::CalledInModifier => "E0495",
        }
    }
}

/// One call found: the name as written and whether an impure function is refused there.
type Found<'e> = (&'e ComponentRef, bool);

impl Instantiator<'_> {
    /// Checks the calls of impure functions in the model's classes and in every function
    /// they call.
    pub(crate) fn check_purity(&mut self) {
        let mut functions = BTreeSet::new();
        for class in self.model_classes() {
            let Some(def) = self.library.def(class) else {
                continue;
            };
            let (mut calls, mut in_modifiers) = (Vec::new(), Vec::new());
            model_calls(def, &mut calls);
            attribute_calls(def, &mut in_modifiers);
            let faults = (calls
                .into_iter()
                .map(|c| (c, PurityFault::CalledInEquation)))
            .chain(
                in_modifiers
                    .into_iter()
                    .map(|c| (c, PurityFault::CalledInModifier)),
            );
            for ((r, restricted), fault) in faults {
                let Some((callee, impure)) = self.function_called(class, r) else {
                    continue;
                };
                functions.insert(callee);
                if impure && restricted {
                    let function = self.library.full_name(callee);
                    self.error(InstErrorKind::Purity { function, fault }, r.span);
                }
            }
        }
        self.check_functions(functions);
    }

    /// The functions called, transitively: a pure one's calls of impure ones are errors.
    fn check_functions(&mut self, mut todo: BTreeSet<ClassId>) {
        let mut seen = BTreeSet::new();
        while let Some(f) = todo.pop_first() {
            if !seen.insert(f) || seen.len() > 4096 {
                continue;
            }
            let Some(def) = self.library.def(f) else {
                continue;
            };
            // Only a function declared `pure` is held to it: one without a prefix that
            // calls an impure function is taken as impure, as the MSL writes them
            // (`FastFourierTransform.realFFTwriteToFile` prints).
            let pure = matches!(
                def.kind,
                ClassKind::Function {
                    purity: Purity::Pure,
                    ..
                }
            );
            let mut calls = Vec::new();
            function_calls(def, &mut calls);
            for (r, restricted) in calls {
                let Some((callee, impure)) = self.function_called(f, r) else {
                    continue;
                };
                todo.insert(callee);
                if pure && impure && restricted {
                    let (function, caller) =
                        (self.library.full_name(callee), self.library.full_name(f));
                    let fault = PurityFault::CalledFromPure { caller };
                    self.error(InstErrorKind::Purity { function, fault }, r.span);
                }
            }
        }
    }

    /// The function a call names, looked up from `from`, and whether it is impure.
    fn function_called(&self, from: ClassId, r: &ComponentRef) -> Option<(ClassId, bool)> {
        let name = r.as_name(r.parts.len());
        let Some(TypeRef::Class(callee)) = self.lookup.class(Some(from), &name) else {
            return None;
        };
        match self.library.def(callee)?.kind {
            ClassKind::Function { purity, .. } => Some((callee, purity == Purity::Impure)),
            _ => None,
        }
    }

    /// The classes of the instance tree and their bases.
    fn model_classes(&self) -> BTreeSet<ClassId> {
        let mut todo: Vec<ClassId> = (self.tree.instances.iter())
            .filter_map(|i| match i.kind {
                InstanceKind::Composite { class, .. } => Some(class),
                InstanceKind::Scalar(_) => None,
            })
            .collect();
        let mut seen = BTreeSet::new();
        while let Some(class) = todo.pop() {
            if !seen.insert(class) {
                continue;
            }
            if let Some(def) = self.library.def(class) {
                todo.extend(self.lookup.bases(class, def));
            }
        }
        seen
    }
}

/// The calls of a model's sections and of its variables' bindings; restricted outside
/// initial sections, when-clauses and bindings of parameters and constants.
fn model_calls<'e>(def: &'e ClassDef, out: &mut Vec<Found<'e>>) {
    for (element, _) in elements(def) {
        if let ElementKind::Component { clause, .. } = &element.kind {
            let fixed = matches!(
                clause.prefix.variability,
                Some(Variability::Parameter | Variability::Constant)
            );
            for decl in &clause.components {
                let binding = decl.modification.as_ref().and_then(|m| m.binding.as_ref());
                if let Some(ModificationValue::Expr(e)) = binding.map(|b| &b.value) {
                    expr(e, !fixed, out);
                }
            }
        }
    }
    for section in def.composition().map_or(&[][..], |c| &c.sections[..]) {
        match section {
            Section::Equations { initial, equations } => {
                equations.iter().for_each(|e| equation(e, !initial, out))
            }
            Section::Algorithm {
                initial,
                statements,
            } => statements.iter().for_each(|s| statement(s, !initial, out)),
            _ => {}
        }
    }
}

/// The calls in the attribute modifiers of a model's components (`Real x(start = f())`):
/// restricted whatever the variability, as an attribute is no binding (spec 12.3).
fn attribute_calls<'e>(def: &'e ClassDef, out: &mut Vec<Found<'e>>) {
    const ATTRIBUTES: [&str; 9] = [
        "start",
        "fixed",
        "nominal",
        "min",
        "max",
        "quantity",
        "unit",
        "displayUnit",
        "stateSelect",
    ];
    for (element, _) in elements(def) {
        let ElementKind::Component { clause, .. } = &element.kind else {
            continue;
        };
        let modifications =
            (clause.components.iter()).filter_map(|d| d.modification.as_ref()?.arguments.as_ref());
        for argument in modifications.flat_map(|c| &c.arguments) {
            let Argument::Modify(m) = argument else {
                continue;
            };
            let [name] = m.name.parts.as_slice() else {
                continue;
            };
            let binding = m.modification.as_ref().and_then(|m| m.binding.as_ref());
            if let Some(ModificationValue::Expr(e)) = binding.map(|b| &b.value)
                && ATTRIBUTES.contains(&name.name.as_str())
            {
                expr(e, true, out);
            }
        }
    }
}

/// The calls of a function's bindings and algorithms, all restricted (outside `pure(...)`).
fn function_calls<'e>(def: &'e ClassDef, out: &mut Vec<Found<'e>>) {
    for (element, _) in elements(def) {
        if let ElementKind::Component { clause, .. } = &element.kind {
            for decl in &clause.components {
                let binding = decl.modification.as_ref().and_then(|m| m.binding.as_ref());
                if let Some(ModificationValue::Expr(e)) = binding.map(|b| &b.value) {
                    expr(e, true, out);
                }
            }
        }
    }
    for section in def.composition().map_or(&[][..], |c| &c.sections[..]) {
        if let Section::Algorithm { statements, .. } = section {
            statements.iter().for_each(|s| statement(s, true, out));
        }
    }
}

fn equation<'e>(e: &'e Equation, restricted: bool, out: &mut Vec<Found<'e>>) {
    match &e.kind {
        EquationKind::Simple { lhs, rhs } => {
            expr(lhs, restricted, out);
            expr(rhs, restricted, out);
        }
        EquationKind::If {
            branches,
            otherwise,
        } => {
            for (c, body) in branches {
                expr(c, restricted, out);
                body.iter().for_each(|e| equation(e, restricted, out));
            }
            for e in otherwise.iter().flatten() {
                equation(e, restricted, out);
            }
        }
        EquationKind::For { indices, body } => {
            for r in indices.iter().filter_map(|i| i.range.as_ref()) {
                expr(r, restricted, out);
            }
            body.iter().for_each(|e| equation(e, restricted, out));
        }
        EquationKind::When { branches } => {
            for (c, body) in branches {
                expr(c, restricted, out);
                body.iter().for_each(|e| equation(e, false, out));
            }
        }
        EquationKind::Call { function, args } => {
            out.push((function, restricted));
            arguments(args, restricted, out);
        }
        EquationKind::Connect { .. } => {}
    }
}

fn statement<'e>(s: &'e Statement, restricted: bool, out: &mut Vec<Found<'e>>) {
    let all = |body: &'e [Statement], restricted, out: &mut Vec<Found<'e>>| {
        body.iter().for_each(|s| statement(s, restricted, out))
    };
    match &s.kind {
        StatementKind::Assign { value, .. } => expr(value, restricted, out),
        StatementKind::Call { function, args }
        | StatementKind::MultiAssign { function, args, .. } => {
            out.push((function, restricted));
            arguments(args, restricted, out);
        }
        StatementKind::If {
            branches,
            otherwise,
        } => {
            for (c, body) in branches {
                expr(c, restricted, out);
                all(body, restricted, out);
            }
            all(otherwise.as_deref().unwrap_or(&[]), restricted, out);
        }
        StatementKind::For { indices, body } => {
            for r in indices.iter().filter_map(|i| i.range.as_ref()) {
                expr(r, restricted, out);
            }
            all(body, restricted, out);
        }
        StatementKind::While { condition, body } => {
            expr(condition, restricted, out);
            all(body, restricted, out);
        }
        StatementKind::When { branches } => {
            for (c, body) in branches {
                expr(c, restricted, out);
                all(body, false, out);
            }
        }
        StatementKind::Break | StatementKind::Return => {}
    }
}

fn arguments<'e>(args: &'e FunctionArgs, restricted: bool, out: &mut Vec<Found<'e>>) {
    let named = args.named.iter().map(|n| &n.value);
    for a in args.positional.iter().chain(named) {
        if let FunctionArg::Expr(e) = a {
            expr(e, restricted, out);
        }
    }
    for r in args
        .comprehension
        .iter()
        .flatten()
        .filter_map(|i| i.range.as_ref())
    {
        expr(r, restricted, out);
    }
}

fn expr<'e>(e: &'e Expr, restricted: bool, out: &mut Vec<Found<'e>>) {
    let each = |items: &[&'e Expr], out: &mut Vec<Found<'e>>| {
        items.iter().for_each(|x| expr(x, restricted, out))
    };
    match &e.kind {
        ExprKind::Call { function, args } => match function {
            CallTarget::Ref(r) => {
                out.push((r, restricted));
                arguments(args, restricted, out);
            }
            CallTarget::Pure => arguments(args, false, out),
            CallTarget::Der | CallTarget::Initial => arguments(args, restricted, out),
        },
        ExprKind::Unary { operand, .. } => expr(operand, restricted, out),
        ExprKind::Binary { lhs, rhs, .. } => each(&[lhs, rhs], out),
        ExprKind::Range { start, step, stop } => {
            each(&[start, stop], out);
            if let Some(s) = step {
                expr(s, restricted, out);
            }
        }
        ExprKind::If {
            branches,
            otherwise,
        } => {
            for (c, v) in branches {
                each(&[c, v], out);
            }
            expr(otherwise, restricted, out);
        }
        ExprKind::Tuple(items) => items
            .iter()
            .flatten()
            .for_each(|x| expr(x, restricted, out)),
        ExprKind::Index { base, subscripts } => {
            expr(base, restricted, out);
            subscripts_calls(subscripts, restricted, out);
        }
        ExprKind::Array(items) => items.iter().for_each(|x| expr(x, restricted, out)),
        ExprKind::Matrix(rows) => rows.iter().flatten().for_each(|x| expr(x, restricted, out)),
        ExprKind::ArrayComprehension { body, indices } => {
            expr(body, restricted, out);
            for r in indices.iter().filter_map(|i| i.range.as_ref()) {
                expr(r, restricted, out);
            }
        }
        ExprKind::Ref(r) => {
            for p in &r.parts {
                subscripts_calls(&p.subscripts, restricted, out);
            }
        }
        ExprKind::Integer(_)
        | ExprKind::Real(_)
        | ExprKind::String(_)
        | ExprKind::Bool(_)
        | ExprKind::End => {}
    }
}

fn subscripts_calls<'e>(subscripts: &'e [Subscript], restricted: bool, out: &mut Vec<Found<'e>>) {
    for s in subscripts {
        if let Subscript::Expr(e) = s {
            expr(e, restricted, out);
        }
    }
}
