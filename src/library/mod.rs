//! Stage 2a, library: finds and reads Modelica classes from package trees (Modelica 3.6,
//! section 13.4) and single files, each class when it is first used.
//!
//! Reads a [`LibraryPath`] (the `--lib` roots, `MODELICAPATH`, the `stdlib/` and `models/`
//! trees embedded in the binary) and single `.mo` files. Produces a [`Library`]: an arena of
//! [`LoadedClass`]es numbered by [`ClassId`], each pointing into its parsed file, plus
//! [`LibraryError`]s; the texts go into the caller's [`SourceMap`] ([`Library::sync_sources`]).
//! A package directory's files are read (and parsed) only when a class in them is asked for
//! ([`Library::members`], [`Library::def`]), each once; the arena grows behind shared
//! references, so instantiation reads classes through `&Library` and asks it for new names
//! ([`ClassLoader`]). Loading never writes files and never runs code.

mod arena;
mod check;
mod embedded;
mod error;
mod load;
mod order;
mod path;
mod store;
mod tree;

use std::cell::{OnceCell, Ref, RefCell};
use std::collections::BTreeMap;
use std::path::Path;

pub use embedded::files as embedded_files;
pub use error::{LibraryError, RootOrigin, Within};
pub use path::{EMBEDDED_TREES, LibraryPath, Root, RootSource};
pub use store::{ClassId, LoadedClass};

use crate::syntax::SourceMap;
use crate::syntax::ast::{ClassDef, FileId};
use load::{Reader, Sink, Texts, classes_in};
use store::{Content, Origin, Store};
use tree::{Tree, child};

/// What instantiation asks for a class it has not met, by its full name `A.B.C`: the
/// [`Library`] reads what that needs on first use (the top-level class `A`, then each file
/// on the way down) and answers from what it has read after that.
pub trait ClassLoader {
    fn load_class(&self, qualified: &str) -> Option<ClassId>;
}

/// A class with a definition: the arena entry, its file and its AST.
#[derive(Clone, Copy, Debug)]
pub struct ClassRef<'a> {
    pub id: ClassId,
    pub class: &'a LoadedClass,
    pub file: FileId,
    pub def: &'a ClassDef,
}

/// A top-level name of the library path: where it is, and its class once asked for.
#[derive(Debug)]
struct Top {
    root: usize,
    is_dir: bool,
    /// Set on first use; `None` when its directory cannot be opened.
    loaded: OnceCell<Option<ClassId>>,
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
    /// Texts read and not yet in the caller's source map.
    texts: RefCell<Texts>,
    errors: RefCell<Vec<LibraryError>>,
}

impl Library {
    /// Opens the roots and lists their top-level names; reads no class yet. Missing roots
    /// and unreadable directories are recorded in [`Library::errors`].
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
            texts: RefCell::default(),
            errors: RefCell::new(errors),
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
        let errors = self.errors.get_mut();
        if tree.is_file(&child(&[], "package.mo")) {
            // Its files are members of that package, not top-level classes: skip them all.
            errors.push(LibraryError::RootIsPackage {
                path: tree.display(&[]),
                origin: tree.origin,
            });
            return;
        }
        for (name, is_dir) in classes_in(tree, &[], "", errors) {
            self.tops.entry(name).or_insert(Top {
                root: index,
                is_dir,
                loaded: OnceCell::new(),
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
        Some(tree.display(&top_rel(name, top.is_dir).1))
    }

    /// The top-level class `name`, once; later calls return the same id. `None` when no
    /// root has it. Its file is read when it is used.
    pub fn load_top(&mut self, name: &str, sources: &mut SourceMap) -> Option<ClassId> {
        self.sync_sources(sources);
        let id = self.top(name);
        self.sync_sources(sources);
        id
    }

    fn top(&self, name: &str) -> Option<ClassId> {
        let top = self.tops.get(name)?;
        *top.loaded.get_or_init(|| self.add_top(name, top))
    }

    /// Adds the top-level class `name`, unread.
    fn add_top(&self, name: &str, top: &Top) -> Option<ClassId> {
        let tree = self.trees[top.root].as_ref()?;
        let (rel, shown) = top_rel(name, top.is_dir);
        let root = top.root;
        let origin = match top.is_dir {
            true => match tree.real_dir(&rel) {
                Ok(real) => Origin::Dir { root, rel, real },
                Err(e) => {
                    self.errors.borrow_mut().push(e);
                    return None;
                }
            },
            false => Origin::File { root, rel },
        };
        Some(self.store.add(name, None, tree.display(&shown), origin))
    }

    /// Reads every class of the library path, top-level names in sorted order, each package
    /// before its members.
    pub fn load_all(&mut self, sources: &mut SourceMap) {
        self.sync_sources(sources);
        let names: Vec<String> = self.tops.keys().cloned().collect();
        for name in names {
            if let Some(id) = self.top(&name) {
                self.read_all(id);
            }
        }
        self.sync_sources(sources);
    }

    /// Reads every class inside `id` (its file, then each member's, in order), so that the
    /// problems of all of them are in [`Library::errors`].
    pub fn load_within(&mut self, id: ClassId, sources: &mut SourceMap) {
        self.sync_sources(sources);
        self.read_all(id);
        self.sync_sources(sources);
    }

    fn read_all(&self, id: ClassId) {
        for &member in self.members(id) {
            self.read_all(member);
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
        self.sync_sources(sources);
        let ids = self.add_single_file(name, bytes);
        self.sync_sources(sources);
        ids
    }

    fn add_single_file(&mut self, name: String, bytes: &[u8]) -> Vec<ClassId> {
        let mut sink = Sink {
            store: &self.store,
            texts: &self.texts,
            errors: self.errors.get_mut(),
        };
        let (_, Some(unit)) = sink.parse(name.clone(), bytes) else {
            return Vec::new();
        };
        let def = &self.store.unit(unit).def;
        let within = match check::within_of(def) {
            Within::Package(p) => Some(p),
            Within::Absent | Within::TopLevel => None,
        };
        let names = def.classes.iter().map(|c| c.class.name.name.as_str());
        let ids: Vec<ClassId> = names
            .enumerate()
            .map(|(index, class_name)| {
                let (path, within) = (name.clone(), within.clone());
                self.store
                    .add_file_class(class_name, unit, index, path, within)
            })
            .collect();
        self.user.extend(&ids);
        // `within P.Q;`: names in the file are looked up in P.Q and P, so P is loaded.
        if let Some(top) = within.as_deref().and_then(|w| w.split('.').next()) {
            self.top(top);
        }
        ids
    }

    /// Moves the texts read since the last call into `sources`; the texts read after it
    /// take the ids that follow. Called by every method given the source map; a caller
    /// that lets classes be read through `&Library` calls it before and after.
    pub fn sync_sources(&self, sources: &mut SourceMap) {
        self.texts.borrow_mut().flush(sources);
    }

    /// How many files have been read (package files, `package.order`s, single files).
    pub fn files_read(&self) -> usize {
        self.texts.borrow().read
    }

    /// Loads the top-level package `A` if needed, then looks up `A.B.C` (see
    /// [`Library::find_id`]) and reads its file.
    pub fn resolve(&mut self, dotted: &str, sources: &mut SourceMap) -> Option<ClassId> {
        self.sync_sources(sources);
        let id = self.load_class(dotted);
        if let Some(id) = id {
            self.content(id); // its file is read, and in `sources`
        }
        self.sync_sources(sources);
        id
    }

    /// The class `A.B.C` (a leading `.` is allowed), when it has a definition.
    pub fn find(&self, dotted: &str) -> Option<ClassRef<'_>> {
        self.class_ref(self.find_id(dotted)?)
    }

    /// The class `A.B.C`, with or without a definition, reading the files on the way down.
    /// Classes of single files come first (under their `within` name); of the library path
    /// only top-level names already asked for are searched.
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
        let top = (*self.tops.get(parts[0])?.loaded.get()?)?;
        self.descend(top, &parts[1..])
    }

    fn descend(&self, mut id: ClassId, parts: &[&str]) -> Option<ClassId> {
        for part in parts {
            id = self.member(id, part)?;
        }
        Some(id)
    }

    /// The member class `name` of `id`, its own (not inherited).
    pub fn member(&self, id: ClassId, name: &str) -> Option<ClassId> {
        self.content(id);
        self.store.member(id, name)
    }

    pub fn class(&self, id: ClassId) -> &LoadedClass {
        self.store.class(id)
    }

    /// What reading the file of `id` gave; read now when it has not been.
    fn content(&self, id: ClassId) -> &Content {
        if let Some(content) = self.store.content(id) {
            return content;
        }
        let content = self.read(id);
        self.store.set_content(id, content);
        self.store.content(id).expect("content just set")
    }

    /// Reads the file (or directory) of an unread class.
    fn read(&self, id: ClassId) -> Content {
        let (Origin::File { root, .. } | Origin::Dir { root, .. }) = self.class(id).origin else {
            return Content::default();
        };
        let Some(tree) = self.trees[root].as_ref() else {
            return Content::default();
        };
        let mut errors = Vec::new();
        let sink = Sink {
            store: &self.store,
            texts: &self.texts,
            errors: &mut errors,
        };
        let content = Reader { tree, root, sink }.content(id);
        self.errors.borrow_mut().extend(errors);
        content
    }

    /// The definition of a class; `None` when its file did not parse or broke a rule.
    pub fn def(&self, id: ClassId) -> Option<&ClassDef> {
        self.content(id);
        self.store.def(id)
    }

    /// The file that defines a class; `None` when it could not be read.
    pub fn file(&self, id: ClassId) -> Option<FileId> {
        self.content(id).file
    }

    pub fn class_ref(&self, id: ClassId) -> Option<ClassRef<'_>> {
        Some(ClassRef {
            id,
            class: self.class(id),
            file: self.file(id)?,
            def: self.def(id)?,
        })
    }

    /// The member classes of `id`, in order.
    pub fn members(&self, id: ClassId) -> &[ClassId] {
        &self.content(id).members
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

    /// The number of classes known (read, or listed in a directory that was read).
    pub fn len(&self) -> usize {
        self.store.len()
    }

    pub fn is_empty(&self) -> bool {
        self.store.len() == 0
    }

    /// The problems found so far, in the order found.
    pub fn errors(&self) -> Ref<'_, [LibraryError]> {
        Ref::map(self.errors.borrow(), Vec::as_slice)
    }

    /// The problems found so far; the list starts again empty.
    pub fn take_errors(&mut self) -> Vec<LibraryError> {
        std::mem::take(self.errors.get_mut())
    }
}

impl ClassLoader for Library {
    /// A class of a single file or one already read, else the top-level class its name
    /// starts with is added and the name looked up in it.
    fn load_class(&self, qualified: &str) -> Option<ClassId> {
        self.find_id(qualified).or_else(|| {
            let first = qualified.trim_start_matches('.').split('.').next()?;
            self.top(first)?;
            self.find_id(qualified)
        })
    }
}

/// The path of a top-level class (`P/` or `P.mo`) and of the file shown for it.
fn top_rel(name: &str, is_dir: bool) -> (Vec<String>, Vec<String>) {
    match is_dir {
        true => {
            let rel = vec![name.to_string()];
            let shown = child(&rel, "package.mo");
            (rel, shown)
        }
        false => {
            let rel = vec![format!("{name}.mo")];
            (rel.clone(), rel)
        }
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
        assert!(library.find_id("R").is_none(), "R is not asked for yet");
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
