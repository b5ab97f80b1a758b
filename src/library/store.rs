//! The arena of loaded classes and the parsed files they live in.
//!
//! Reads parsed files ([`StoredDefinition`]s, kept once each). Produces [`LoadedClass`]
//! entries numbered by [`ClassId`], each pointing into its file's AST by an index path, so
//! no AST is cloned; every class definition nested in a loaded class gets an entry too.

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
    /// Member classes in order (see `order` for packages; nested classes in written order).
    pub members: Vec<ClassId>,
    /// The source file that defines it; `None` when the file could not be read.
    pub file: Option<FileId>,
    /// That file's path as shown to people.
    pub path: String,
    /// Declared in a `protected` section of its parent.
    pub protected: bool,
    /// The `within` package of a top-level class of a single file (`within X;`), if any.
    pub within: Option<String>,
    /// Where the definition is; `None` when the file did not parse or broke a rule.
    pub(crate) def: Option<DefLoc>,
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
    pub classes: Vec<LoadedClass>,
    pub units: Vec<Unit>,
}

impl Store {
    pub fn class(&self, id: ClassId) -> &LoadedClass {
        &self.classes[id.0 as usize]
    }

    pub fn class_mut(&mut self, id: ClassId) -> &mut LoadedClass {
        &mut self.classes[id.0 as usize]
    }

    pub fn add_unit(&mut self, file: FileId, def: StoredDefinition) -> u32 {
        self.units.push(Unit { file, def });
        (self.units.len() - 1) as u32
    }

    /// The definition of a class, when it has one.
    pub fn def(&self, id: ClassId) -> Option<&ClassDef> {
        self.class(id).def.as_ref().map(|loc| self.def_at(loc))
    }

    fn def_at(&self, loc: &DefLoc) -> &ClassDef {
        let mut def = &self.units[loc.unit as usize].def.classes[loc.class as usize].class;
        for step in &loc.steps {
            let element = &elements(def, step.section)[step.element as usize];
            let ElementKind::Class { class, .. } = &element.kind else {
                unreachable!("index paths lead to class elements only");
            };
            def = class;
        }
        def
    }

    /// Adds a class with no definition (its file did not load).
    pub fn add_broken(
        &mut self,
        name: &str,
        parent: Option<ClassId>,
        file: Option<FileId>,
        path: String,
    ) -> ClassId {
        self.push(new_class(name, parent, file, path))
    }

    /// Adds top-level class `class` of parsed file `unit`, and the classes nested in it.
    pub fn add_file_class(
        &mut self,
        name: &str,
        parent: Option<ClassId>,
        unit: u32,
        class: usize,
        path: String,
    ) -> ClassId {
        let file = Some(self.units[unit as usize].file);
        let mut loaded = new_class(name, parent, file, path);
        loaded.def = Some(DefLoc {
            unit,
            class: class as u32,
            steps: Vec::new(),
        });
        let id = self.push(loaded);
        self.add_nested(id);
        id
    }

    fn push(&mut self, class: LoadedClass) -> ClassId {
        self.classes.push(class);
        ClassId((self.classes.len() - 1) as u32)
    }

    /// Registers the classes nested in `id`'s definition, recursively, as its members.
    fn add_nested(&mut self, id: ClassId) {
        let Some(loc) = self.class(id).def.clone() else {
            return;
        };
        let children: Vec<(Step, String, bool)> = nested(self.def_at(&loc))
            .map(|(step, def, protected)| (step, def.name.name.clone(), protected))
            .collect();
        for (step, name, protected) in children {
            let parent = self.class(id);
            let mut child = new_class(&name, Some(id), parent.file, parent.path.clone());
            child.protected = protected;
            let mut steps = loc.steps.clone();
            steps.push(step);
            child.def = Some(DefLoc { steps, ..loc });
            let child = self.push(child);
            self.classes[id.0 as usize].members.push(child);
            self.add_nested(child);
        }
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

    /// The member class `name` of `id`.
    pub fn member(&self, id: ClassId, name: &str) -> Option<ClassId> {
        let members = &self.class(id).members;
        members
            .iter()
            .copied()
            .find(|&m| self.class(m).name == name)
    }
}

fn new_class(
    name: &str,
    parent: Option<ClassId>,
    file: Option<FileId>,
    path: String,
) -> LoadedClass {
    LoadedClass {
        name: name.to_string(),
        parent,
        members: Vec::new(),
        file,
        path,
        protected: false,
        within: None,
        def: None,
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
                names.extend(clause.components.iter().map(|c| c.name.name.clone()));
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
        let mut store = Store::default();
        let unit = store.add_unit(0, parse(TEXT, 0).unwrap());
        let id = store.add_file_class("P", None, unit, 0, "P.mo".into());
        (store, id)
    }

    #[test]
    fn nested_classes_become_members_in_written_order_with_their_definitions() {
        let (store, p) = store();
        let names: Vec<&str> = store
            .class(p)
            .members
            .iter()
            .map(|&m| store.class(m).name.as_str())
            .collect();
        assert_eq!(names, ["A", "T", "B"]);
        for &m in &store.class(p).members {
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
        assert_eq!(store.class(inner).file, Some(0));
        assert_eq!(store.member(p, "Inner"), None);
    }

    #[test]
    fn components_are_listed_and_broken_classes_have_no_definition() {
        let (mut store, p) = store();
        assert_eq!(component_names(store.def(p).unwrap()), ["g"]);
        let broken = store.add_broken("X", Some(p), None, "P/X.mo".into());
        assert!(store.def(broken).is_none());
        assert_eq!(store.full_name(broken), "P.X");
    }
}
