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
use super::lookup::TypeRef;
use super::modifier::{Modifier, Scope};
use super::tree::{InstanceId, InstanceKind, MAX_DEPTH};

impl<'a> Instantiator<'a> {
    /// The redeclared classes of `modifier`, resolved where they were written and recorded
    /// on instance `id`, so that names inside it find them.
    pub(crate) fn apply_class_redeclarations(
        &mut self,
        id: InstanceId,
        modifier: &mut Modifier<'a>,
    ) {
        for redeclared in std::mem::take(&mut modifier.redeclared_classes) {
            let scope = redeclared.scope;
            match self.class_in_scope(scope.instance, scope.class, redeclared.base) {
                Some(TypeRef::Class(c)) => {
                    let overrides = &mut self.instances[id.0 as usize].class_overrides;
                    if !overrides.iter().any(|(n, _)| *n == redeclared.name) {
                        overrides.push((redeclared.name, c));
                    }
                }
                _ => self.unknown_name(
                    &redeclared.base.dotted(),
                    Some(scope.class),
                    redeclared.base.span,
                ),
            }
        }
    }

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
                .find(|(n, _)| n == first)
                .map(|(_, c)| *c)
        });
        let Some(mut at) = replaced.filter(|_| !name.global) else {
            return self.lookup.class(Some(class), name);
        };
        for part in &name.parts[1..] {
            at = self.lookup.member(at, &part.name)?;
        }
        Some(TypeRef::Class(at))
    }

    pub(crate) fn type_of(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &ComponentClause,
    ) -> Option<InstanceKind> {
        match self.class_in_scope(Some(parent), class, &clause.type_name) {
            Some(TypeRef::Builtin(ty)) => Some(InstanceKind::Scalar(ty)),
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

    /// A class used as a type: a predefined type behind short type definitions, or a
    /// composite.
    fn kind_of_class(&self, class: ClassId, clause: &ComponentClause) -> InstanceKind {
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
                let literals = list.iter().map(|l| l.name.name.clone()).collect();
                return InstanceKind::Scalar(ScalarType::Enumeration { name, literals });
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
