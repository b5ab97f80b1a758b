//! Stage 2a, library: finds and loads Modelica classes from package trees (Modelica 3.6,
//! section 13.4) and single files.
//!
//! Reads a [`LibraryPath`] (the `--lib` roots, `MODELICAPATH`, the `stdlib/` and `models/`
//! trees embedded in the binary) and single `.mo` files. Produces a [`Library`]: an arena of
//! [`LoadedClass`]es numbered by [`ClassId`], each pointing into its parsed file, plus
//! [`LibraryError`]s; the texts go into the caller's [`SourceMap`]. A top-level package loads
//! on first use ([`Library::load_top`], [`Library::resolve`]), with everything inside it.
//! Loading never writes files and never runs code.

mod check;
mod embedded;
mod error;
mod load;
mod order;
mod path;
mod store;
mod tree;

use std::collections::BTreeMap;
use std::path::Path;

pub use embedded::files as embedded_files;
pub use error::{LibraryError, RootOrigin, Within};
pub use path::{EMBEDDED_TREES, LibraryPath, Root, RootSource};
pub use store::{ClassId, LoadedClass};

use crate::syntax::SourceMap;
use crate::syntax::ast::{ClassDef, FileId};
use load::{Loader, Sink, classes_in};
use store::Store;
use tree::{Tree, child};

/// A loaded class with a definition: the arena entry, its file and its AST.
#[derive(Clone, Copy, Debug)]
pub struct ClassRef<'a> {
    pub id: ClassId,
    pub class: &'a LoadedClass,
    pub file: FileId,
    pub def: &'a ClassDef,
}

/// A top-level name of the library path: where it is, and whether it is loaded.
#[derive(Debug)]
struct Top {
    root: usize,
    is_dir: bool,
    /// `None` until loading starts; then what it gave (`None`: a link cycle).
    loaded: Option<Option<ClassId>>,
}

/// The classes of a library path and of single files.
#[derive(Debug)]
pub struct Library {
    /// One tree a root, `None` when the root could not be opened.
    trees: Vec<Option<Tree>>,
    /// Top-level names, each from the first root that has it.
    tops: BTreeMap<String, Top>,
    /// Top-level classes of single files, in load order.
    user: Vec<ClassId>,
    store: Store,
    errors: Vec<LibraryError>,
}

impl Library {
    /// Opens the roots and lists their top-level names; loads nothing yet. Missing roots and
    /// unreadable directories are recorded in [`Library::errors`].
    pub fn new(path: LibraryPath) -> Library {
        let mut errors = Vec::new();
        let trees = path
            .roots
            .iter()
            .map(|root| Tree::open(root).map_err(|e| errors.push(e)).ok())
            .collect();
        let mut library = Library {
            trees,
            tops: BTreeMap::new(),
            user: Vec::new(),
            store: Store::default(),
            errors,
        };
        for index in 0..library.trees.len() {
            library.scan_root(index);
        }
        library
    }

    /// Records the top-level names of one root that no earlier root has.
    fn scan_root(&mut self, index: usize) {
        let Some(tree) = &self.trees[index] else {
            return;
        };
        if tree.is_file(&child(&[], "package.mo")) {
            // Its files are members of that package, not top-level classes: skip them all.
            self.errors.push(LibraryError::RootIsPackage {
                path: tree.display(&[]),
                origin: tree.origin,
            });
            return;
        }
        for (name, is_dir) in classes_in(tree, &[], "", &mut self.errors) {
            self.tops.entry(name).or_insert(Top {
                root: index,
                is_dir,
                loaded: None,
            });
        }
    }

    /// The top-level names the library path offers, sorted.
    pub fn top_level_names(&self) -> impl Iterator<Item = &str> {
        self.tops.keys().map(String::as_str)
    }

    /// Where a top-level name comes from: `P/package.mo` or `P.mo` of its root.
    pub fn top_level_path(&self, name: &str) -> Option<String> {
        let top = self.tops.get(name)?;
        let tree = self.trees[top.root].as_ref()?;
        let rel = match top.is_dir {
            true => child(&child(&[], name), "package.mo"),
            false => child(&[], &format!("{name}.mo")),
        };
        Some(tree.display(&rel))
    }

    /// Loads the top-level class `name` with everything inside it, once; later calls return
    /// the same id. `None` when no root has it.
    pub fn load_top(&mut self, name: &str, sources: &mut SourceMap) -> Option<ClassId> {
        let top = self.tops.get_mut(name)?;
        if let Some(loaded) = top.loaded {
            return loaded;
        }
        top.loaded = Some(None);
        let (root, is_dir) = (top.root, top.is_dir);
        let mut loader = Loader {
            tree: self.trees[root].as_mut()?,
            sink: Sink {
                store: &mut self.store,
                errors: &mut self.errors,
                sources,
            },
        };
        let id = loader.load_top(name, is_dir);
        self.tops.get_mut(name)?.loaded = Some(id);
        id
    }

    /// Loads every top-level name of the library path, in sorted order.
    pub fn load_all(&mut self, sources: &mut SourceMap) {
        let names: Vec<String> = self.tops.keys().cloned().collect();
        for name in names {
            self.load_top(&name, sources);
        }
    }

    /// Reads and loads a single file: its top-level classes, each `X.C` under `within X;`.
    /// A file that cannot be read is returned as the error; what it contains (syntax
    /// errors, ...) is recorded in [`Library::errors`].
    pub fn load_file(
        &mut self,
        path: &Path,
        sources: &mut SourceMap,
    ) -> Result<Vec<ClassId>, LibraryError> {
        let bytes = std::fs::read(path).map_err(|e| LibraryError::Unreadable {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Ok(self.load_bytes(path.display().to_string(), &bytes, sources))
    }

    /// Loads a single file given as text (see [`Library::load_file`]).
    pub fn load_source(&mut self, name: &str, text: &str, sources: &mut SourceMap) -> Vec<ClassId> {
        self.load_bytes(name.to_string(), text.as_bytes(), sources)
    }

    fn load_bytes(&mut self, name: String, bytes: &[u8], sources: &mut SourceMap) -> Vec<ClassId> {
        let mut sink = Sink {
            store: &mut self.store,
            errors: &mut self.errors,
            sources,
        };
        let (_, Some(unit)) = sink.parse(name.clone(), bytes) else {
            return Vec::new();
        };
        let def = &self.store.units[unit as usize].def;
        let within = match check::within_of(def) {
            Within::Package(p) => Some(p),
            Within::Absent | Within::TopLevel => None,
        };
        let names: Vec<String> = def
            .classes
            .iter()
            .map(|c| c.class.name.name.clone())
            .collect();
        let mut ids = Vec::with_capacity(names.len());
        for (index, class_name) in names.iter().enumerate() {
            let id = self
                .store
                .add_file_class(class_name, None, unit, index, name.clone());
            self.store.class_mut(id).within = within.clone();
            ids.push(id);
        }
        self.user.extend(&ids);
        // `within P.Q;`: names in the file are looked up in P.Q and P, so P is loaded.
        if let Some(top) = within.as_deref().and_then(|w| w.split('.').next()) {
            self.load_top(top, sources);
        }
        ids
    }

    /// Loads the top-level package `A` if needed, then looks up `A.B.C` (see
    /// [`Library::find_id`]).
    pub fn resolve(&mut self, dotted: &str, sources: &mut SourceMap) -> Option<ClassId> {
        let first = dotted.trim_start_matches('.').split('.').next()?;
        self.load_top(first, sources);
        self.find_id(dotted)
    }

    /// The loaded class `A.B.C` (a leading `.` is allowed), when it has a definition.
    pub fn find(&self, dotted: &str) -> Option<ClassRef<'_>> {
        self.class_ref(self.find_id(dotted)?)
    }

    /// The loaded class `A.B.C`, with or without a definition. Classes of single files come
    /// first (under their `within` name); the library path only holds loaded top-level names.
    pub fn find_id(&self, dotted: &str) -> Option<ClassId> {
        let parts: Vec<&str> = dotted.trim_start_matches('.').split('.').collect();
        for &id in &self.user {
            let key = load::qualified(
                self.class(id).within.as_deref().unwrap_or(""),
                &self.class(id).name,
            );
            let depth = key.split('.').count();
            if parts.len() >= depth && parts[..depth].join(".") == key {
                return self.descend(id, &parts[depth..]);
            }
        }
        let top = self.tops.get(parts[0])?.loaded??;
        self.descend(top, &parts[1..])
    }

    fn descend(&self, mut id: ClassId, parts: &[&str]) -> Option<ClassId> {
        for part in parts {
            id = self.store.member(id, part)?;
        }
        Some(id)
    }

    pub fn class(&self, id: ClassId) -> &LoadedClass {
        self.store.class(id)
    }

    /// The definition of a class; `None` when its file did not parse or broke a rule.
    pub fn def(&self, id: ClassId) -> Option<&ClassDef> {
        self.store.def(id)
    }

    pub fn class_ref(&self, id: ClassId) -> Option<ClassRef<'_>> {
        let class = self.class(id);
        Some(ClassRef {
            id,
            class,
            file: class.file?,
            def: self.def(id)?,
        })
    }

    /// The member classes of `id`, in order.
    pub fn members(&self, id: ClassId) -> &[ClassId] {
        &self.class(id).members
    }

    /// The names of the member classes of `id`, in order.
    pub fn member_names(&self, id: ClassId) -> Vec<&str> {
        let members = self.members(id).iter();
        members.map(|&m| self.class(m).name.as_str()).collect()
    }

    /// `P.Q.C`; a single file's class under `within X;` is `X.C`.
    pub fn full_name(&self, id: ClassId) -> String {
        let mut top = id;
        while let Some(parent) = self.class(top).parent {
            top = parent;
        }
        let within = self.class(top).within.as_deref().unwrap_or("");
        load::qualified(within, &self.store.full_name(id))
    }

    /// The number of classes loaded.
    pub fn len(&self) -> usize {
        self.store.classes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.store.classes.is_empty()
    }

    /// The problems found so far, in the order found.
    pub fn errors(&self) -> &[LibraryError] {
        &self.errors
    }

    /// The problems found so far; the list starts again empty.
    pub fn take_errors(&mut self) -> Vec<LibraryError> {
        std::mem::take(&mut self.errors)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    static FIRST: &[(&str, &str)] = &[("a/P.mo", "within; package P model One end One; end P;")];
    static SECOND: &[(&str, &str)] = &[
        (
            "b/P/package.mo",
            "within; package P model Two end Two; end P;",
        ),
        ("b/R/package.mo", "within; package R end R;"),
    ];

    fn library() -> (Library, SourceMap) {
        let mut path = LibraryPath::empty();
        path.push_files(FIRST, "a");
        path.push_files(SECOND, "b");
        (Library::new(path), SourceMap::new())
    }

    #[test]
    fn the_first_root_with_a_name_wins() {
        let (mut library, mut sources) = library();
        assert_eq!(library.top_level_names().collect::<Vec<_>>(), ["P", "R"]);
        assert_eq!(library.top_level_path("P").unwrap(), "<embedded>/a/P.mo");
        assert!(library.resolve("P.One", &mut sources).is_some());
        assert!(library.find_id("P.Two").is_none());
        assert!(library.find_id("R").is_none(), "R is not loaded yet");
        library.load_all(&mut sources);
        assert!(library.find("R").is_some());
        assert!(library.errors().is_empty(), "{:?}", library.errors());
    }

    #[test]
    fn a_single_file_shadows_the_library_path() {
        let (mut library, mut sources) = library();
        let ids = library.load_source(
            "mine.mo",
            "package P model Mine end Mine; end P;",
            &mut sources,
        );
        assert_eq!(
            library.resolve("P.Mine", &mut sources),
            library.members(ids[0]).first().copied()
        );
        assert!(library.resolve("P.One", &mut sources).is_none());
        assert_eq!(
            library.full_name(library.find_id("P.Mine").unwrap()),
            "P.Mine"
        );
    }

    #[test]
    fn a_broken_single_file_records_its_errors_and_gives_no_classes() {
        let (mut library, mut sources) = library();
        assert!(
            library
                .load_source("bad.mo", "model A Real x end A;", &mut sources)
                .is_empty()
        );
        assert_eq!(library.take_errors().len(), 1);
        assert!(library.errors().is_empty());
    }
}
