//! The package a component's class was found in, and the names it gives (spec 5.3, 7.1):
//! the fluid-library pattern `replaceable package Medium = PartialMedium` with
//! `Medium.BaseProperties medium` and `redeclare package Medium = Water`. `BaseProperties`
//! is then a member of `Water`, inherited from `PartialMedium` (or a class extends of it in
//! a package between them); an inherited element is part of the class that inherits it, so
//! the names its text takes from its package mean `Water`'s members: `ThermodynamicState`
//! is the record `Water` redeclares (`redeclare record extends ThermodynamicState`), `T_min`
//! the constant that `Water`'s extends modifier sets.
//!
//! The package is recorded on the component's instance (`Instance::package`) when it is
//! declared; a name written in a class whose enclosing class is that package or one of its
//! bases, that the class does not hold itself and that the enclosing class holds, is looked
//! up as a member of the package first (classes: `types::class_in_scope`; constants:
//! `constants`). A function has no instance: the package a call reached it through
//! (`Water.f`, `f` inherited from `PartialMedium`) is its context while it is translated
//! (`Instantiator::call_package`), so its constants are `Water`'s (spec 5.3).
//! Reads the instance tree and the library; changes only `call_package`.

use crate::library::ClassId;
use crate::syntax::ast::Name;

use super::Instantiator;
use super::lookup::TypeRef;
use super::tree::InstanceId;

/// How deep a chain of bases is searched for a package's base.
const MAX_BASE_DEPTH: usize = 32;

impl<'a> Instantiator<'a> {
    /// The package the type of a declaration in `parent`, written in `class`, is found in:
    /// `P` for `P.C c` (a redeclared `P` included), the package of `parent` for a simple
    /// name written in a class of that package.
    pub(crate) fn type_package(
        &self,
        parent: InstanceId,
        class: ClassId,
        type_name: &Name,
    ) -> Option<ClassId> {
        let (_, prefix) = type_name.parts.split_last()?;
        if prefix.is_empty() {
            return self.context_package(Some(parent), class);
        }
        let package = Name {
            global: type_name.global,
            parts: prefix.to_vec(),
            span: type_name.span,
        };
        match self.class_in_scope(Some(parent), class, &package)? {
            TypeRef::Class(p) => Some(p),
            TypeRef::Builtin(_) => None,
        }
    }

    /// The package whose members the names written in `class` for `instance` mean: the
    /// instance's package, when `class` is declared in it or in one of its bases.
    pub(crate) fn context_package(
        &self,
        instance: Option<InstanceId>,
        class: ClassId,
    ) -> Option<ClassId> {
        let package = match instance {
            Some(i) => self.instance(i).package?,
            None => self.call_package.get()?,
        };
        let enclosing = self.library.class(class).parent?;
        (enclosing == package || self.inherits(package, enclosing, 0)).then_some(package)
    }

    /// The class `ident`, written in `class` for `instance`, denotes through the package:
    /// the package's member, when `class` holds no class of that name and its enclosing
    /// class does (a replaceable class the package may redeclare).
    pub(crate) fn context_class(
        &self,
        instance: Option<InstanceId>,
        class: ClassId,
        ident: &str,
    ) -> Option<ClassId> {
        let (package, enclosing) = self.derived_context(instance, class)?;
        if self.lookup.member(class, ident).is_some()
            || self.lookup.member(enclosing, ident).is_none()
        {
            return None;
        }
        self.lookup.member(package, ident)
    }

    /// The package whose constant `name`, written in `class` for `instance`, is meant: the
    /// instance's package, when `class` declares no element of that name and its enclosing
    /// class declares or inherits it.
    pub(crate) fn context_constant_owner(
        &self,
        instance: Option<InstanceId>,
        class: ClassId,
        name: &str,
    ) -> Option<ClassId> {
        let (package, enclosing) = self.derived_context(instance, class)?;
        if self.declared_element(class, name, 0).is_some()
            || self.declared_element(enclosing, name, 0).is_none()
        {
            return None;
        }
        Some(package)
    }

    /// The context package and the enclosing class of `class` when the package is not that
    /// class itself but extends it: only then does a name mean something else than the
    /// normal lookup finds (which also checks that no protected class is reached, E0422).
    fn derived_context(
        &self,
        instance: Option<InstanceId>,
        class: ClassId,
    ) -> Option<(ClassId, ClassId)> {
        let package = self.context_package(instance, class)?;
        let enclosing = self.library.class(class).parent?;
        (package != enclosing).then_some((package, enclosing))
    }

    /// Enters the call of function `f` written as `r` in `scope`: the package it was
    /// reached through becomes the call's package when `f` is a member it inherits
    /// (`P.f` with `P` a package extending the one declaring `f`, or a simple name whose
    /// context package does); the package before, to restore when the call is made.
    pub(crate) fn enter_call_package(
        &self,
        scope: super::modifier::Scope,
        r: &crate::syntax::ast::ComponentRef,
        f: ClassId,
    ) -> Option<ClassId> {
        let before = self.call_package.get();
        let through = match r.parts.len() {
            0 | 1 => self.context_package(scope.instance, scope.class),
            n => match self.class_in_scope(scope.instance, scope.class, &r.as_name(n - 1)) {
                Some(TypeRef::Class(p)) => Some(p),
                _ => None,
            },
        };
        let enclosing = self.library.class(f).parent;
        if let (Some(p), Some(e)) = (through, enclosing)
            && p != e
            && self.inherits(p, e, 0)
        {
            self.call_package.set(Some(p));
        }
        before
    }

    /// Whether `class` extends `base`, directly or through its bases.
    fn inherits(&self, class: ClassId, base: ClassId, depth: usize) -> bool {
        let Some(def) = self.library.def(class) else {
            return false;
        };
        depth < MAX_BASE_DEPTH
            && self
                .lookup
                .bases(class, def)
                .into_iter()
                .any(|b| b == base || self.inherits(b, base, depth + 1))
    }
}
