//! Reading a package tree one class at a time: directories, `package.mo`, `package.order`
//! and `C.mo` files.
//!
//! Reads one root through a [`Tree`] (never writes, never runs anything) when a class's
//! content is first asked for: a file class's file, or a package directory's `package.mo`,
//! listing and `package.order`, its members left unread ([`Origin::File`], [`Origin::Dir`]).
//! Produces [`Content`] and new entries in the [`Store`], the texts in [`Texts`] (moved into
//! the caller's `SourceMap` later), and a [`LibraryError`] for every problem; a file that
//! fails is reported and the others load all the same.

use std::cell::RefCell;

use super::check::{Expect, check_within, pick_class};
use super::error::LibraryError;
use super::order::{OrderProblem, arrange, parse_order};
use super::store::{ClassId, Content, Origin, Store, component_names};
use super::tree::{RelPath, Tree, child};
use crate::syntax::SourceMap;
use crate::syntax::{self, ast::FileId};

/// Texts read since the caller's `SourceMap` last took them; their ids continue its own.
#[derive(Debug, Default)]
pub(crate) struct Texts {
    /// The id of the first pending text.
    base: FileId,
    pending: Vec<(String, String)>,
    /// How many files were read in all.
    pub read: usize,
}

impl Texts {
    fn add(&mut self, name: String, text: String) -> FileId {
        self.pending.push((name, text));
        self.read += 1;
        self.base + (self.pending.len() - 1) as FileId
    }

    /// A text read since the last [`Texts::flush`].
    fn text(&self, file: FileId) -> &str {
        &self.pending[(file - self.base) as usize].1
    }

    /// Moves the pending texts into `sources`; the next ones continue its ids.
    pub fn flush(&mut self, sources: &mut SourceMap) {
        for (name, text) in self.pending.drain(..) {
            let id = sources.add(name, text);
            debug_assert_eq!(
                id, self.base,
                "the source map grew while texts were pending"
            );
            self.base += 1;
        }
        self.base = sources.len() as FileId;
    }
}

/// Where read things go: shared by package trees and single files.
pub(crate) struct Sink<'a> {
    pub store: &'a Store,
    pub texts: &'a RefCell<Texts>,
    pub errors: &'a mut Vec<LibraryError>,
}

impl Sink<'_> {
    /// Adds a file's text, lossily when it is not UTF-8 (reported). Returns the file and
    /// whether the text was UTF-8.
    pub fn add_text(&mut self, name: String, bytes: &[u8]) -> (FileId, bool) {
        match std::str::from_utf8(bytes) {
            Ok(text) => (self.texts.borrow_mut().add(name, text.to_string()), true),
            Err(e) => {
                let at = e.valid_up_to();
                let text = String::from_utf8_lossy(bytes).into_owned();
                let file = self.texts.borrow_mut().add(name, text);
                self.errors.push(LibraryError::NotUtf8 { file, at });
                (file, false)
            }
        }
    }

    /// Adds a file's text and parses it. Returns the file and, when it parsed, its unit in
    /// the store.
    pub fn parse(&mut self, name: String, bytes: &[u8]) -> (FileId, Option<u32>) {
        let (file, utf8) = self.add_text(name, bytes);
        if !utf8 {
            return (file, None);
        }
        let parsed = syntax::parse(self.texts.borrow().text(file), file);
        match parsed {
            Ok(def) => (file, Some(self.store.add_unit(file, def))),
            Err(errors) => {
                self.errors
                    .extend(errors.into_iter().map(LibraryError::Syntax));
                (file, None)
            }
        }
    }
}

/// A member of a package before it is added.
enum Member {
    /// Already in the store: a class written inside `package.mo`.
    Loaded(ClassId),
    /// `C.mo`.
    File,
    /// `C/package.mo`.
    Dir,
}

/// Reads the classes of one root.
pub(crate) struct Reader<'a> {
    pub tree: &'a Tree,
    pub root: usize,
    pub sink: Sink<'a>,
}

impl Reader<'_> {
    /// The content of class `id`, read as its origin says.
    pub fn content(&mut self, id: ClassId) -> Content {
        match &self.sink.store.class(id).origin {
            Origin::Written => Content::default(),
            Origin::File { rel, .. } => self.file_content(id, &rel.clone(), false),
            Origin::Dir { rel, .. } => self.dir_content(id, &rel.clone()),
        }
    }

    /// A package directory: its `package.mo`, then its members in order, each added unread.
    fn dir_content(&mut self, id: ClassId, rel: &RelPath) -> Content {
        let mut content = self.file_content(id, &child(rel, "package.mo"), true);
        content.members = self.members(id, rel, &content);
        content
    }

    /// Reads one file of the tree as the class `id`; a file that fails gives no definition,
    /// so that what is inside its directory still loads.
    fn file_content(&mut self, id: ClassId, rel: &RelPath, package: bool) -> Content {
        let store = self.sink.store;
        let class = store.class(id);
        let path = self.tree.display(rel);
        let (file, unit) = match self.tree.read(rel) {
            Ok(bytes) => {
                let (file, unit) = self.sink.parse(path.clone(), &bytes);
                (Some(file), unit)
            }
            Err(e) => {
                self.sink.errors.push(e);
                (None, None)
            }
        };
        let within = class.parent.map(|p| store.full_name(p));
        let expect = Expect {
            path: &path,
            within: within.as_deref(),
            name: &class.name,
            package,
        };
        let index = unit.and_then(|unit| self.check(unit, &expect));
        match (unit, index) {
            (Some(unit), Some(index)) => store.file_class(id, unit, index),
            _ => Content {
                file,
                ..Content::default()
            },
        }
    }

    /// Applies the rules of [`check`](super::check) to a parsed file.
    fn check(&mut self, unit: u32, expect: &Expect) -> Option<usize> {
        let parsed = self.sink.store.unit(unit);
        let texts = self.sink.texts.borrow();
        let errors = &mut *self.sink.errors;
        errors.extend(check_within(
            &parsed.def,
            texts.text(parsed.file),
            parsed.file,
            expect,
        ));
        pick_class(&parsed.def, parsed.file, expect, errors)
    }

    /// Finds the members of the package `id` in its directory and orders them; the classes
    /// of files and directories are added unread.
    fn members(&mut self, id: ClassId, rel: &RelPath, content: &Content) -> Vec<ClassId> {
        let store = self.sink.store;
        let mut members: Vec<(String, Member)> = content
            .members
            .iter()
            .map(|&m| (store.class(m).name.clone(), Member::Loaded(m)))
            .collect();
        let package = store.full_name(id);
        let found = classes_in(self.tree, rel, &package, self.sink.errors);
        for (name, is_dir) in found {
            let member = if is_dir { Member::Dir } else { Member::File };
            if !self.is_duplicate(id, rel, &members, &name, is_dir) {
                members.push((name, member));
            }
        }
        let members = self.apply_order(id, rel, content, members);
        let mut added = Vec::with_capacity(members.len());
        for (name, member) in members {
            added.extend(match member {
                Member::Loaded(class) => Some(class),
                Member::File => Some(self.add_file(id, rel, &name)),
                Member::Dir => self.add_dir(id, rel, &name),
            });
        }
        added
    }

    /// Adds `C.mo` of the directory `rel` (of package `parent`), unread.
    fn add_file(&self, parent: ClassId, rel: &RelPath, name: &str) -> ClassId {
        let rel = child(rel, &format!("{name}.mo"));
        let path = self.tree.display(&rel);
        let root = self.root;
        let origin = Origin::File { root, rel };
        self.sink.store.add(name, Some(parent), path, origin)
    }

    /// Adds `C/` of the directory `rel` (of package `parent`), unread; `None` (reported)
    /// when a link makes it one of the packages it is inside.
    fn add_dir(&mut self, parent: ClassId, rel: &RelPath, name: &str) -> Option<ClassId> {
        let rel = child(rel, name);
        let real = match self.tree.real_dir(&rel) {
            Ok(real) => real,
            Err(e) => {
                self.sink.errors.push(e);
                return None;
            }
        };
        let store = self.sink.store;
        if let Some(real) = &real {
            let mut at = Some(parent);
            while let Some(c) = at {
                if let Origin::Dir { real: Some(r), .. } = &store.class(c).origin
                    && r == real
                {
                    self.sink.errors.push(LibraryError::SymlinkCycle {
                        path: self.tree.display(&rel),
                        target: real.display().to_string(),
                    });
                    return None;
                }
                at = store.class(c).parent;
            }
        }
        let path = self.tree.display(&child(&rel, "package.mo"));
        let root = self.root;
        Some(store.add(name, Some(parent), path, Origin::Dir { root, rel, real }))
    }

    /// True (and reported) when `name` is already a class written inside `package.mo`.
    fn is_duplicate(
        &mut self,
        id: ClassId,
        rel: &RelPath,
        members: &[(String, Member)],
        name: &str,
        is_dir: bool,
    ) -> bool {
        let Some((_, Member::Loaded(_))) = members.iter().find(|(n, _)| n == name) else {
            return false;
        };
        let ignored = match is_dir {
            true => child(&child(rel, name), "package.mo"),
            false => child(rel, &format!("{name}.mo")),
        };
        self.sink.errors.push(LibraryError::DuplicateClass {
            name: qualified(&self.sink.store.full_name(id), name),
            used: self.tree.display(&child(rel, "package.mo")),
            ignored: self.tree.display(&ignored),
        });
        true
    }

    /// Orders members by `package.order` when the directory has one.
    fn apply_order(
        &mut self,
        id: ClassId,
        rel: &RelPath,
        content: &Content,
        members: Vec<(String, Member)>,
    ) -> Vec<(String, Member)> {
        let order = child(rel, "package.order");
        if !self.tree.is_file(&order) {
            return members;
        }
        let bytes = match self.tree.read(&order) {
            Ok(bytes) => bytes,
            Err(e) => {
                self.sink.errors.push(e);
                return members;
            }
        };
        let (file, utf8) = self.sink.add_text(self.tree.display(&order), &bytes);
        if !utf8 {
            return members;
        }
        let listed = parse_order(self.sink.texts.borrow().text(file), file);
        let Some(def) = self.sink.store.def_of(content) else {
            // package.mo did not load: its classes and constants are unknown, so a line
            // naming nothing cannot be told from one naming them.
            return arrange(&listed, members, &[]).0;
        };
        let constants = component_names(def);
        let (ordered, problems) = arrange(&listed, members, &constants);
        let package = self.sink.store.full_name(id);
        for problem in problems {
            self.sink.errors.push(order_error(&package, problem));
        }
        ordered
    }
}

fn order_error(package: &str, problem: OrderProblem) -> LibraryError {
    match problem {
        OrderProblem::Missing(entry) => LibraryError::OrderEntryMissing {
            package: package.to_string(),
            name: entry.name,
            span: entry.span,
        },
        OrderProblem::Twice(entry, first) => LibraryError::OrderEntryTwice {
            package: package.to_string(),
            name: entry.name,
            span: entry.span,
            first,
        },
    }
}

/// The classes stored in a directory: `C` for each `C.mo` and each `C/package.mo`, sorted,
/// with `true` for a directory. When both exist the directory is used and the pair
/// reported; `package` (the directory's full name, empty at the top) names the class.
pub(crate) fn classes_in(
    tree: &Tree,
    rel: &RelPath,
    package: &str,
    errors: &mut Vec<LibraryError>,
) -> Vec<(String, bool)> {
    let mut found: Vec<(String, bool)> = Vec::new();
    for entry in tree.list(rel, errors) {
        if entry.is_dir {
            if tree.is_file(&child(&child(rel, &entry.name), "package.mo")) {
                found.push((entry.name, true));
            }
        } else if let Some(stem) = entry.name.strip_suffix(".mo")
            && stem != "package"
        {
            found.push((stem.to_string(), false));
        }
    }
    // Directories first among equal names; `dedup_by` keeps the first and passes the later.
    found.sort_by(|a, b| (&a.0, !a.1).cmp(&(&b.0, !b.1)));
    found.dedup_by(|file, dir| {
        let both = file.0 == dir.0;
        if both {
            errors.push(LibraryError::DuplicateClass {
                name: qualified(package, &dir.0),
                used: tree.display(&child(&child(rel, &dir.0), "package.mo")),
                ignored: tree.display(&child(rel, &format!("{}.mo", file.0))),
            });
        }
        both
    });
    found
}

/// `P.C`, or `C` at the top level.
pub(crate) fn qualified(package: &str, name: &str) -> String {
    if package.is_empty() {
        name.to_string()
    } else {
        format!("{package}.{name}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::library::path::LibraryPath;

    static FILES: &[(&str, &str)] = &[
        (
            "lib/P/package.mo",
            "within;\npackage P\n  constant Real k = 1;\n  model In end In;\nend P;",
        ),
        ("lib/P/package.order", "B\nk\nIn\n"),
        ("lib/P/A.mo", "within P; model A end A;"),
        ("lib/P/B.mo", "within P; model B end B;"),
        ("lib/P/B/package.mo", "within P; package B end B;"),
        ("lib/P/B/X.mo", "within P.B; model X end X;"),
        ("lib/P/In.mo", "within P; model In end In;"),
        ("lib/Q.mo", "within; package Q end Q;"),
    ];

    fn tree() -> Tree {
        let mut path = LibraryPath::empty();
        path.push_files(FILES, "lib");
        Tree::open(&path.roots[0]).unwrap()
    }

    #[test]
    fn a_directory_wins_over_a_file_of_the_same_name_and_both_are_named() {
        let mut errors = Vec::new();
        let found = classes_in(&tree(), &["P".to_string()], "P", &mut errors);
        let expected = [("A", false), ("B", true), ("In", false)];
        let expected: Vec<(String, bool)> =
            expected.iter().map(|(n, d)| (n.to_string(), *d)).collect();
        assert_eq!(found, expected);
        let [
            LibraryError::DuplicateClass {
                name,
                used,
                ignored,
            },
        ] = errors.as_slice()
        else {
            panic!("{errors:?}");
        };
        assert_eq!(name, "P.B");
        assert_eq!(used, "<embedded>/lib/P/B/package.mo");
        assert_eq!(ignored, "<embedded>/lib/P/B.mo");
        let top = classes_in(&tree(), &[], "", &mut Vec::new());
        assert_eq!(top, [("P".to_string(), true), ("Q".to_string(), false)]);
    }

    #[test]
    fn an_in_memory_tree_reads_in_order_and_a_sub_package_only_when_asked() {
        let (store, texts, mut errors) = (Store::default(), RefCell::default(), Vec::new());
        let tree = tree();
        let mut reader = Reader {
            tree: &tree,
            root: 0,
            sink: Sink {
                store: &store,
                texts: &texts,
                errors: &mut errors,
            },
        };
        let rel = vec!["P".to_string()];
        let origin = Origin::Dir {
            root: 0,
            rel,
            real: None,
        };
        let p = store.add("P", None, "P/package.mo".into(), origin);
        store.set_content(p, reader.content(p));
        let names = |id: ClassId| -> Vec<String> {
            let members = store.members(id).iter();
            members.map(|&m| store.class(m).name.clone()).collect()
        };
        assert_eq!(names(p), ["B", "In", "A"]);
        let b = store.member(p, "B").unwrap();
        assert!(store.content(b).is_none(), "B is read when it is used");
        assert_eq!(texts.borrow().read, 2, "P/package.mo and P/package.order");
        store.set_content(b, reader.content(b));
        assert_eq!(names(b), ["X"]);
        assert_eq!(store.full_name(store.member(b, "X").unwrap()), "P.B.X");
        assert_eq!(texts.borrow().read, 3);
        // `In` is written in package.mo and stored as `In.mo`: package.mo's wins.
        let codes: Vec<&str> = errors.iter().map(LibraryError::code).collect();
        assert_eq!(codes, ["E0210", "E0210"]);
        let mut sources = SourceMap::new();
        texts.borrow_mut().flush(&mut sources);
        let inner = store.content(store.member(p, "In").unwrap()).unwrap();
        assert_eq!(
            sources.name(inner.file.unwrap()),
            "<embedded>/lib/P/package.mo"
        );
    }
}
