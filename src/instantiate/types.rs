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
    /// predefined type (`type Pressure = Real(unit = "Pa")`), the nearest outermost, for
    /// the element `index` of the array the short types' dimensions make (`type_dims`,
    /// outermost first; both empty for a scalar type): the modifier of a short type with
    /// dimensions applies to its whole array (`type Sequence = Integer[3](min = {1, 1, 1})`
    /// gives element 2 `min = 1`; `each` to every element), the one of a short type without
    /// them to the array of the types it is built on.
    pub(crate) fn type_modifier(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &'a ComponentClause,
        (index, type_dims): (&[usize], &[usize]),
    ) -> Modifier<'a> {
        let mut merged = Modifier::default();
        let mut at = match self.class_in_scope(Some(parent), class, &clause.type_name) {
            Some(TypeRef::Class(c)) => c,
            _ => return merged,
        };
        // How many of the type's dimensions the short types walked so far gave.
        let mut outer = 0;
        for _ in 0..MAX_DEPTH {
            let Some(def) = self.library.def(at) else {
                break;
            };
            let (index, dims) = (
                &index[outer.min(index.len())..],
                &type_dims[outer.min(type_dims.len())..],
            );
            if let Some((_, extends)) = self.lookup.predefined_base(at) {
                let scope = Scope {
                    instance: None,
                    class: at,
                };
                if let Some(m) = &extends.modification {
                    let own = Modifier::from_arguments(m, scope);
                    merged = merged.merged_over(self.modifier_for_element(&own, index, dims));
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
            let parent = self.library.class(at).parent.unwrap_or(at);
            let scope = Scope {
                instance: None,
                class: parent,
            };
            if let Some(m) = modification {
                let own = Modifier::from_arguments(m, scope);
                merged = merged.merged_over(self.modifier_for_element(&own, index, dims));
            }
            outer += subscripts.len();
            match self.lookup.class(self.library.class(at).parent, base) {
                Some(TypeRef::Class(next)) => at = next,
                _ => break,
            }
        }
        merged
    }

    /// The array dimensions the short type definitions of a component's type add after
    /// the component's own (spec 4.5.1, 10.1: `type A = Real[2]; type B = A[3];` makes
    /// `B b[4]` a `Real[4, 3, 2]`), outermost first; each size evaluated where its short
    /// type is written. `None` when a size cannot be found, or the dimensions belong to a
    /// type hydrosim does not give them to yet (reported at `span`).
    pub(crate) fn short_type_dims(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &'a ComponentClause,
        span: Span,
    ) -> Option<Vec<usize>> {
        let mut dims = Vec::new();
        let Some(TypeRef::Class(mut at)) =
            self.class_in_scope(Some(parent), class, &clause.type_name)
        else {
            return Some(dims);
        };
        let mut predefined = false;
        for _ in 0..MAX_DEPTH {
            let Some(ClassBody::Short {
                base, subscripts, ..
            }) = self.library.def(at).map(|d| &d.body)
            else {
                predefined = self.is_predefined_or_enumeration(at);
                break;
            };
            if !subscripts.is_empty() {
                dims.extend(self.short_type_sizes(at, subscripts, span)?);
            }
            match self.lookup.class(self.library.class(at).parent, base) {
                Some(TypeRef::Class(next)) => at = next,
                Some(TypeRef::Builtin(_)) => {
                    predefined = true;
                    break;
                }
                None => break,
            }
        }
        if !dims.is_empty() && !predefined {
            let construct =
                "array dimensions in a short definition of a record, connector or model type";
            self.unsupported(construct, span);
            return None;
        }
        Some(dims)
    }

    /// The sizes written in short type `short`'s definition, evaluated in the class around
    /// it (a short definition opens no scope of its own).
    fn short_type_sizes(
        &mut self,
        short: ClassId,
        subscripts: &'a [crate::syntax::ast::Subscript],
        span: Span,
    ) -> Option<Vec<usize>> {
        use crate::syntax::ast::Subscript;
        if subscripts.iter().any(|s| matches!(s, Subscript::All(_))) {
            self.unsupported("a `:` dimension in a short type definition", span);
            return None;
        }
        let scope = Scope {
            instance: None,
            class: self.library.class(short).parent.unwrap_or(short),
        };
        let subscripts: Vec<&Subscript> = subscripts.iter().collect();
        let sizes = self.subscript_sizes(&subscripts, (None, false), scope, span)?;
        self.within_size_limit(&sizes, "this array type", span)?;
        Some(sizes)
    }

    /// Whether `class`, the end of a chain of short definitions, extends a predefined type
    /// or is an enumeration (each array element is one scalar).
    fn is_predefined_or_enumeration(&self, class: ClassId) -> bool {
        self.lookup.predefined_base(class).is_some()
            || self
                .library
                .def(class)
                .is_some_and(|d| matches!(d.body, ClassBody::Enumeration { .. }))
    }
}
