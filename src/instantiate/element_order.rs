//! The order in which the elements of one class are instantiated. Declaration order has no
//! meaning in Modelica (spec 4.4.1: a name may be used before it is declared), but an array
//! size or a condition is evaluated while the instance tree is built, so the parameters and
//! constants it names must already be there: `Real y[n]; parameter Integer n = 2;`, or
//! `extends MO(nout = size(columns, 1)); parameter Integer columns[:] = {2};` (the
//! modifier of an extends clause is evaluated in the class that holds it, spec 7.2).
//!
//! Reads the AST of the class and its bases; changes nothing. Elements keep their written
//! order unless one names a parameter or constant that a later element declares (itself,
//! or inherited through a later `extends`); then it moves after that element. A cycle keeps
//! the written order (the evaluation reports it).

use std::collections::BTreeSet;

use crate::library::ClassId;
use crate::syntax::ast::{
    Argument, CallTarget, ClassBody, ClassModification, ComponentRef, Element, ElementKind, Expr,
    ExprKind, FunctionArg, FunctionArgs, Modification, ModificationValue, RedeclaredElement,
    Subscript, Variability,
};

use super::Instantiator;
use super::lookup::{TypeRef, builtin, elements};

/// How deep the names inherited through `extends` are gathered (cyclic extends end).
const MAX_BASE_DEPTH: usize = 32;

/// What one element declares that another may need, and what it needs.
struct Needs {
    /// Parameters and constants the element declares (an `extends`: those it inherits).
    declares: BTreeSet<String>,
    /// First identifiers of the names in its sizes, condition and modifiers.
    names: BTreeSet<String>,
}

impl<'a> Instantiator<'a> {
    /// `list` (elements of `class`) in the order to instantiate them.
    pub(crate) fn order_by_structure(
        &self,
        class: ClassId,
        mut list: Vec<(&'a Element, bool)>,
    ) -> Vec<(&'a Element, bool)> {
        let mut needs: Vec<Needs> = list.iter().map(|(e, _)| self.needs(class, e)).collect();
        if !names_a_later_declaration(&needs) {
            return list;
        }
        let mut ordered = Vec::with_capacity(list.len());
        while !list.is_empty() {
            let ready = (0..list.len()).find(|&i| {
                (0..list.len()).all(|j| j == i || needs[i].names.is_disjoint(&needs[j].declares))
            });
            let pick = ready.unwrap_or(0);
            ordered.push(list.remove(pick));
            needs.remove(pick);
        }
        ordered
    }

    fn needs(&self, class: ClassId, element: &Element) -> Needs {
        let mut names = BTreeSet::new();
        let mut declares = BTreeSet::new();
        match &element.kind {
            ElementKind::Extends(e) => {
                if let Some(m) = &e.modification {
                    arguments_names(m, &mut names);
                }
                if let Some(TypeRef::Class(base)) = self.lookup.base_class(class, &e.base) {
                    self.inherited_constants(base, 0, &mut declares);
                }
            }
            ElementKind::Component { clause, .. } => {
                let constant = is_constant(clause.prefix.variability);
                // The modifiers of a variable of a predefined type (`Real x(start = p)`)
                // fix no structure.
                let modifiers = constant || !self.is_predefined(class, &clause.type_name);
                subscripts_names(&clause.subscripts, &mut names);
                for decl in &clause.components {
                    subscripts_names(&decl.subscripts, &mut names);
                    if let Some(c) = &decl.condition {
                        expr_names(c, &mut names);
                    }
                    if let Some(m) = decl.modification.as_ref().filter(|_| modifiers) {
                        modification_names(m, &mut names);
                    }
                    if constant {
                        declares.insert(decl.name.name.to_string());
                    }
                }
                for name in &declares {
                    names.remove(name);
                }
            }
            ElementKind::Import(_) | ElementKind::Class { .. } => {}
        }
        Needs { declares, names }
    }

    /// The parameters and constants `class` declares or inherits.
    fn inherited_constants(&self, class: ClassId, depth: usize, out: &mut BTreeSet<String>) {
        let Some(def) = self.library.def(class) else {
            return;
        };
        if depth > MAX_BASE_DEPTH || !matches!(def.body, ClassBody::Long { .. }) {
            return;
        }
        for (element, _) in elements(def) {
            if let ElementKind::Component { clause, .. } = &element.kind
                && is_constant(clause.prefix.variability)
            {
                out.extend(clause.components.iter().map(|d| d.name.name.to_string()));
            }
        }
        for base in self.lookup.bases(class, def) {
            self.inherited_constants(base, depth + 1, out);
        }
    }

    /// Whether `name`, seen from `class`, is a predefined type or a short class of one.
    fn is_predefined(&self, class: ClassId, name: &crate::syntax::ast::Name) -> bool {
        if name.parts.len() == 1 && builtin(&name.parts[0].name).is_some() {
            return true;
        }
        let mut at = match self.lookup.class(Some(class), name) {
            Some(TypeRef::Builtin(_)) => return true,
            Some(TypeRef::Class(c)) => c,
            None => return false,
        };
        for _ in 0..MAX_BASE_DEPTH {
            let Some(ClassBody::Short { base, .. }) = self.library.def(at).map(|d| &d.body) else {
                return false;
            };
            let from = self.library.class(at).parent;
            match self.lookup.class(from, base) {
                Some(TypeRef::Builtin(_)) => return true,
                Some(TypeRef::Class(c)) => at = c,
                None => return false,
            }
        }
        false
    }
}

/// Whether some element names what a later element declares: per name, the last element
/// declaring it (one pass, not a comparison of every pair: a flat model's class can hold
/// 10^5 elements).
fn names_a_later_declaration(needs: &[Needs]) -> bool {
    let mut last = std::collections::BTreeMap::new();
    for (j, n) in needs.iter().enumerate() {
        for name in &n.declares {
            last.insert(name.as_str(), j);
        }
    }
    let later = |i: usize, name: &String| last.get(name.as_str()).is_some_and(|&j| j > i);
    (needs.iter().enumerate()).any(|(i, n)| n.names.iter().any(|name| later(i, name)))
}

fn is_constant(v: Option<Variability>) -> bool {
    matches!(v, Some(Variability::Parameter | Variability::Constant))
}

fn subscripts_names(subscripts: &[Subscript], out: &mut BTreeSet<String>) {
    for s in subscripts {
        if let Subscript::Expr(e) = s {
            expr_names(e, out);
        }
    }
}

fn modification_names(m: &Modification, out: &mut BTreeSet<String>) {
    if let Some(a) = &m.arguments {
        arguments_names(a, out);
    }
    if let Some(ModificationValue::Expr(e)) = m.binding.as_ref().map(|b| &b.value) {
        expr_names(e, out);
    }
}

/// The names in the arguments, those of a redeclared component's modifiers too
/// (`redeclare ThermalPortSMPM thermalPort(final useDamperCage = useDamperCage)`).
fn arguments_names(a: &ClassModification, out: &mut BTreeSet<String>) {
    for argument in &a.arguments {
        match argument {
            Argument::Modify(m) => {
                if let Some(m) = &m.modification {
                    modification_names(m, out);
                }
            }
            Argument::Redeclare(r) => {
                if let RedeclaredElement::Component(clause) = &r.element {
                    subscripts_names(&clause.subscripts, out);
                    for decl in &clause.components {
                        subscripts_names(&decl.subscripts, out);
                        decl.modification
                            .iter()
                            .for_each(|m| modification_names(m, out));
                    }
                }
            }
            Argument::Break(_) => {}
        }
    }
}

fn ref_names(r: &ComponentRef, out: &mut BTreeSet<String>) {
    if let Some(first) = r.parts.first().filter(|_| !r.global) {
        out.insert(first.ident.name.to_string());
    }
    for part in &r.parts {
        subscripts_names(&part.subscripts, out);
    }
}

fn args_names(args: &FunctionArgs, out: &mut BTreeSet<String>) {
    let named = args.named.iter().map(|n| &n.value);
    for arg in args.positional.iter().chain(named) {
        if let FunctionArg::Expr(e) = arg {
            expr_names(e, out);
        }
    }
    for index in args.comprehension.iter().flatten() {
        if let Some(r) = &index.range {
            expr_names(r, out);
        }
    }
}

/// The first identifiers of the component references in `e` (function names left out).
fn expr_names(e: &Expr, out: &mut BTreeSet<String>) {
    match &e.kind {
        ExprKind::Ref(r) => ref_names(r, out),
        ExprKind::Call { function, args } => {
            if let CallTarget::Ref(f) = function {
                for part in &f.parts {
                    subscripts_names(&part.subscripts, out);
                }
            }
            args_names(args, out);
        }
        ExprKind::Unary { operand, .. } => expr_names(operand, out),
        ExprKind::Binary { lhs, rhs, .. } => {
            expr_names(lhs, out);
            expr_names(rhs, out);
        }
        ExprKind::Range { start, step, stop } => {
            expr_names(start, out);
            if let Some(s) = step {
                expr_names(s, out);
            }
            expr_names(stop, out);
        }
        ExprKind::If {
            branches,
            otherwise,
        } => {
            for (c, v) in branches {
                expr_names(c, out);
                expr_names(v, out);
            }
            expr_names(otherwise, out);
        }
        ExprKind::Tuple(items) => items.iter().flatten().for_each(|x| expr_names(x, out)),
        ExprKind::Index { base, subscripts } => {
            expr_names(base, out);
            subscripts_names(subscripts, out);
        }
        ExprKind::Array(items) => items.iter().for_each(|x| expr_names(x, out)),
        ExprKind::ArrayComprehension { body, indices } => {
            expr_names(body, out);
            for index in indices.iter().filter_map(|i| i.range.as_ref()) {
                expr_names(index, out);
            }
        }
        ExprKind::Matrix(rows) => rows.iter().flatten().for_each(|x| expr_names(x, out)),
        ExprKind::Integer(_)
        | ExprKind::Real(_)
        | ExprKind::String(_)
        | ExprKind::Bool(_)
        | ExprKind::End => {}
    }
}
