//! Class name lookup by Modelica's scoping rules (spec 5.3): a name is looked up in the
//! class where it is written (its nested classes, imports and inherited classes), then in
//! each enclosing class outwards (stopping at an `encapsulated` one), then at the top level
//! of the library path; the predefined types come last.
//!
//! Reads the loaded [`Library`] and the AST of its classes; changes nothing.

use std::cell::{Cell, RefCell};
use std::collections::BTreeMap;

use crate::flat::ScalarType;
use crate::library::{ClassId, Library};
use crate::syntax::ast::{ClassBody, ClassDef, ElementKind, Import, ImportKind, Name, Section};

/// What a type name denotes.
#[derive(Clone, Debug, PartialEq)]
pub enum TypeRef {
    Class(ClassId),
    Builtin(ScalarType),
}

/// Every element of a class's composition, in order, with whether it is protected.
pub fn elements(def: &ClassDef) -> Vec<(&crate::syntax::ast::Element, bool)> {
    let Some(c) = def.composition() else {
        return Vec::new();
    };
    let mut out: Vec<_> = c.elements.iter().map(|e| (e, false)).collect();
    for section in &c.sections {
        match section {
            Section::Public(list) => out.extend(list.iter().map(|e| (e, false))),
            Section::Protected(list) => out.extend(list.iter().map(|e| (e, true))),
            _ => {}
        }
    }
    out
}

pub fn builtin(name: &str) -> Option<ScalarType> {
    Some(match name {
        "Real" => ScalarType::Real,
        "Integer" => ScalarType::Integer,
        "Boolean" => ScalarType::Boolean,
        "String" => ScalarType::String,
        _ => return None,
    })
}

pub struct Lookup<'a> {
    pub library: &'a Library,
    /// Nesting of `member` calls: extends cycles must not recurse for ever.
    depth: Cell<usize>,
    /// The bases of each class asked about: a class with 10,000 components is read once.
    bases: RefCell<BTreeMap<ClassId, Vec<ClassId>>>,
    imports: RefCell<BTreeMap<ClassId, Vec<&'a Import>>>,
}

/// Deepest chain of inherited-member lookups followed.
const MAX_LOOKUP_DEPTH: usize = 64;

impl<'a> Lookup<'a> {
    pub fn new(library: &'a Library) -> Lookup<'a> {
        Lookup {
            library,
            depth: Cell::new(0),
            bases: RefCell::new(BTreeMap::new()),
            imports: RefCell::new(BTreeMap::new()),
        }
    }

    /// Resolves a (possibly dotted) class name written in class `from`.
    pub fn class(&self, from: Option<ClassId>, name: &Name) -> Option<TypeRef> {
        let parts: Vec<&str> = name.parts.iter().map(|p| p.name.as_str()).collect();
        let first = if name.global {
            self.top(parts[0])
        } else {
            self.first(from, parts[0])
        }?;
        let mut at = match first {
            TypeRef::Class(c) => c,
            builtin if parts.len() == 1 => return Some(builtin),
            TypeRef::Builtin(_) => return None,
        };
        for part in &parts[1..] {
            at = self.member(at, part)?;
        }
        Some(TypeRef::Class(at))
    }

    /// The first identifier of a name: the scope chain from `from` outwards.
    fn first(&self, from: Option<ClassId>, ident: &str) -> Option<TypeRef> {
        let mut scope = from;
        while let Some(c) = scope {
            if let Some(found) = self.member(c, ident).or_else(|| self.imported(c, ident)) {
                return Some(TypeRef::Class(found));
            }
            let encapsulated = self.library.def(c).is_some_and(|d| d.encapsulated);
            scope = if encapsulated {
                None
            } else {
                self.library.class(c).parent
            };
        }
        self.top(ident)
    }

    fn top(&self, ident: &str) -> Option<TypeRef> {
        match self.library.find_id(ident) {
            Some(c) => Some(TypeRef::Class(c)),
            None => builtin(ident).map(TypeRef::Builtin),
        }
    }

    /// A member class of `class`, its own or inherited through `extends`.
    pub fn member(&self, class: ClassId, ident: &str) -> Option<ClassId> {
        let own = self
            .library
            .members(class)
            .iter()
            .copied()
            .find(|&m| self.library.class(m).name == ident);
        if own.is_some() || self.depth.get() > MAX_LOOKUP_DEPTH {
            return own;
        }
        let def = self.library.def(class)?;
        self.depth.set(self.depth.get() + 1);
        let found = self
            .bases(class, def)
            .into_iter()
            .find_map(|base| self.member(base, ident));
        self.depth.set(self.depth.get() - 1);
        found
    }

    /// The classes that `class` extends (those that resolve).
    pub fn bases(&self, class: ClassId, def: &ClassDef) -> Vec<ClassId> {
        if let Some(known) = self.bases.borrow().get(&class) {
            return known.clone();
        }
        let found = self.find_bases(class, def);
        self.bases.borrow_mut().insert(class, found.clone());
        found
    }

    fn find_bases(&self, class: ClassId, def: &ClassDef) -> Vec<ClassId> {
        let mut out = Vec::new();
        for (element, _) in elements(def) {
            if let ElementKind::Extends(e) = &element.kind {
                let from = self.library.class(class).parent;
                if let Some(TypeRef::Class(b)) = self.class(from.or(Some(class)), &e.base)
                    && b != class
                {
                    out.push(b);
                }
            }
        }
        if let ClassBody::Short { base, .. } = &def.body
            && let Some(TypeRef::Class(b)) = self.class(self.library.class(class).parent, base)
        {
            out.push(b);
        }
        out
    }

    /// A class brought in by an import clause of `class`.
    fn imported(&self, class: ClassId, ident: &str) -> Option<ClassId> {
        for import in self.imports_of(class) {
            let target = match &import.kind {
                ImportKind::Renaming { alias, name } if alias.name == ident => {
                    self.class(None, name)
                }
                ImportKind::Qualified(name)
                    if name.parts.last().is_some_and(|p| p.name == ident) =>
                {
                    self.class(None, name)
                }
                ImportKind::Multiple { name, idents } if idents.iter().any(|i| i.name == ident) => {
                    self.class(None, name).and_then(|p| self.in_class(p, ident))
                }
                ImportKind::Unqualified(name) => {
                    self.class(None, name).and_then(|p| self.in_class(p, ident))
                }
                _ => None,
            };
            if let Some(TypeRef::Class(c)) = target {
                return Some(c);
            }
        }
        None
    }

    /// The import clauses of a class (cached: a class with 10,000 components is scanned once).
    fn imports_of(&self, class: ClassId) -> Vec<&'a Import> {
        if let Some(known) = self.imports.borrow().get(&class) {
            return known.clone();
        }
        let found: Vec<&'a Import> = match self.library.def(class) {
            Some(def) => elements(def)
                .into_iter()
                .filter_map(|(e, _)| {
                    if let ElementKind::Import(i) = &e.kind {
                        Some(i)
                    } else {
                        None
                    }
                })
                .collect(),
            None => Vec::new(),
        };
        self.imports.borrow_mut().insert(class, found.clone());
        found
    }

    fn in_class(&self, package: TypeRef, ident: &str) -> Option<TypeRef> {
        match package {
            TypeRef::Class(p) => self.member(p, ident).map(TypeRef::Class),
            TypeRef::Builtin(_) => None,
        }
    }

    /// The names visible from `from`, for suggestions.
    pub fn visible_names(&self, from: Option<ClassId>) -> Vec<String> {
        let mut names = Vec::new();
        let mut scope = from;
        while let Some(c) = scope {
            names.extend(
                self.library
                    .members(c)
                    .iter()
                    .map(|&m| self.library.class(m).name.clone()),
            );
            scope = self.library.class(c).parent;
        }
        names.extend(self.library.top_level_names().map(str::to_string));
        names.extend(["Real", "Integer", "Boolean", "String"].map(String::from));
        names
    }
}
