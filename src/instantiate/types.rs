//! Types of components: a class name resolved (with the classes redeclared for the
//! instance first), a predefined type behind short type definitions and enumerations, and
//! the attribute modifiers those short definitions carry.
//!
//! Reads the library through `Lookup` and the instance tree's class overrides; records
//! class redeclarations on instances.

use crate::flat::ScalarType;
use crate::library::ClassId;
use crate::syntax::ast::{ClassBody, ClassKind, ComponentClause, EnumLiterals, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::lookup::TypeRef;
use super::modifier::{Modifier, Scope};
use super::tree::{InstanceId, InstanceKind, MAX_DEPTH};

impl<'a> Instantiator<'a> {
    /// A class name written in `class` for instance `instance`: a redeclared class of the
    /// instance first, then the ordinary lookup.
    pub(crate) fn class_in_scope(
        &self,
        instance: Option<InstanceId>,
        class: ClassId,
        name: &crate::syntax::ast::Name,
    ) -> Option<TypeRef> {
        let first = name.parts.first()?.name.as_str();
        let replaced = instance.and_then(|i| {
            self.instance(i)
                .class_overrides
                .iter()
                .find(|o| o.name == first)
                .map(|o| o.class)
        });
        let replaced = replaced.or_else(|| self.context_class(instance, class, first));
        let Some(mut at) = replaced.filter(|_| !name.global) else {
            return self.lookup.class(Some(class), name);
        };
        for part in &name.parts[1..] {
            at = self.lookup.member(at, &part.name)?;
        }
        Some(TypeRef::Class(at))
    }

    /// The modification a redeclared class `M = N(k = 2)` gives components of type `M`
    /// declared in instance `instance`.
    pub(crate) fn override_modifier(
        &self,
        instance: InstanceId,
        type_name: &crate::syntax::ast::Name,
    ) -> Option<Modifier<'a>> {
        let [only] = type_name.parts.as_slice() else {
            return None;
        };
        self.instance(instance)
            .class_overrides
            .iter()
            .find(|o| o.name == only.name && !type_name.global)
            .map(|o| o.modifier.clone())
            .filter(|m| m.changes_something())
    }

    pub(crate) fn type_of(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &ComponentClause,
    ) -> Option<InstanceKind> {
        match self.class_in_scope(Some(parent), class, &clause.type_name) {
            Some(TypeRef::Builtin(ty)) => Some(InstanceKind::Scalar(ty)),
            Some(TypeRef::Class(c)) if self.is_function_or_package(c) => {
                let name = clause.type_name.dotted();
                self.error(InstErrorKind::NotAType { name }, clause.type_name.span);
                None
            }
            Some(TypeRef::Class(c))
                if self.predefined_with_components(c, clause.type_name.span) =>
            {
                None
            }
            Some(TypeRef::Class(c)) => Some(self.kind_of_class(c, clause)),
            None => {
                self.unknown_name(
                    &clause.type_name.dotted(),
                    Some(class),
                    clause.type_name.span,
                );
                None
            }
        }
    }

    /// A class extending a predefined type that also declares components (reported): it
    /// is a value of that type and has no room for them (spec 4.9).
    fn predefined_with_components(&mut self, class: ClassId, span: Span) -> bool {
        let Some((ty, _)) = self.lookup.predefined_base(class) else {
            return false;
        };
        let Some(def) = self.library.def(class) else {
            return false;
        };
        let has_components = super::lookup::elements(def)
            .iter()
            .any(|(e, _)| matches!(e.kind, crate::syntax::ast::ElementKind::Component { .. }));
        if has_components {
            let kind = InstErrorKind::PredefinedWithComponents {
                class: self.library.full_name(class),
                base: format!("{ty:?}"),
            };
            self.error(kind, span);
        }
        has_components
    }

    /// The causality a chain of short class definitions gives the type of `clause`
    /// (`connector RealInput = input Real;`), the outermost first.
    pub(crate) fn short_class_causality(
        &self,
        parent: InstanceId,
        class: ClassId,
        clause: &ComponentClause,
    ) -> Option<crate::syntax::ast::Causality> {
        let Some(TypeRef::Class(mut at)) =
            self.class_in_scope(Some(parent), class, &clause.type_name)
        else {
            return None;
        };
        for _ in 0..MAX_DEPTH {
            let ClassBody::Short {
                causality, base, ..
            } = &self.library.def(at)?.body
            else {
                return None;
            };
            if causality.is_some() {
                return *causality;
            }
            match self.lookup.class(self.library.class(at).parent, base)? {
                TypeRef::Class(next) => at = next,
                TypeRef::Builtin(_) => return None,
            }
        }
        None
    }

    /// Functions and packages cannot be the type of a component (spec 4.6).
    fn is_function_or_package(&self, class: ClassId) -> bool {
        self.library.def(class).is_some_and(|d| {
            matches!(
                d.kind,
                ClassKind::Function { .. } | ClassKind::Package | ClassKind::Operator
            )
        })
    }

    /// A class used as a type: a predefined type behind short type definitions, or a
    /// composite.
    fn kind_of_class(&self, class: ClassId, clause: &ComponentClause) -> InstanceKind {
        // An external object (a table of the MSL) is the Integer handle of the object.
        if (self.library.def(class)).is_some_and(crate::eval::tables::object::is_external_object) {
            return InstanceKind::Scalar(ScalarType::Integer);
        }
        let mut at = class;
        for _ in 0..MAX_DEPTH {
            let Some(def) = self.library.def(at) else {
                break;
            };
            if let ClassBody::Enumeration {
                literals: EnumLiterals::List(list),
                ..
            } = &def.body
            {
                let name = self.library.full_name(at);
                let literals = list.iter().map(|l| l.name.name.to_string()).collect();
                return InstanceKind::Scalar(ScalarType::Enumeration { name, literals });
            }
            if let Some((ty, _)) = self.lookup.predefined_base(at) {
                return InstanceKind::Scalar(ty);
            }
            let ClassBody::Short { base, .. } = &def.body else {
                break;
            };
            match self.lookup.class(self.library.class(at).parent, base) {
                Some(TypeRef::Builtin(ty)) => return InstanceKind::Scalar(ty),
                Some(TypeRef::Class(next)) => at = next,
                None => break,
            }
        }
        let connector = self.library.def(class).is_some_and(|d| {
            matches!(
                d.kind,
                ClassKind::Connector | ClassKind::ExpandableConnector
            )
        }) || clause.prefix.connection.is_some();
        InstanceKind::Composite { class, connector }
    }

    /// The modifiers of the short type definitions between a component's type and the
    /// predefined type (`type Pressure = Real(unit = "Pa")`), the nearest outermost.
    pub(crate) fn type_modifier(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &'a ComponentClause,
        span: Span,
    ) -> Modifier<'a> {
        let mut merged = Modifier::default();
        let mut at = match self.class_in_scope(Some(parent), class, &clause.type_name) {
            Some(TypeRef::Class(c)) => c,
            _ => return merged,
        };
        for _ in 0..MAX_DEPTH {
            let Some(def) = self.library.def(at) else {
                break;
            };
            if let Some((_, extends)) = self.lookup.predefined_base(at) {
                let scope = Scope {
                    instance: None,
                    class: at,
                };
                if let Some(m) = &extends.modification {
                    merged = merged.merged_over(Modifier::from_arguments(m, scope));
                }
                break;
            }
            let ClassBody::Short {
                base,
                modification,
                subscripts,
                ..
            } = &def.body
            else {
                break;
            };
            if !subscripts.is_empty() {
                self.unsupported("array dimensions in a short type definition", span);
            }
            let parent = self.library.class(at).parent.unwrap_or(at);
            let scope = Scope {
                instance: None,
                class: parent,
            };
            if let Some(m) = modification {
                merged = merged.merged_over(Modifier::from_arguments(m, scope));
            }
            match self.lookup.class(self.library.class(at).parent, base) {
                Some(TypeRef::Class(next)) => at = next,
                _ => break,
            }
        }
        merged
    }
}
