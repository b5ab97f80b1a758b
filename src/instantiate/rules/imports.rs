//! Rules on import clauses (spec 5.3.1, 13.2): one can import only from packages, a
//! protected element cannot be imported, two qualified imports cannot share an import name
//! nor take the name of an element the class declares, and a name used must not be found
//! through two unqualified imports (the lookup notes those, `Lookup::import_conflicts`).
//!
//! Reads the import clauses of the classes the instance tree was built from and the classes
//! their names denote; adds errors.

use std::collections::BTreeMap;

use super::Rule;
use crate::instantiate::Instantiator;
use crate::instantiate::lookup::{TypeRef, elements};
use crate::library::ClassId;
use crate::syntax::ast::{ClassDef, ClassKind, ElementKind, Ident, ImportKind, Name, Span};

impl<'a> Instantiator<'a> {
    /// The import rules of one class.
    pub(super) fn import_rules(&mut self, class: ClassId, def: &'a ClassDef) {
        let mut names: BTreeMap<&str, Span> = BTreeMap::new();
        for (element, _) in elements(def) {
            let ElementKind::Import(import) = &element.kind else {
                continue;
            };
            let at = element.span;
            let (package, imported): (Option<Name>, Vec<&Ident>) = match &import.kind {
                ImportKind::Qualified(name) => {
                    (prefix(name), name.parts.last().into_iter().collect())
                }
                ImportKind::Renaming { name, .. } => {
                    (prefix(name), name.parts.last().into_iter().collect())
                }
                ImportKind::Unqualified(name) => (Some(name.clone()), Vec::new()),
                ImportKind::Multiple { name, idents } => {
                    (Some(name.clone()), idents.iter().collect())
                }
            };
            if let Some(package) = package {
                self.imported_from(&package, &imported, at);
            }
            for short in import_names(&import.kind) {
                self.import_name(def, short, at, &mut names);
            }
        }
        self.unqualified_conflicts(class, def);
    }

    /// `import A.B.C;` needs `A.B` to be a package, and `C` a public element of it.
    fn imported_from(&mut self, package: &Name, imported: &[&Ident], at: Span) {
        let Some(TypeRef::Class(p)) = self.lookup.class(None, package) else {
            return;
        };
        let library = self.library;
        let Some(def) = library.def(p) else {
            return;
        };
        if !matches!(
            def.kind,
            ClassKind::Package | ClassKind::Class | ClassKind::Operator
        ) {
            let message = format!(
                "`{}` is imported from, but it is a {}, not a package",
                package.dotted(),
                super::classes::kind_name(def.kind)
            );
            self.broken(Rule::ImportNotFromPackage, message, at);
            return;
        }
        for ident in imported {
            if self
                .declared_element(p, &ident.name, 0)
                .is_some_and(|(_, protected)| protected)
            {
                let message = format!(
                    "`{}` is a protected element of `{}` and cannot be imported",
                    ident.name,
                    package.dotted()
                );
                self.broken(Rule::ImportProtected, message, at);
            }
        }
    }

    /// An import name given twice, or one that an element of the class already has.
    fn import_name(
        &mut self,
        def: &'a ClassDef,
        short: &'a str,
        at: Span,
        names: &mut BTreeMap<&'a str, Span>,
    ) {
        if names.insert(short, at).is_some() {
            let message = format!(
                "two qualified imports of `{}` give the name `{short}`",
                def.name.name
            );
            self.broken(Rule::ImportNameTaken, message, at);
        } else if declares(def, short) {
            let message = format!(
                "the import name `{short}` is also the name of an element of `{}`",
                def.name.name
            );
            self.broken(Rule::ImportNameTaken, message, at);
        }
    }

    /// The names used in `class` that the lookup found in two of its unqualified imports.
    fn unqualified_conflicts(&mut self, class: ClassId, def: &'a ClassDef) {
        let conflicts = self.lookup.import_conflicts(class);
        let second = elements(def)
            .into_iter()
            .filter(|(e, _)| {
                matches!(&e.kind, ElementKind::Import(i) if matches!(i.kind, ImportKind::Unqualified(_)))
            })
            .nth(1)
            .map(|(e, _)| e.span);
        let (Some(at), false) = (second, conflicts.is_empty()) else {
            return;
        };
        for (name, packages) in conflicts {
            let message = format!(
                "`{name}` is found through two unqualified imports of `{}`: `{}.{name}` and `{}.{name}`",
                def.name.name, packages.0, packages.1
            );
            self.broken(Rule::ImportConflict, message, at);
        }
    }

    /// The element named `name` that `class` declares or inherits, and whether it is
    /// protected there (declared in a protected section or inherited through a protected
    /// `extends`, spec 7.1.2).
    pub(in crate::instantiate) fn declared_element(
        &self,
        class: ClassId,
        name: &str,
        depth: usize,
    ) -> Option<(&'a crate::syntax::ast::Element, bool)> {
        let library = self.library;
        let def = library.def(class)?;
        let index = self.element_index(class, def);
        if let Some(&found) = index.names.get(name) {
            return Some(found);
        }
        if depth > 32 {
            return None;
        }
        for &(e, protected) in &index.extends {
            if let Some(TypeRef::Class(base)) = self.lookup.base_class(class, &e.base)
                && base != class
                && let Some((found, inner)) = self.declared_element(base, name, depth + 1)
            {
                return Some((found, protected || inner));
            }
        }
        None
    }
}

impl<'a> Instantiator<'a> {
    /// The first element of `def` (class `class`) declaring each name, built once per class.
    fn element_index(&self, class: ClassId, def: &'a ClassDef) -> std::rc::Rc<ElementIndex<'a>> {
        if let Some(known) = self.element_index.borrow().get(&class) {
            return known.clone();
        }
        let mut index = ElementIndex::default();
        for (element, protected) in elements(def) {
            for name in element_names(element) {
                index.names.entry(name).or_insert((element, protected));
            }
            if let ElementKind::Extends(e) = &element.kind {
                index.extends.push((e, protected));
            }
        }
        let index = std::rc::Rc::new(index);
        self.element_index.borrow_mut().insert(class, index.clone());
        index
    }
}

/// A class's own elements for lookups by name: the first element declaring each name, and
/// its `extends` clauses in order, each with whether it is protected.
#[derive(Default)]
pub(in crate::instantiate) struct ElementIndex<'a> {
    names: std::collections::BTreeMap<&'a str, (&'a crate::syntax::ast::Element, bool)>,
    extends: Vec<(&'a crate::syntax::ast::Extends, bool)>,
}

/// `A.B` of `A.B.C`; none for a name of one part (`import A;` imports a top-level class).
fn prefix(name: &Name) -> Option<Name> {
    (name.parts.len() > 1).then(|| Name {
        global: name.global,
        parts: name.parts[..name.parts.len() - 1].to_vec(),
        span: name.span,
    })
}

/// The import names a qualified, renaming or multiple import clause brings (spec 5.3.1).
fn import_names(kind: &ImportKind) -> Vec<&str> {
    match kind {
        ImportKind::Qualified(name) => name
            .parts
            .last()
            .map(|p| p.name.as_str())
            .into_iter()
            .collect(),
        ImportKind::Renaming { alias, .. } => vec![alias.name.as_str()],
        ImportKind::Multiple { idents, .. } => idents.iter().map(|i| i.name.as_str()).collect(),
        ImportKind::Unqualified(_) => Vec::new(),
    }
}

/// Whether `def` declares an element (component or class) named `name`.
fn declares(def: &ClassDef, name: &str) -> bool {
    elements(def)
        .into_iter()
        .any(|(e, _)| element_names(e).contains(&name))
}

/// The names an element declares: its components' or its class's.
pub(super) fn element_names(element: &crate::syntax::ast::Element) -> Vec<&str> {
    match &element.kind {
        ElementKind::Component { clause, .. } => clause
            .components
            .iter()
            .map(|d| d.name.name.as_str())
            .collect(),
        ElementKind::Class { class, .. } => vec![class.name.name.as_str()],
        _ => Vec::new(),
    }
}
