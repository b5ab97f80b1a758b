//! `inner`/`outer` components (spec 5.4): an `outer` declaration creates no instance; its
//! name refers to the `inner` component of the same name in the nearest enclosing instance.
//! Name lookup (`resolve`) asks here when a name is not a child of the instance. `inner`
//! components are instantiated before the other elements of their class, so an `inner`
//! must exist, with every public element of the `outer`'s class, when its `outer` is
//! declared. Modifiers on an `outer` are errors.
//!
//! Reads the instance tree; records the `inner` and `outer` declarations and errors.

use crate::library::ClassId;
use crate::syntax::ast::{ComponentClause, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::lookup::TypeRef;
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
            let name = decl.name.name.clone();
            let outer_modifier = modifier.take(&name).is_some_and(|m| m.changes_something());
            if decl.modification.is_some() || outer_modifier {
                let kind = InstErrorKind::OuterModified { name: name.clone() };
                self.error(kind, decl.span);
            }
            let key = (parent, name.clone());
            let outer = Outer {
                parent,
                name,
                class,
                clause,
                span: decl.span,
            };
            if self.check_outer(&outer) {
                self.outers.insert(key, outer);
            } else {
                self.broken.push(key);
            }
        }
    }

    /// The instances an `outer` name of instance `id` refers to: the `inner` component of
    /// that name in the nearest enclosing instance.
    pub(crate) fn resolve_outer(&self, id: InstanceId, name: &str) -> Option<&Vec<InstanceId>> {
        if !self.outers.contains_key(&(id, name.to_string())) {
            return None;
        }
        let a = self.enclosing_inner(id, name)?;
        self.instance(a).by_name.get(name)
    }

    /// The nearest instance enclosing `id` that declares an `inner` component `name`.
    fn enclosing_inner(&self, id: InstanceId, name: &str) -> Option<InstanceId> {
        let mut at = self.instance(id).parent;
        while let Some(a) = at {
            if self.inners.contains(&(a, name.to_string())) {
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
