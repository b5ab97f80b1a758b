//! `inner`/`outer` components (spec 5.4): an `outer` declaration creates no instance; its
//! name refers to the `inner` component of the same name in the nearest enclosing instance.
//! Name lookup (`resolve`) asks here when a name is not a child of the instance. `inner`
//! components are instantiated before the other elements of their class, so an `inner`
//! must exist, with every public element of the `outer`'s class, when its `outer` is
//! declared; among themselves, an `inner` whose class holds (at any depth) an `outer` of
//! another `inner` of the same class comes after it, so `inner A a; inner Env env;` works
//! when `A` has `outer Env env` somewhere inside (declaration order otherwise, and for
//! cycles). Modifiers on an `outer` are errors. An `outer` without `inner` whose class can
//! be instantiated gets one of its class at the top of the model, with a warning (E0473,
//! spec 5.4); an `inner` of an enumeration or a type fits an `outer` of that type.
//!
//! Reads the instance tree; records the `inner` and `outer` declarations and errors.

use std::collections::BTreeSet;

use crate::library::ClassId;
use crate::syntax::ast::{ClassBody, ComponentClause, Element, ElementKind, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::lookup::{TypeRef, elements};
use super::modifier::Modifier;
use super::tree::{InstanceId, InstanceKind};

/// An `outer` declaration: where it stands and what it expects.
#[derive(Clone, Debug)]
pub(crate) struct Outer<'a> {
    pub parent: InstanceId,
    pub name: String,
    pub class: ClassId,
    pub clause: &'a ComponentClause,
    pub span: Span,
}

impl<'a> Instantiator<'a> {
    /// Records the `outer` components of a clause written in `class` for instance `parent`.
    pub(crate) fn declare_outer(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &'a ComponentClause,
        modifier: &mut Modifier<'a>,
    ) {
        for decl in &clause.components {
            let name = decl.name.name.to_string();
            let outer_modifier = modifier.take(&name).is_some_and(|m| m.changes_something());
            if decl.modification.is_some() || outer_modifier {
                let kind = InstErrorKind::OuterModified { name: name.clone() };
                self.error(kind, decl.span);
            }
            self.record_outer(parent, class, clause, decl.span, name);
        }
    }

    /// An `inner outer` clause (spec 5.4): two declarations of each name. The `inner` one is
    /// a component of `parent`, with the clause's modifiers, for the `outer`s below it; the
    /// `outer` one, which the names written in `parent` reach first, refers to the `inner`
    /// of an enclosing instance. At the top of the model there is no enclosing instance: the
    /// clause is an `inner` only, with a warning (E0428).
    pub(crate) fn declare_inner_outer(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        element: &'a Element,
        clause: &'a ComponentClause,
        modifier: &mut Modifier<'a>,
    ) {
        let at_top = self.instance(parent).parent.is_none();
        for decl in &clause.components {
            let name = decl.name.name.to_string();
            if at_top {
                let kind = InstErrorKind::InnerOuterAtTop { name: name.clone() };
                self.warnings.push(super::InstError::new(kind, decl.span));
            } else {
                // Recorded before the `inner` exists, so that a missing enclosing `inner`
                // is added at the top (E0473), not taken to be this one.
                self.record_outer(parent, class, clause, decl.span, name.clone());
            }
            self.tree.inners.insert((parent, name));
        }
        self.component_clause(parent, class, element, clause, modifier);
    }

    /// Records `outer` component `name` of `parent` once an `inner` fits it; else it is
    /// broken (the error already recorded).
    fn record_outer(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &'a ComponentClause,
        span: Span,
        name: String,
    ) {
        let key = (parent, name.clone());
        let outer = Outer {
            parent,
            name,
            class,
            clause,
            span,
        };
        if self.check_outer(&outer) {
            self.tree.outers.insert(key, outer);
        } else {
            self.tree.broken.push(key);
        }
    }

    /// The instances an `outer` name of instance `id` refers to: the `inner` component of
    /// that name in the nearest enclosing instance.
    pub(crate) fn resolve_outer(&self, id: InstanceId, name: &str) -> Option<&Vec<InstanceId>> {
        if !self.tree.outers.contains_key(&(id, name.to_string())) {
            return None;
        }
        let a = self.enclosing_inner(id, name)?;
        self.instance(a).by_name.get(name)
    }

    /// The nearest instance enclosing `id` that declares an `inner` component `name`.
    fn enclosing_inner(&self, id: InstanceId, name: &str) -> Option<InstanceId> {
        let mut at = self.instance(id).parent;
        while let Some(a) = at {
            if self.tree.inners.contains(&(a, name.to_string())) {
                return Some(a);
            }
            at = self.instance(a).parent;
        }
        None
    }

    /// Whether an `outer` has an `inner` whose class offers the `outer` class's public
    /// elements; if not, the error is recorded.
    fn check_outer(&mut self, outer: &Outer<'a>) -> bool {
        let Some(inner) = self
            .enclosing_inner(outer.parent, &outer.name)
            .and_then(|a| self.instance(a).by_name.get(&outer.name))
            .and_then(|ids| ids.first().copied())
        else {
            if self.default_inner(outer) {
                return true;
            }
            let kind = InstErrorKind::MissingInner {
                name: outer.name.clone(),
            };
            self.error(kind, outer.span);
            return false;
        };
        let expected =
            self.class_in_scope(Some(outer.parent), outer.class, &outer.clause.type_name);
        let found = self.instance(inner).kind.clone();
        let missing = match (expected, found) {
            (Some(TypeRef::Class(want)), InstanceKind::Composite { class: have, .. }) => self
                .missing_element(have, want)
                .map(|m| (self.library.full_name(have), m)),
            (Some(TypeRef::Builtin(_)), InstanceKind::Scalar(_)) | (None, _) => None,
            // An enumeration or a type of a predefined one (`outer parameter Mode mode`).
            (Some(TypeRef::Class(want)), InstanceKind::Scalar(_)) if self.is_type(want) => None,
            _ => Some((
                self.instance(inner).path.clone(),
                "(a scalar against a class)".into(),
            )),
        };
        let Some((inner, missing)) = missing else {
            return true;
        };
        let kind = InstErrorKind::InnerMismatch {
            name: outer.name.clone(),
            inner,
            outer: outer.clause.type_name.dotted(),
            missing,
        };
        self.error(kind, outer.span);
        false
    }
}

impl<'a> Instantiator<'a> {
    /// For an `outer` without `inner` whose class can be instantiated (not partial, spec
    /// 5.4): an `inner` component of the outer's declaration added at the top of the model,
    /// with a warning (E0473). `false` when there is none to add (the error is the caller's).
    fn default_inner(&mut self, outer: &Outer<'a>) -> bool {
        let root = self.top_instance(outer.parent);
        let decl = (outer.clause.components.iter()).find(|d| d.name.name == outer.name);
        let Some(decl) = decl else { return false };
        let taken = self.instance(root).by_name.contains_key(&outer.name);
        let instantiable =
            match self.class_in_scope(Some(outer.parent), outer.class, &outer.clause.type_name) {
                Some(TypeRef::Builtin(_)) => true,
                Some(TypeRef::Class(c)) => self.library.def(c).is_some_and(|d| !d.partial),
                None => false,
            };
        if taken || !instantiable {
            return false;
        }
        self.tree.inners.insert((root, outer.name.clone()));
        self.component(root, outer.class, outer.clause, decl, Modifier::default());
        if !self.instance(root).by_name.contains_key(&outer.name) {
            return false;
        }
        let kind = InstErrorKind::DefaultInner {
            name: outer.name.clone(),
            class: outer.clause.type_name.dotted(),
        };
        self.warnings.push(super::InstError::new(kind, outer.span));
        true
    }

    /// The top of the instance tree `id` is in.
    fn top_instance(&self, mut id: InstanceId) -> InstanceId {
        while let Some(parent) = self.instance(id).parent {
            id = parent;
        }
        id
    }

    /// Whether `class` is a `type` (an enumeration, or a predefined type's short class).
    fn is_type(&self, class: ClassId) -> bool {
        self.library
            .def(class)
            .is_some_and(|d| d.kind == crate::syntax::ast::ClassKind::Type)
    }
}

/// How deep `outer_names` follows component classes.
const MAX_OUTER_DEPTH: usize = 32;

impl<'a> Instantiator<'a> {
    /// The `inner` elements of `class` in the order to instantiate them: each after the
    /// `inner`s of the same class that its class refers to by `outer`.
    pub(crate) fn order_inners(
        &self,
        class: ClassId,
        mut left: Vec<(&'a Element, bool)>,
    ) -> Vec<(&'a Element, bool)> {
        let mut needs: Vec<BTreeSet<String>> = left
            .iter()
            .map(|(e, _)| self.element_outers(class, e, 0))
            .collect();
        let mut ordered = Vec::with_capacity(left.len());
        while !left.is_empty() {
            let names: Vec<Vec<&str>> = left.iter().map(|(e, _)| declared_names(e)).collect();
            let ready = (0..left.len()).find(|&i| {
                (0..left.len()).all(|j| j == i || names[j].iter().all(|n| !needs[i].contains(*n)))
            });
            let pick = ready.unwrap_or(0);
            ordered.push(left.remove(pick));
            needs.remove(pick);
        }
        ordered
    }

    /// The `outer` names a component element of `class` holds inside its type.
    fn element_outers(&self, class: ClassId, element: &Element, depth: usize) -> BTreeSet<String> {
        let ElementKind::Component { clause, .. } = &element.kind else {
            return BTreeSet::new();
        };
        match self.lookup.class(Some(class), &clause.type_name) {
            Some(TypeRef::Class(c)) => self.class_outers(c, depth + 1),
            _ => BTreeSet::new(),
        }
    }

    /// The names declared `outer` in `class`, its bases and its components' classes.
    fn class_outers(&self, class: ClassId, depth: usize) -> BTreeSet<String> {
        if let Some(known) = self.tree.outer_names.borrow().get(&class) {
            return known.clone();
        }
        if depth > MAX_OUTER_DEPTH {
            return BTreeSet::new();
        }
        // A class met again while its names are gathered (a cycle) adds nothing.
        self.tree
            .outer_names
            .borrow_mut()
            .insert(class, BTreeSet::new());
        let mut out = BTreeSet::new();
        if let Some(def) = self.library.def(class) {
            if matches!(def.body, ClassBody::Long { .. }) {
                for (element, _) in elements(def) {
                    match &element.kind {
                        ElementKind::Component { prefixes, .. } if prefixes.outer => {
                            out.extend(declared_names(element).into_iter().map(String::from));
                        }
                        ElementKind::Component { .. } => {
                            out.extend(self.element_outers(class, element, depth))
                        }
                        _ => {}
                    }
                }
            }
            for base in self.lookup.bases(class, def) {
                out.extend(self.class_outers(base, depth + 1));
            }
        }
        self.tree
            .outer_names
            .borrow_mut()
            .insert(class, out.clone());
        out
    }
}

/// The component names an element declares.
fn declared_names(element: &Element) -> Vec<&str> {
    match &element.kind {
        ElementKind::Component { clause, .. } => clause
            .components
            .iter()
            .map(|d| d.name.name.as_str())
            .collect(),
        _ => Vec::new(),
    }
}
