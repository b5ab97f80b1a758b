//! The arena of classes and the parsed files they live in.
//!
//! Reads parsed files ([`StoredDefinition`]s, kept once each). Produces [`LoadedClass`]
//! entries numbered by [`ClassId`], each pointing into its file's AST by an index path, so
//! no AST is cloned; every class definition nested in a read class gets an entry too. Both
//! arenas only grow, through shared references: a class of a package directory is an entry
//! before its file is read ([`Origin`]), and its [`Content`] is set once when it is.

use std::cell::OnceCell;
use std::path::PathBuf;

use super::arena::Arena;
use crate::syntax::ast::{ClassDef, Element, ElementKind, FileId, Section, StoredDefinition};

/// A class in the arena.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct ClassId(pub u32);

/// One class: a package directory, a file's class, or a class nested in one.
#[derive(Debug)]
pub struct LoadedClass {
    pub name: String,
    /// The enclosing class; `None` at the top level.
    pub parent: Option<ClassId>,
    /// The path of the file that defines it, as shown to people.
    pub path: String,
    /// Declared in a `protected` section of its parent.
    pub protected: bool,
    /// The `within` package of a top-level class of a single file (`within X;`), if any.
    pub within: Option<String>,
    /// Where its content comes from.
    pub(crate) origin: Origin,
    /// Set once, when its file has been read.
    pub(crate) content: OnceCell<Content>,
}

/// How a class's content is read.
#[derive(Debug)]
pub(crate) enum Origin {
    /// Read with its file: a single file's class, or a class written inside a file.
    Written,
    /// `C.mo` of root `root`, read on first use.
    File { root: usize, rel: Vec<String> },
    /// The directory `C/` of root `root` with its `package.mo`, read on first use; `real` is
    /// the directory with links resolved (disk roots only), to refuse a link cycle.
    Dir {
        root: usize,
        rel: Vec<String>,
        real: Option<PathBuf>,
    },
}

/// What reading a class's file gave.
#[derive(Debug, Default)]
pub(crate) struct Content {
    /// The source file that defines it; `None` when the file could not be read.
    pub file: Option<FileId>,
    /// Where the definition is; `None` when the file did not parse or broke a rule.
    pub def: Option<DefLoc>,
    /// Member classes in order (see `order` for packages; nested classes in written order).
    pub members: Vec<ClassId>,
}

/// Index path of a class definition: file, top-level class, then one step per nesting.
#[derive(Clone, Debug)]
pub(crate) struct DefLoc {
    unit: u32,
    class: u32,
    steps: Vec<Step>,
}

/// One nesting step: `section` 0 is a composition's leading elements, `k` its
/// `sections[k - 1]`; `element` indexes that element list.
#[derive(Clone, Copy, Debug)]
struct Step {
    section: u32,
    element: u32,
}

/// A parsed file.
#[derive(Debug)]
pub(crate) struct Unit {
    pub file: FileId,
    pub def: StoredDefinition,
}

#[derive(Debug, Default)]
pub(crate) struct Store {
    classes: Arena<LoadedClass>,
    units: Arena<Unit>,
}

impl Store {
    pub fn class(&self, id: ClassId) -> &LoadedClass {
        self.classes.get(id.0 as usize)
    }

    pub fn len(&self) -> usize {
        self.classes.len()
    }

    pub fn unit(&self, unit: u32) -> &Unit {
        self.units.get(unit as usize)
    }

    pub fn add_unit(&self, file: FileId, def: StoredDefinition) -> u32 {
        self.units.push(Unit { file, def }) as u32
    }

    /// The content of a class whose file has been read.
    pub fn content(&self, id: ClassId) -> Option<&Content> {
        self.class(id).content.get()
    }

    /// Sets the content of a class once; a second value is dropped.
    pub fn set_content(&self, id: ClassId, content: Content) {
        let _ = self.class(id).content.set(content);
    }

    /// The definition of a class, when its file has been read and gave one.
    pub fn def(&self, id: ClassId) -> Option<&ClassDef> {
        let loc = self.content(id)?.def.as_ref()?;
        Some(self.def_at(loc))
    }

    /// The member classes of a class whose file has been read.
    pub fn members(&self, id: ClassId) -> &[ClassId] {
        self.content(id).map_or(&[], |c| &c.members)
    }

    /// The definition a content points to, before it is set.
    pub fn def_of(&self, content: &Content) -> Option<&ClassDef> {
        content.def.as_ref().map(|loc| self.def_at(loc))
    }

    fn def_at(&self, loc: &DefLoc) -> &ClassDef {
        let mut def = &self.unit(loc.unit).def.classes[loc.class as usize].class;
        for step in &loc.steps {
            let element = &elements(def, step.section)[step.element as usize];
            let ElementKind::Class { class, .. } = &element.kind else {
                unreachable!("index paths lead to class elements only");
            };
            def = class;
        }
        def
    }

    /// Adds a class whose content is read later (or set by the caller).
    pub fn add(
        &self,
        name: &str,
        parent: Option<ClassId>,
        path: String,
        origin: Origin,
    ) -> ClassId {
        let class = LoadedClass {
            name: name.to_string(),
            parent,
            path,
            protected: false,
            within: None,
            origin,
            content: OnceCell::new(),
        };
        ClassId(self.classes.push(class) as u32)
    }

    /// Adds top-level class `class` of parsed file `unit` (a single file's, under `within`),
    /// and the classes nested in it.
    pub fn add_file_class(
        &self,
        name: &str,
        unit: u32,
        class: usize,
        path: String,
        within: Option<String>,
    ) -> ClassId {
        let loaded = LoadedClass {
            name: name.to_string(),
            parent: None,
            path,
            protected: false,
            within,
            origin: Origin::Written,
            content: OnceCell::new(),
        };
        let id = ClassId(self.classes.push(loaded) as u32);
        self.set_content(id, self.file_class(id, unit, class));
        id
    }

    /// The content of `id` when it is top-level class `class` of parsed file `unit`: the
    /// classes nested in it are added.
    pub fn file_class(&self, id: ClassId, unit: u32, class: usize) -> Content {
        let loc = DefLoc {
            unit,
            class: class as u32,
            steps: Vec::new(),
        };
        let file = Some(self.unit(unit).file);
        let members = self.add_nested(id, &loc, file);
        Content {
            file,
            def: Some(loc),
            members,
        }
    }

    /// Adds the classes nested in the definition at `loc` (of class `id`), recursively.
    fn add_nested(&self, id: ClassId, loc: &DefLoc, file: Option<FileId>) -> Vec<ClassId> {
        let children: Vec<(Step, String, bool)> = nested(self.def_at(loc))
            .map(|(step, def, protected)| (step, def.name.name.to_string(), protected))
            .collect();
        let mut members = Vec::with_capacity(children.len());
        for (step, name, protected) in children {
            let path = self.class(id).path.clone();
            let child = LoadedClass {
                name,
                parent: Some(id),
                path,
                protected,
                within: None,
                origin: Origin::Written,
                content: OnceCell::new(),
            };
            let child = ClassId(self.classes.push(child) as u32);
            let mut steps = loc.steps.clone();
            steps.push(step);
            let def = DefLoc { steps, ..*loc };
            let inner = self.add_nested(child, &def, file);
            self.set_content(
                child,
                Content {
                    file,
                    def: Some(def),
                    members: inner,
                },
            );
            members.push(child);
        }
        members
    }

    /// The member class `name` of a class whose file has been read.
    pub fn member(&self, id: ClassId, name: &str) -> Option<ClassId> {
        let mut members = self.members(id).iter().copied();
        members.find(|&m| self.class(m).name == name)
    }

    /// `P.Q.C` for the class `C` in `P.Q`.
    pub fn full_name(&self, id: ClassId) -> String {
        let mut parts = vec![self.class(id).name.as_str()];
        let mut at = self.class(id).parent;
        while let Some(p) = at {
            parts.push(&self.class(p).name);
            at = self.class(p).parent;
        }
        parts.reverse();
        parts.join(".")
    }
}

/// The element list `section` of a class (see [`Step`]); empty for a short class.
fn elements(def: &ClassDef, section: u32) -> &[Element] {
    let Some(composition) = def.composition() else {
        return &[];
    };
    match section.checked_sub(1) {
        None => &composition.elements,
        Some(k) => match &composition.sections[k as usize] {
            Section::Public(elements) | Section::Protected(elements) => elements,
            _ => &[],
        },
    }
}

/// The class definitions directly inside `def`: where, what, and whether protected.
fn nested(def: &ClassDef) -> impl Iterator<Item = (Step, &ClassDef, bool)> {
    let sections = def.composition().map_or(0, |c| c.sections.len() + 1);
    (0..sections as u32).flat_map(move |section| {
        let protected = section > 0
            && matches!(
                def.composition().map(|c| &c.sections[section as usize - 1]),
                Some(Section::Protected(_))
            );
        let list = elements(def, section).iter().enumerate();
        list.filter_map(move |(element, e)| match &e.kind {
            ElementKind::Class { class, .. } => Some((
                Step {
                    section,
                    element: element as u32,
                },
                &**class,
                protected,
            )),
            _ => None,
        })
    })
}

/// The component names declared in `def`'s public and protected element lists (in a package
/// these are its constants).
pub(crate) fn component_names(def: &ClassDef) -> Vec<String> {
    let sections = def.composition().map_or(0, |c| c.sections.len() + 1);
    let mut names = Vec::new();
    for section in 0..sections as u32 {
        for element in elements(def, section) {
            if let ElementKind::Component { clause, .. } = &element.kind {
                names.extend(clause.components.iter().map(|c| c.name.name.to_string()));
            }
        }
    }
    names
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::parse;

    const TEXT: &str = "package P
  constant Real g = 9.81;
  model A
    block Inner end Inner;
  end A;
protected
  type T = Real;
public
  model B end B;
end P;";

    fn store() -> (Store, ClassId) {
        let store = Store::default();
        let unit = store.add_unit(0, parse(TEXT, 0).unwrap());
        let id = store.add_file_class("P", unit, 0, "P.mo".into(), None);
        (store, id)
    }

    #[test]
    fn nested_classes_become_members_in_written_order_with_their_definitions() {
        let (store, p) = store();
        let names: Vec<&str> = store
            .members(p)
            .iter()
            .map(|&m| store.class(m).name.as_str())
            .collect();
        assert_eq!(names, ["A", "T", "B"]);
        for &m in store.members(p) {
            assert_eq!(store.def(m).unwrap().name.name, store.class(m).name);
        }
        let t = store.member(p, "T").unwrap();
        assert!(store.class(t).protected);
        assert!(!store.class(store.member(p, "B").unwrap()).protected);
    }

    #[test]
    fn deeper_nesting_and_full_names() {
        let (store, p) = store();
        let a = store.member(p, "A").unwrap();
        let inner = store.member(a, "Inner").unwrap();
        assert_eq!(store.full_name(inner), "P.A.Inner");
        assert_eq!(store.def(inner).unwrap().name.name, "Inner");
        assert_eq!(store.content(inner).unwrap().file, Some(0));
        assert_eq!(store.member(p, "Inner"), None);
    }

    #[test]
    fn components_are_listed_and_broken_classes_have_no_definition() {
        let (store, p) = store();
        assert_eq!(component_names(store.def(p).unwrap()), ["g"]);
        let broken = store.add("X", Some(p), "P/X.mo".into(), Origin::Written);
        store.set_content(broken, Content::default());
        assert!(store.def(broken).is_none());
        assert_eq!(store.full_name(broken), "P.X");
    }
}
