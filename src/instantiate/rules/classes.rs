//! Rules on classes and their names (spec 4.4, 4.7, 4.9, 7.1.3): records and connectors
//! without equations or protected elements, the kinds of class an `extends` may name,
//! no instance of a partial class, no element named like a predefined type, no two elements
//! of one name, no enumeration literal written twice.
//!
//! Reads the instance tree (the classes it was built from), their base classes and the
//! classes enclosing them; adds errors.

use std::collections::{BTreeMap, BTreeSet};

use super::Rule;
use crate::instantiate::Instantiator;
use crate::instantiate::lookup::{TypeRef, elements};
use crate::instantiate::tree::InstanceKind;
use crate::library::ClassId;
use crate::syntax::ast::{
    ClassBody, ClassDef, ClassKind, ElementKind, EnumLiterals, Section, Span,
};

/// The names of the predefined types, reserved (spec 4.9).
const RESERVED: [&str; 4] = ["Real", "Integer", "Boolean", "String"];

impl<'a> Instantiator<'a> {
    pub(super) fn class_rules(&mut self, top: ClassId) {
        self.partial_instances(top);
        let mut seen = BTreeSet::new();
        let mut todo: Vec<ClassId> = self
            .tree
            .instances
            .iter()
            .filter_map(|i| match i.kind {
                InstanceKind::Composite { class, .. } => Some(class),
                InstanceKind::Scalar(_) => None,
            })
            .collect();
        while let Some(class) = todo.pop() {
            if !seen.insert(class) {
                continue;
            }
            let library = self.library;
            let Some(def) = library.def(class) else {
                continue;
            };
            todo.extend(self.lookup.bases(class, def));
            todo.extend(self.library.class(class).parent);
            self.restricted_class(class, def);
            self.declared_names(def);
            self.import_rules(class, def);
            self.protection_rules(class, def);
        }
    }

    /// Every instance of a partial class, the model itself included.
    fn partial_instances(&mut self, top: ClassId) {
        let mut found = Vec::new();
        for instance in &self.tree.instances {
            let InstanceKind::Composite { class, .. } = instance.kind else {
                continue;
            };
            if self.library.def(class).is_some_and(|d| d.partial) {
                let name = self.library.full_name(class);
                let message = if class == top && instance.parent.is_none() {
                    format!("`{name}` is partial and cannot be simulated or flattened")
                } else {
                    format!(
                        "`{}` is an instance of the partial class `{name}`",
                        instance.path
                    )
                };
                found.push((message, instance.span));
            }
        }
        for (message, span) in found {
            self.broken(Rule::PartialInstance, message, span);
        }
    }

    /// The restrictions of records and connectors, and the kinds of the classes extended.
    fn restricted_class(&mut self, class: ClassId, def: &'a ClassDef) {
        let name = self.library.full_name(class);
        self.record_restrictions(&name, def);
        self.break_rules(&name, def);
        if let Some(c) = def.composition()
            && is_record_like(def.kind)
        {
            let what = kind_name(def.kind);
            if let Some(span) = c.sections.iter().find_map(equation_span) {
                let message = format!("the {what} `{name}` has equations or algorithms");
                self.broken(Rule::EquationsInRecord, message, span);
            }
            let protected = c.sections.iter().find_map(|s| match s {
                Section::Protected(list) => list.first().map(|e| e.span),
                _ => None,
            });
            if let Some(span) = protected {
                let message = format!("the {what} `{name}` has protected elements");
                self.broken(Rule::ProtectedInRecord, message, span);
            }
        }
        for (element, _) in elements(def) {
            let ElementKind::Extends(e) = &element.kind else {
                continue;
            };
            let Some(TypeRef::Class(base)) = self.lookup.base_class(class, &e.base) else {
                continue;
            };
            let library = self.library;
            let Some(base_def) = library.def(base) else {
                continue;
            };
            if !may_extend(def.kind, base_def.kind) {
                let message = format!(
                    "the {} `{name}` extends the {} `{}`",
                    kind_name(def.kind),
                    kind_name(base_def.kind),
                    self.library.full_name(base)
                );
                self.broken(Rule::ExtendsKind, message, e.base.span);
            } else if base_def.kind == ClassKind::OperatorRecord {
                let message = format!(
                    "`{name}` extends the operator record `{}`",
                    self.library.full_name(base)
                );
                self.broken(Rule::ExtendsOperatorRecord, message, e.base.span);
            }
        }
    }

    /// Reserved and repeated names among the elements a class declares, and repeated
    /// literals of the enumerations it defines.
    fn declared_names(&mut self, def: &'a ClassDef) {
        let mut first: BTreeMap<&str, Span> = BTreeMap::new();
        let mut found = Vec::new();
        for (element, _) in elements(def) {
            let names: Vec<(&str, Span)> = match &element.kind {
                ElementKind::Component {
                    prefixes, clause, ..
                } if !prefixes.redeclare => clause
                    .components
                    .iter()
                    .map(|d| (d.name.name.as_str(), d.name.span))
                    .collect(),
                ElementKind::Class {
                    prefixes, class, ..
                } if !prefixes.redeclare => {
                    found.extend(repeated_literal(class));
                    vec![(class.name.name.as_str(), class.name.span)]
                }
                _ => continue,
            };
            for (name, at) in names {
                if RESERVED.contains(&name) {
                    let message = format!("`{name}` is the name of a predefined type");
                    found.push((Rule::ReservedName, message, at));
                }
                if first.insert(name, at).is_some() {
                    let message = format!("`{name}` is declared twice in `{}`", def.name.name);
                    found.push((Rule::DuplicateName, message, at));
                }
            }
        }
        for (rule, message, span) in found {
            self.broken(rule, message, span);
        }
    }
}

/// The attributes of an enumeration type (spec 4.9.5): `E.start` would be ambiguous.
const ENUMERATION_ATTRIBUTES: [&str; 5] = ["quantity", "min", "max", "start", "fixed"];

/// The first literal of an enumeration named like one of its attributes, else the first
/// written a second time.
fn repeated_literal(class: &ClassDef) -> Option<(Rule, String, Span)> {
    let ClassBody::Enumeration {
        literals: EnumLiterals::List(list),
        ..
    } = &class.body
    else {
        return None;
    };
    if let Some(attribute) = list
        .iter()
        .find(|l| ENUMERATION_ATTRIBUTES.contains(&l.name.name.as_str()))
    {
        let message = format!(
            "the enumeration `{}` has a literal `{}`, the name of one of its attributes",
            class.name.name, attribute.name.name
        );
        return Some((
            Rule::LiteralNamedLikeAttribute,
            message,
            attribute.name.span,
        ));
    }
    let mut seen = BTreeSet::new();
    let again = list.iter().find(|l| !seen.insert(l.name.name.as_str()))?;
    let message = format!(
        "the enumeration `{}` has the literal `{}` twice",
        class.name.name, again.name.name
    );
    Some((Rule::RepeatedLiteral, message, again.name.span))
}

fn is_record_like(kind: ClassKind) -> bool {
    matches!(
        kind,
        ClassKind::Record
            | ClassKind::OperatorRecord
            | ClassKind::Connector
            | ClassKind::ExpandableConnector
    )
}

/// The first equation or statement of an equation or algorithm section.
fn equation_span(section: &Section) -> Option<Span> {
    match section {
        Section::Equations { equations, .. } => equations.first().map(|e| e.span),
        Section::Algorithm { statements, .. } => statements.first().map(|s| s.span),
        _ => None,
    }
}

/// Whether a class of kind `derived` may extend one of kind `base` (spec 7.1.3). Only the
/// combinations the specification clearly forbids are refused; `class` goes with any.
fn may_extend(derived: ClassKind, base: ClassKind) -> bool {
    use ClassKind as K;
    let function = |k: K| matches!(k, K::Function { .. });
    match (derived, base) {
        (K::Class, _) | (_, K::Class) => true,
        (K::Package, b) => b == K::Package,
        (K::Operator, b) => b == K::Operator,
        (d, b) if function(d) => function(b),
        (_, b) if function(b) || b == K::Package || b == K::Operator => false,
        (K::Record | K::OperatorRecord, b) => matches!(b, K::Record | K::OperatorRecord),
        (K::Connector | K::ExpandableConnector, b) => !matches!(b, K::Model | K::Block),
        (K::Type, b) => !matches!(b, K::Model | K::Block),
        _ => true,
    }
}

pub(super) fn kind_name(kind: ClassKind) -> &'static str {
    match kind {
        ClassKind::Class => "class",
        ClassKind::Model => "model",
        ClassKind::Record => "record",
        ClassKind::OperatorRecord => "operator record",
        ClassKind::Block => "block",
        ClassKind::Connector => "connector",
        ClassKind::ExpandableConnector => "expandable connector",
        ClassKind::Type => "type",
        ClassKind::Package => "package",
        ClassKind::Function { .. } => "function",
        ClassKind::Operator => "operator",
    }
}
