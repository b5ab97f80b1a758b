//! Redeclarations (spec 7.3): `redeclare model M = N(...)` and `redeclare Type c(...)` in a
//! component's or an extends clause's modification, or as an element of a class that
//! extends the one declaring the replaceable element. Each is checked: the element must be
//! replaceable, must not have been redeclared `final` further in, and the new class must
//! have every public element of the constraining class (`constrainedby`, else the original
//! type). Class redeclarations are recorded on the instance as class overrides, which
//! type names resolve through (`types::class_in_scope`).
//!
//! Reads the library's class definitions and the modifiers; changes the instance's class
//! overrides and the modifier; records errors.

use crate::library::ClassId;
use crate::syntax::ast::{ClassDef, Constraint, Element, ElementKind, Name, Span};

use super::Instantiator;
use super::class_extends::is_class_extension;
use super::error::InstErrorKind;
use super::lookup::{TypeRef, elements};
use super::modifier::{ClassTarget, Modifier, Redeclared, RedeclaredClass, Scope};
use super::tree::{ClassOverride, InstanceId};

impl<'a> Instantiator<'a> {
    /// The `redeclare` elements of `def` (written in `class`) joined to the modifier as the
    /// innermost redeclarations, before the class's `extends` are instantiated.
    pub(crate) fn element_redeclarations(
        &mut self,
        id: InstanceId,
        class: ClassId,
        def: &'a ClassDef,
        modifier: &mut Modifier<'a>,
    ) {
        let scope = Scope {
            instance: Some(id),
            class,
        };
        for (element, _) in elements(def) {
            match &element.kind {
                ElementKind::Class {
                    prefixes, class: c, ..
                } if prefixes.redeclare || is_class_extension(c) => {
                    let Some(own) = self.lookup.member(class, &c.name.name) else {
                        continue;
                    };
                    modifier.redeclared_classes.push(RedeclaredClass {
                        name: c.name.name.to_string(),
                        target: ClassTarget::Class(own),
                        scope,
                        is_final: prefixes.is_final,
                        replaceable: prefixes.replaceable,
                        span: element.span,
                    });
                }
                ElementKind::Component {
                    prefixes, clause, ..
                } if prefixes.redeclare => {
                    for decl in &clause.components {
                        modifier.redeclared.push(Redeclared {
                            name: decl.name.name.to_string(),
                            clause,
                            scope,
                            is_final: prefixes.is_final,
                            replaceable: prefixes.replaceable,
                            span: element.span,
                        });
                    }
                }
                _ => {}
            }
        }
    }

    /// The redeclared classes of `modifier`, resolved where they were written, checked, and
    /// recorded on instance `id` (whose elements come from `class`), outermost first.
    pub(crate) fn apply_class_redeclarations(
        &mut self,
        id: InstanceId,
        class: ClassId,
        modifier: &mut Modifier<'a>,
    ) {
        for redeclared in std::mem::take(&mut modifier.redeclared_classes) {
            let already = self
                .instance(id)
                .class_overrides
                .iter()
                .position(|o| o.name == redeclared.name);
            if let Some(k) = already {
                let span = self.instance(id).class_overrides[k].span;
                self.check_redeclared_again(
                    &redeclared.name,
                    redeclared.is_final,
                    redeclared.replaceable,
                    span,
                );
                continue;
            }
            let Some(target) = self.redeclared_target(&redeclared) else {
                continue;
            };
            if !self.check_replaceable_class(class, &redeclared, target) {
                continue;
            }
            let modifier = match redeclared.target {
                ClassTarget::Named {
                    modification: Some(m),
                    ..
                } => Modifier::from_arguments(m, redeclared.scope),
                _ => Modifier::default(),
            };
            self.tree.instances[id.0 as usize]
                .class_overrides
                .push(ClassOverride {
                    name: redeclared.name,
                    class: target,
                    modifier,
                    span: redeclared.span,
                });
        }
    }

    fn redeclared_target(&mut self, redeclared: &RedeclaredClass<'a>) -> Option<ClassId> {
        let base = match redeclared.target {
            ClassTarget::Class(c) => return Some(c),
            ClassTarget::Named { base, .. } => base,
        };
        let scope = redeclared.scope;
        match self.class_in_scope(scope.instance, scope.class, base) {
            Some(TypeRef::Class(c)) => Some(c),
            Some(TypeRef::Builtin(_)) => {
                let what = "redeclaring a class as a predefined type (`Real`, `Integer`...)";
                self.unsupported(what, redeclared.span);
                None
            }
            None => {
                self.unknown_name(&base.dotted(), Some(scope.class), base.span);
                None
            }
        }
    }

    /// Whether class `name` of `class` may be replaced by `target`: it exists, is
    /// replaceable, and `target` has the public elements of its constraint.
    fn check_replaceable_class(
        &mut self,
        class: ClassId,
        redeclared: &RedeclaredClass<'a>,
        target: ClassId,
    ) -> bool {
        let name = redeclared.name.as_str();
        if self.is_own_extension(class, target) {
            // Its extended class is a base: only the base's declaration is checked.
            let Some(fault) = self.class_extension_fault(target) else {
                return true;
            };
            // At the class, as when the class extends is instantiated alone.
            let span = self.library.def(target).map_or(redeclared.span, |d| d.span);
            self.error(InstErrorKind::ClassExtension { fault }, span);
            return false;
        }
        let Some((declaring, element)) = self.declaring_element(class, name, true) else {
            let known = self.element_names(class);
            let suggestions = super::error::suggestions(name, known.iter().map(String::as_str));
            let kind = InstErrorKind::UnknownModifier {
                name: name.to_string(),
                class: self.library.full_name(class),
                suggestions,
            };
            self.error(kind, redeclared.span);
            return false;
        };
        let ElementKind::Class {
            prefixes,
            constraint,
            ..
        } = &element.kind
        else {
            return false;
        };
        if !prefixes.replaceable {
            self.not_replaceable(name, redeclared.span);
            return false;
        }
        let constraint = match constraint {
            Some(c) => self.constraint_class(declaring, c),
            None => self.lookup.member(declaring, name),
        };
        match constraint {
            Some(constraint) => self.check_compatible(name, target, constraint, redeclared.span),
            None => true,
        }
    }

    /// Checks a component redeclaration against the original declaration in `declaring`:
    /// replaceable, not redeclared `final` further in, and compatible with the constraint.
    pub(crate) fn check_replaceable_component(
        &mut self,
        declaring: ClassId,
        element: &'a Element,
        all: &[Redeclared<'a>],
        new_type: Option<ClassId>,
    ) {
        let ElementKind::Component {
            prefixes,
            clause,
            constraint,
        } = &element.kind
        else {
            return;
        };
        let Some(outer) = all.first() else { return };
        if let Some(inner) = all.get(1) {
            // The next redeclaration further in decides whether this one may replace it.
            self.check_redeclared_again(&inner.name, inner.is_final, inner.replaceable, outer.span);
            return;
        }
        if !prefixes.replaceable && !prefixes.redeclare {
            self.not_replaceable(&outer.name, outer.span);
            return;
        }
        let constraint = match constraint {
            Some(c) => self.constraint_class(declaring, c),
            None => match self.lookup.class(Some(declaring), &clause.type_name) {
                Some(TypeRef::Class(c)) => Some(c),
                _ => None,
            },
        };
        if let (Some(new), Some(constraint)) = (new_type, constraint) {
            self.check_compatible(&outer.name, new, constraint, outer.span);
        }
    }

    /// A redeclaration further out (at `outer`) of one written further in: allowed only if
    /// the inner one says `replaceable`, and never if it says `final`.
    fn check_redeclared_again(
        &mut self,
        name: &str,
        is_final: bool,
        replaceable: bool,
        outer: Span,
    ) {
        let name = name.to_string();
        if is_final {
            self.error(InstErrorKind::FinalRedeclared { name }, outer);
        } else if !replaceable {
            self.error(InstErrorKind::NotReplaceable { name }, outer);
        }
    }

    fn not_replaceable(&mut self, name: &str, span: Span) {
        let kind = InstErrorKind::NotReplaceable {
            name: name.to_string(),
        };
        self.error(kind, span);
    }

    fn constraint_class(&self, declaring: ClassId, c: &Constraint) -> Option<ClassId> {
        let base: &Name = &c.clause.base;
        match self.lookup.class(Some(declaring), base) {
            Some(TypeRef::Class(c)) => Some(c),
            _ => None,
        }
    }

    /// The first public element of `constraint` that `new` lacks is an error (`false`).
    fn check_compatible(
        &mut self,
        name: &str,
        new: ClassId,
        constraint: ClassId,
        span: Span,
    ) -> bool {
        if let Some(missing) = self.missing_element(new, constraint) {
            let kind = InstErrorKind::IncompatibleRedeclaration {
                name: name.to_string(),
                class: self.library.full_name(new),
                constraint: self.library.full_name(constraint),
                missing,
            };
            self.error(kind, span);
            return false;
        }
        true
    }

    /// The first public element of `wanted` that `class` lacks.
    pub(crate) fn missing_element(&self, class: ClassId, wanted: ClassId) -> Option<String> {
        let offered = self.public_names(class, 0);
        self.public_names(wanted, 0)
            .into_iter()
            .find(|n| !offered.contains(n))
    }

    /// The public components and classes of a class, inherited ones included.
    fn public_names(&self, class: ClassId, depth: usize) -> Vec<String> {
        let Some(def) = self.library.def(class) else {
            return Vec::new();
        };
        let mut names = Vec::new();
        for (element, protected) in elements(def) {
            match &element.kind {
                ElementKind::Component { clause, .. } if !protected => {
                    names.extend(clause.components.iter().map(|d| d.name.name.to_string()))
                }
                ElementKind::Class { class, .. } if !protected => {
                    names.push(class.name.name.to_string())
                }
                _ => {}
            }
        }
        if depth < super::tree::MAX_DEPTH {
            for base in self.lookup.bases(class, def) {
                if base != class {
                    names.extend(self.public_names(base, depth + 1));
                }
            }
        }
        names
    }

    /// The element declaring `name` (a class when `want_class`) in `class` or the classes it
    /// extends, with the class whose text it is.
    pub(crate) fn declaring_element(
        &self,
        class: ClassId,
        name: &str,
        want_class: bool,
    ) -> Option<(ClassId, &'a Element)> {
        self.find_declaring(class, name, want_class, 0)
    }

    fn find_declaring(
        &self,
        class: ClassId,
        name: &str,
        want_class: bool,
        depth: usize,
    ) -> Option<(ClassId, &'a Element)> {
        let def: &'a ClassDef = self.library.def(class)?;
        for (element, _) in elements(def) {
            let found = match &element.kind {
                ElementKind::Class {
                    class: c, prefixes, ..
                } => {
                    want_class
                        && !prefixes.redeclare
                        && !is_class_extension(c)
                        && c.name.name == name
                }
                ElementKind::Component {
                    clause, prefixes, ..
                } => {
                    !want_class
                        && !prefixes.redeclare
                        && clause.components.iter().any(|d| d.name.name == name)
                }
                _ => false,
            };
            if found {
                return Some((class, element));
            }
        }
        if depth >= super::tree::MAX_DEPTH {
            return None;
        }
        self.lookup
            .bases(class, def)
            .into_iter()
            .filter(|&b| b != class)
            .find_map(|b| self.find_declaring(b, name, want_class, depth + 1))
    }
}
