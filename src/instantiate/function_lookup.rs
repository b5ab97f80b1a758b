//! Function names that go through components (spec 5.3.2): in `a.f(x)`, `a[2].f(x)` and
//! `a.b.P.f(x)` the leading identifiers are components of the instance (scalars, or array
//! elements picked by literal subscripts; a whole array is E0407), and the rest is
//! looked up among the classes of the last component's class: its redeclared classes
//! first, then its own and inherited member classes, which must be public (spec 4.1).
//! The result must be a function.
//!
//! Reads the instance tree and the library through `Lookup`; changes nothing (callers
//! record the errors).

use crate::library::ClassId;
use crate::syntax::ast::{ClassKind, ComponentRef, RefPart};

use super::Instantiator;
use super::error::InstErrorKind;
use super::tree::{InstanceId, InstanceKind};

impl<'a> Instantiator<'a> {
    /// The function `r` names through components of `instance`; `None` when its first
    /// identifier is not a component there (the name is then a class name).
    pub(crate) fn function_through_component(
        &self,
        instance: Option<InstanceId>,
        r: &ComponentRef,
    ) -> Option<Result<ClassId, InstErrorKind>> {
        if r.global || r.parts.len() < 2 {
            return None;
        }
        let mut at = match self.step(instance?, &r.parts[0])? {
            Some(id) => id,
            None => return Some(Err(array_component(&r.parts[0].ident.name))),
        };
        let name = dotted(r);
        let not_a_function = || Some(Err(InstErrorKind::NotAFunction { name: name.clone() }));
        let mut rest = &r.parts[1..];
        while let Some((part, tail)) = rest.split_first() {
            match self.step(at, part) {
                None => break,
                Some(Some(id)) => at = id,
                Some(None) => return Some(Err(array_component(&part.ident.name))),
            }
            rest = tail;
        }
        let Some((head, tail)) = rest.split_first() else {
            return not_a_function();
        };
        let InstanceKind::Composite { class, .. } = self.instance(at).kind else {
            return not_a_function();
        };
        let replaced = self
            .instance(at)
            .class_overrides
            .iter()
            .find(|o| o.name == head.ident.name)
            .map(|o| o.class);
        let mut found = match replaced.or_else(|| self.lookup.member(class, &head.ident.name)) {
            Some(c) => c,
            None => return Some(Err(self.unknown(&name))),
        };
        if replaced.is_none()
            && let Some(e) = self.protected(found, class, &head.ident.name)
        {
            return Some(Err(e));
        }
        for part in tail {
            let owner = found;
            found = match self.lookup.member(owner, &part.ident.name) {
                Some(c) => c,
                None => return Some(Err(self.unknown(&name))),
            };
            if let Some(e) = self.protected(found, owner, &part.ident.name) {
                return Some(Err(e));
            }
        }
        let is_function = self
            .library
            .def(found)
            .is_some_and(|d| matches!(d.kind, ClassKind::Function { .. }));
        if is_function {
            Some(Ok(found))
        } else {
            not_a_function()
        }
    }

    /// The component `part` names among the children of `at`: `None` if it is not one,
    /// `Some(None)` if it is an array not subscripted down to one element (literal
    /// subscripts only).
    fn step(&self, at: InstanceId, part: &RefPart) -> Option<Option<InstanceId>> {
        let children = self.children_named(at, &part.ident.name);
        if children.ids.is_empty() {
            return None;
        }
        if part.subscripts.is_empty() {
            return Some(match children.ids.as_slice() {
                [one] if children.dims.is_empty() => Some(*one),
                _ => None,
            });
        }
        let one = ComponentRef {
            global: false,
            parts: vec![part.clone()],
            span: part.ident.span,
        };
        Some(self.find_scalar(at, &one))
    }

    /// The error for class `found`, a member `name` of `owner`, if it is protected.
    fn protected(&self, found: ClassId, owner: ClassId, name: &str) -> Option<InstErrorKind> {
        self.lookup
            .is_protected(found)
            .then(|| InstErrorKind::ProtectedAccess {
                name: name.to_string(),
                class: self.library.full_name(owner),
            })
    }

    fn unknown(&self, name: &str) -> InstErrorKind {
        InstErrorKind::UnknownName {
            name: name.to_string(),
            suggestions: Vec::new(),
        }
    }
}

/// A function called through an array component: the component must be one element.
fn array_component(name: &str) -> InstErrorKind {
    InstErrorKind::ShapeMismatch {
        what: format!("`{name}`, the component a function is called through"),
        left: "one element".into(),
        right: "an array (give literal subscripts)".into(),
    }
}

fn dotted(r: &ComponentRef) -> String {
    r.parts
        .iter()
        .map(|p| p.ident.name.as_str())
        .collect::<Vec<_>>()
        .join(".")
}
