//! Class name lookup by Modelica's scoping rules (spec 5.3): a name is looked up in the
//! class where it is written (its nested classes, imports and inherited classes), then in
//! each enclosing class outwards, then at the top level of the library path; the predefined
//! types come last. An `encapsulated` class ends the chain: past it only the predefined
//! types are found, not the enclosing classes nor the top level (spec 5.3.1).
//!
//! The lookup contract, rule by rule (issue 19), and where each is implemented:
//! - Simple names (spec 5.3.1): [`Lookup::class`] -> `first`: the scope chain from the
//!   class of the text outwards, each class with its own and inherited member classes and
//!   its imports, then the top level, then `Real`, `Integer`, `Boolean`, `String` and the
//!   predefined enumerations `StateSelect`, `AssertionLevel` (spec 4.9.7, 8.3.7).
//! - Composite names `A.B.C` (spec 5.3.2): the first part as above, the rest members of the
//!   class found, own or inherited (`member`); a member declared `protected` is not reached
//!   from outside (spec 4.1): only from text inside its class or a class extending it
//!   (`rest`, `is_within`; E0422 through [`Lookup::protected_on_path`]).
//! - Base classes of `extends` (spec 5.6.1): [`Lookup::base_class`]: first the class's own
//!   local classes and imports, not the elements its `extends` bring, then the enclosing
//!   classes. So `model M  model Base ... end Base;  extends Base; end M;` finds `M.Base`,
//!   and a base found only through another `extends` is unknown (E0402).
//! - Long classes extending a predefined type (spec 4.9): `type T extends Real(...); ...
//!   end T;` is a Real (`predefined_base`; the `types` module applies its modifiers and
//!   refuses components in it, E0424).
//! - Not here, each with its own contract at the top of its module:
//!   - function names through components, `a.f(x)`, `a.B.C.f(x)` (spec 5.3.2), public
//!     members only (spec 4.1): `function_lookup` (E0422, E0425);
//!   - the conversions `String(...)` and `Integer(e)` (spec 3.7.1, 4.9.5), the names
//!     meaning them only where no class of that name is visible: `conversions` (E0423);
//!   - component names (spec 5.3.1) in `resolve`; `outer` names (spec 5.4), resolved to the
//!     nearest enclosing `inner` at any depth, the `inner`s of a class built in the order
//!     their `outer`s need: `inner_outer` (E0419-E0421);
//!   - `Connections.branch/root/potentialRoot/isRoot/rooted` (spec 9.4), for tree-shaped
//!     graphs of overdetermined connectors: `overconstrained` (E0426).
//!
//! Reads the [`Library`] and the AST of its classes; a name not met before is asked of the
//! [`ClassLoader`] once (which may read library files); changes nothing else.

use std::cell::{Cell, RefCell};
use std::collections::BTreeMap;

use rustc_hash::FxHashMap;

use crate::flat::ScalarType;
use crate::library::{ClassId, ClassLoader, Library};
use crate::syntax::ast::{
    ClassBody, ClassDef, ElementKind, Extends, Import, ImportKind, Name, Section,
};

/// The names a class uses that two of its unqualified imports provide, each with the two
/// packages providing it.
pub type ImportConflicts = BTreeMap<String, (String, String)>;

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
        _ => {
            let (name, literals) = super::constants::PREDEFINED_ENUMERATIONS
                .iter()
                .find(|(n, _)| *n == name)?;
            ScalarType::Enumeration {
                name: name.to_string(),
                literals: literals.iter().map(|l| l.to_string()).collect(),
            }
        }
    })
}

pub struct Lookup<'a> {
    pub library: &'a Library,
    /// Asked for the classes of the library path by full name, each name once (`loaded`).
    loader: &'a dyn ClassLoader,
    loaded: RefCell<BTreeMap<String, Option<ClassId>>>,
    /// Nesting of `member` calls: extends cycles must not recurse for ever.
    depth: Cell<usize>,
    /// The bases of each class asked about: a class with 10,000 components is read once.
    bases: RefCell<BTreeMap<ClassId, Vec<ClassId>>>,
    imports: RefCell<BTreeMap<ClassId, Vec<&'a Import>>>,
    /// Per class, the names its lookups found in two unqualified imports (spec 5.3.1), with
    /// the two packages: reported by the import rules.
    conflicts: RefCell<BTreeMap<ClassId, ImportConflicts>>,
    /// The predefined type each class asked about extends, if any.
    predefined: RefCell<BTreeMap<ClassId, Option<(ScalarType, &'a Extends)>>>,
    /// What each class name written in a class denotes (`class`), keyed by the class and
    /// the name as written (`.A.B` when global): a chain's 10^5 components of one class
    /// look its name up once. Lookup only, never iterated.
    found: RefCell<FxHashMap<Option<ClassId>, FoundNames>>,
}

/// What each class name written in one class denotes, by the name as written.
type FoundNames = FxHashMap<String, Option<TypeRef>>;

/// A class name as written: its parts joined by dots, with a leading dot when global.
fn written(name: &Name) -> String {
    let mut text = String::new();
    for part in &name.parts {
        if name.global || !text.is_empty() {
            text.push('.');
        }
        text.push_str(part.name.as_str());
    }
    text
}

/// Deepest chain of inherited-member lookups followed.
const MAX_LOOKUP_DEPTH: usize = 64;

impl<'a> Lookup<'a> {
    pub fn new(library: &'a Library, loader: &'a dyn ClassLoader) -> Lookup<'a> {
        Lookup {
            library,
            loader,
            loaded: RefCell::default(),
            depth: Cell::new(0),
            bases: RefCell::new(BTreeMap::new()),
            imports: RefCell::new(BTreeMap::new()),
            conflicts: RefCell::default(),
            predefined: RefCell::new(BTreeMap::new()),
            found: RefCell::default(),
        }
    }

    /// Resolves a (possibly dotted) class name written in class `from`, each name once per
    /// class: the members of a class, once read, do not change, so neither does the answer
    /// (a lookup inside another's inherited-member walk, `depth` > 0, is not kept: it may
    /// have been cut at `MAX_LOOKUP_DEPTH`).
    pub fn class(&self, from: Option<ClassId>, name: &Name) -> Option<TypeRef> {
        let single = !name.global && name.parts.len() == 1;
        let key = match single {
            true => std::borrow::Cow::Borrowed(name.parts[0].name.as_str()),
            false => std::borrow::Cow::Owned(written(name)),
        };
        let found = self.found.borrow();
        if let Some(known) = found.get(&from).and_then(|names| names.get(key.as_ref())) {
            return known.clone();
        }
        drop(found);
        let depth = self.depth.get();
        let answer = self.resolve_class(from, name);
        if depth == 0 {
            let mut found = self.found.borrow_mut();
            let names = found.entry(from).or_default();
            names.insert(key.into_owned(), answer.clone());
        }
        answer
    }

    fn resolve_class(&self, from: Option<ClassId>, name: &Name) -> Option<TypeRef> {
        let parts: Vec<&str> = name.parts.iter().map(|p| p.name.as_str()).collect();
        let first = if name.global {
            self.top(parts[0])
        } else {
            self.first(from, parts[0])
        }?;
        self.rest(from, first, &parts[1..])
    }

    /// The name after `extends` in class `class` (spec 5.6.1): looked up in `class` itself
    /// without the elements its own `extends` bring (its local classes and imports count),
    /// then in the enclosing classes as usual.
    pub fn base_class(&self, class: ClassId, name: &Name) -> Option<TypeRef> {
        if name.global {
            return self.class(None, name);
        }
        let parts: Vec<&str> = name.parts.iter().map(|p| p.name.as_str()).collect();
        let local = self
            .own_member(class, parts[0])
            .or_else(|| self.imported(class, parts[0]));
        let first = match local {
            Some(c) => TypeRef::Class(c),
            None if self.library.def(class).is_some_and(|d| d.encapsulated) => {
                TypeRef::Builtin(builtin(parts[0])?)
            }
            None => self.first(self.library.class(class).parent, parts[0])?,
        };
        self.rest(Some(class), first, &parts[1..])
    }

    /// The classes named by the parts after the first: members of the class before, which
    /// must not be protected unless the name is written inside that class (spec 4.1).
    fn rest(&self, from: Option<ClassId>, first: TypeRef, parts: &[&str]) -> Option<TypeRef> {
        let mut at = match first {
            TypeRef::Class(c) => c,
            builtin if parts.is_empty() => return Some(builtin),
            TypeRef::Builtin(_) => return None,
        };
        for part in parts {
            let next = self.member(at, part)?;
            if self.is_protected(next) && !self.is_within(from, at) {
                return None;
            }
            at = next;
        }
        Some(TypeRef::Class(at))
    }

    /// The protected class a dotted name reaches from outside (spec 4.1), with the class
    /// it is a member of: why a name that exists does not resolve from `from`.
    pub fn protected_on_path(
        &self,
        from: Option<ClassId>,
        dotted: &str,
    ) -> Option<(String, String)> {
        let parts: Vec<&str> = dotted.split('.').collect();
        let mut at = match self.first(from, parts[0])? {
            TypeRef::Class(c) => c,
            TypeRef::Builtin(_) => return None,
        };
        for part in &parts[1..] {
            let next = self.member(at, part)?;
            if self.is_protected(next) && !self.is_within(from, at) {
                return Some((part.to_string(), self.library.full_name(at)));
            }
            at = next;
        }
        None
    }

    /// Whether class `id` is declared in a protected section of the class that holds it.
    pub fn is_protected(&self, id: ClassId) -> bool {
        let name = &self.library.class(id).name;
        let Some(owner) = self
            .library
            .class(id)
            .parent
            .and_then(|p| self.library.def(p))
        else {
            return false;
        };
        elements(owner).into_iter().any(|(e, protected)| {
            protected
                && matches!(&e.kind, ElementKind::Class { class, .. } if class.name.name == name)
        })
    }

    /// Whether the text of class `from` lies inside class `owner` (or a class extending
    /// it, where its protected elements are inherited, spec 4.1).
    fn is_within(&self, from: Option<ClassId>, owner: ClassId) -> bool {
        let mut scope = from;
        while let Some(c) = scope {
            if c == owner || self.inherits(c, owner) {
                return true;
            }
            scope = self.library.class(c).parent;
        }
        false
    }

    /// Whether `class` extends `base`, directly or through others.
    fn inherits(&self, class: ClassId, base: ClassId) -> bool {
        let Some(def) = self.library.def(class) else {
            return false;
        };
        if self.depth.get() > MAX_LOOKUP_DEPTH {
            return false;
        }
        self.depth.set(self.depth.get() + 1);
        let found = self
            .bases(class, def)
            .into_iter()
            .any(|b| b == base || self.inherits(b, base));
        self.depth.set(self.depth.get() - 1);
        found
    }

    /// The first identifier of a name: the scope chain from `from` outwards.
    fn first(&self, from: Option<ClassId>, ident: &str) -> Option<TypeRef> {
        let mut scope = from;
        while let Some(c) = scope {
            if let Some(found) = self.member(c, ident).or_else(|| self.imported(c, ident)) {
                return Some(TypeRef::Class(found));
            }
            let encapsulated = self.library.def(c).is_some_and(|d| d.encapsulated);
            scope = match self.library.class(c).parent {
                // Past an encapsulated class only the predefined types are found (spec 5.3.1).
                _ if encapsulated => return builtin(ident).map(TypeRef::Builtin),
                Some(parent) => Some(parent),
                None => return self.within(c, ident).or_else(|| self.top(ident)),
            };
        }
        self.top(ident)
    }

    /// `ident` in the packages a file's `within P.Q;` places its class in (spec 13.2.2.2):
    /// `P.Q`, then `P`, before the top level.
    fn within(&self, class: ClassId, ident: &str) -> Option<TypeRef> {
        let within = self.library.class(class).within.as_deref()?;
        let parts: Vec<&str> = within.split('.').collect();
        (1..=parts.len()).rev().find_map(|n| {
            let package = self.load(&parts[..n].join("."))?;
            let found = self
                .member(package, ident)
                .or_else(|| self.imported(package, ident))?;
            Some(TypeRef::Class(found))
        })
    }

    /// The class of the library path (or of a single file) named `qualified`, from the
    /// loader the first time it is asked for.
    fn load(&self, qualified: &str) -> Option<ClassId> {
        if let Some(&known) = self.loaded.borrow().get(qualified) {
            return known;
        }
        let found = self.loader.load_class(qualified);
        self.loaded
            .borrow_mut()
            .insert(qualified.to_string(), found);
        found
    }

    fn top(&self, ident: &str) -> Option<TypeRef> {
        match self.load(ident) {
            Some(c) => Some(TypeRef::Class(c)),
            None => builtin(ident).map(TypeRef::Builtin),
        }
    }

    /// A class declared in `class` itself (not inherited).
    fn own_member(&self, class: ClassId, ident: &str) -> Option<ClassId> {
        self.library
            .members(class)
            .iter()
            .copied()
            .find(|&m| self.library.class(m).name == ident)
    }

    /// A member class of `class`, its own or inherited through `extends`.
    pub fn member(&self, class: ClassId, ident: &str) -> Option<ClassId> {
        let own = self.own_member(class, ident);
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

    /// The predefined type a long class extends, with its `extends` clause: `type Angle
    /// extends Real(unit = "rad"); ... end Angle;` is a Real (spec 4.9).
    pub fn predefined_base(&self, class: ClassId) -> Option<(ScalarType, &'a Extends)> {
        if let Some(known) = self.predefined.borrow().get(&class) {
            return known.clone();
        }
        let found = self.find_predefined_base(class);
        self.predefined.borrow_mut().insert(class, found.clone());
        found
    }

    fn find_predefined_base(&self, class: ClassId) -> Option<(ScalarType, &'a Extends)> {
        let def = self.library.def(class)?;
        if !matches!(def.body, ClassBody::Long { .. }) {
            return None;
        }
        elements(def)
            .into_iter()
            .find_map(|(element, _)| match &element.kind {
                ElementKind::Extends(e) => match self.base_class(class, &e.base) {
                    Some(TypeRef::Builtin(ty)) => Some((ty, e)),
                    _ => None,
                },
                _ => None,
            })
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
            if let ElementKind::Extends(e) = &element.kind
                && let Some(TypeRef::Class(b)) = self.base_class(class, &e.base)
                && b != class
            {
                out.push(b);
            }
        }
        if let ClassBody::Short { base, .. } = &def.body
            && let Some(TypeRef::Class(b)) = self.class(self.library.class(class).parent, base)
        {
            out.push(b);
        }
        // A class extends (spec 7.3.1) extends the class of its name in the bases around it.
        out.extend(self.extended_class(class));
        out
    }

    /// A class brought in by an import clause of `class`: the qualified ones first, then
    /// the public classes of the unqualified ones (two of which must not both have it).
    fn imported(&self, class: ClassId, ident: &str) -> Option<ClassId> {
        let imports = self.imports_of(class);
        for import in &imports {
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
                _ => None,
            };
            if let Some(TypeRef::Class(c)) = target {
                return Some(c);
            }
        }
        let mut found = imports.iter().filter_map(|import| match &import.kind {
            ImportKind::Unqualified(name) => match self.class(None, name)? {
                TypeRef::Class(p) => {
                    let c = self.member(p, ident).filter(|&c| !self.is_protected(c))?;
                    Some((name.dotted(), c))
                }
                TypeRef::Builtin(_) => None,
            },
            _ => None,
        });
        let (package, first) = found.next()?;
        if let Some((other, _)) = found.next() {
            self.note_import_conflict(class, ident, package, other);
        }
        Some(first)
    }

    /// Records that `ident`, used in `class`, is found through the unqualified imports of
    /// packages `a` and `b`.
    pub(crate) fn note_import_conflict(&self, class: ClassId, ident: &str, a: String, b: String) {
        self.conflicts
            .borrow_mut()
            .entry(class)
            .or_default()
            .entry(ident.to_string())
            .or_insert((a, b));
    }

    /// The names used in `class` found through two of its unqualified imports.
    pub fn import_conflicts(&self, class: ClassId) -> ImportConflicts {
        self.conflicts
            .borrow()
            .get(&class)
            .cloned()
            .unwrap_or_default()
    }

    /// `B.C` written where `import A.B;` (or `import B = A.B;`) is in scope: `A.B.C`.
    pub(crate) fn through_import(&self, from: Option<ClassId>, name: &str) -> Option<String> {
        let (first, rest) = match name.split_once('.') {
            Some((first, rest)) => (first, Some(rest)),
            None => (name, None),
        };
        let mut scope = from;
        while let Some(c) = scope {
            let target = self
                .imports_of(c)
                .into_iter()
                .find_map(|import| match &import.kind {
                    ImportKind::Renaming { alias, name } if alias.name == first => Some(name),
                    ImportKind::Qualified(name)
                        if name.parts.last().is_some_and(|p| p.name == first) =>
                    {
                        Some(name)
                    }
                    _ => None,
                });
            if let Some(target) = target {
                let full = target.dotted();
                return Some(rest.map_or(full.clone(), |r| format!("{full}.{r}")));
            }
            scope = self.library.class(c).parent;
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
