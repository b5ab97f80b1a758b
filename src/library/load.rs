//! Loading a package tree: directories, `package.mo`, `package.order` and `C.mo` files.
//!
//! Reads one root through a [`Tree`] (never writes, never runs anything). Produces
//! [`LoadedClass`](super::LoadedClass) entries in the [`Store`], the texts in the
//! [`SourceMap`], and a [`LibraryError`] for every problem; a file that fails is reported and
//! the others load all the same.

use super::check::{Expect, check_within, pick_class};
use super::error::LibraryError;
use super::order::{OrderProblem, arrange, parse_order};
use super::store::{ClassId, Store, component_names};
use super::tree::{RelPath, Tree, child};
use crate::syntax::SourceMap;
use crate::syntax::{self, ast::FileId};

/// Where loaded things go: shared by package trees and single files.
pub(crate) struct Sink<'a> {
    pub store: &'a mut Store,
    pub errors: &'a mut Vec<LibraryError>,
    pub sources: &'a mut SourceMap,
}

impl Sink<'_> {
    /// Adds a file's text to the source map, lossily when it is not UTF-8 (reported).
    /// Returns the file and whether the text was UTF-8.
    pub fn add_text(&mut self, name: String, bytes: &[u8]) -> (FileId, bool) {
        match std::str::from_utf8(bytes) {
            Ok(text) => (self.sources.add(name, text), true),
            Err(e) => {
                let at = e.valid_up_to();
                let file = self
                    .sources
                    .add(name, String::from_utf8_lossy(bytes).into_owned());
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
        match syntax::parse(self.sources.text(file), file) {
            Ok(def) => (file, Some(self.store.add_unit(file, def))),
            Err(errors) => {
                self.errors
                    .extend(errors.into_iter().map(LibraryError::Syntax));
                (file, None)
            }
        }
    }
}

/// A member of a package before it is loaded.
enum Member {
    /// Already in the store: a class written inside `package.mo`.
    Loaded(ClassId),
    /// `C.mo`.
    File,
    /// `C/package.mo`.
    Dir,
}

/// Loads package trees of one root.
pub(crate) struct Loader<'a> {
    pub tree: &'a mut Tree,
    pub sink: Sink<'a>,
}

impl Loader<'_> {
    /// Loads the top-level class `name`: the directory `name/` or the file `name.mo`.
    pub fn load_top(&mut self, name: &str, is_dir: bool) -> Option<ClassId> {
        if is_dir {
            self.load_dir(&[name.to_string()], name, None)
        } else {
            Some(self.load_file(&[format!("{name}.mo")], name, None, false))
        }
    }

    /// Loads the package directory `rel` (named `name`) and everything in it.
    fn load_dir(&mut self, rel: &RelPath, name: &str, parent: Option<ClassId>) -> Option<ClassId> {
        if let Err(e) = self.tree.enter(rel) {
            self.sink.errors.push(e);
            return None;
        }
        let id = self.load_file(&child(rel, "package.mo"), name, parent, true);
        self.load_members(id, rel);
        self.tree.leave();
        Some(id)
    }

    /// Loads one file of the tree as the class `name`; a file that fails gives a class
    /// without a definition, so that what is inside its directory still loads.
    fn load_file(
        &mut self,
        rel: &RelPath,
        name: &str,
        parent: Option<ClassId>,
        package: bool,
    ) -> ClassId {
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
        let within = parent.map(|p| self.sink.store.full_name(p));
        let expect = Expect {
            path: &path,
            within: within.as_deref(),
            name,
            package,
        };
        let index = unit.and_then(|unit| self.check(unit, &expect));
        match (unit, index) {
            (Some(unit), Some(index)) => {
                let store = &mut *self.sink.store;
                store.add_file_class(name, parent, unit, index, path)
            }
            _ => self.sink.store.add_broken(name, parent, file, path),
        }
    }

    /// Applies the rules of [`check`](super::check) to a parsed file.
    fn check(&mut self, unit: u32, expect: &Expect) -> Option<usize> {
        let parsed = &self.sink.store.units[unit as usize];
        let text = self.sink.sources.text(parsed.file);
        let errors = &mut *self.sink.errors;
        errors.extend(check_within(&parsed.def, text, parsed.file, expect));
        pick_class(&parsed.def, parsed.file, expect, errors)
    }

    /// Finds the members of the package `id` in its directory, orders them and loads them.
    fn load_members(&mut self, id: ClassId, rel: &RelPath) {
        let mut members: Vec<(String, Member)> =
            std::mem::take(&mut self.sink.store.class_mut(id).members)
                .into_iter()
                .map(|m| (self.sink.store.class(m).name.clone(), Member::Loaded(m)))
                .collect();
        let package = self.sink.store.full_name(id);
        let found = classes_in(self.tree, rel, &package, self.sink.errors);
        for (name, is_dir) in found {
            let member = if is_dir { Member::Dir } else { Member::File };
            if !self.is_duplicate(id, rel, &members, &name, is_dir) {
                members.push((name, member));
            }
        }
        let members = self.apply_order(id, rel, members);
        let mut loaded = Vec::with_capacity(members.len());
        for (name, member) in members {
            let class = match member {
                Member::Loaded(class) => Some(class),
                Member::File => {
                    Some(self.load_file(&child(rel, &format!("{name}.mo")), &name, Some(id), false))
                }
                Member::Dir => self.load_dir(&child(rel, &name), &name, Some(id)),
            };
            loaded.extend(class);
        }
        self.sink.store.class_mut(id).members = loaded;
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
        let Some(file) = self.add_order_text(&order, &bytes) else {
            return members;
        };
        let listed = parse_order(self.sink.sources.text(file), file);
        let Some(def) = self.sink.store.def(id) else {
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

    /// Adds `package.order` to the source map; `None` (reported) when it is not UTF-8.
    fn add_order_text(&mut self, rel: &RelPath, bytes: &[u8]) -> Option<FileId> {
        let (file, utf8) = self.sink.add_text(self.tree.display(rel), bytes);
        utf8.then_some(file)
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
    fn an_in_memory_tree_loads_in_order_with_its_sub_package() {
        let (mut store, mut errors, mut sources) = (Store::default(), Vec::new(), SourceMap::new());
        let mut tree = tree();
        let mut loader = Loader {
            tree: &mut tree,
            sink: Sink {
                store: &mut store,
                errors: &mut errors,
                sources: &mut sources,
            },
        };
        let p = loader.load_top("P", true).unwrap();
        let names = |id: ClassId| -> Vec<String> {
            let members = &store.class(id).members;
            members
                .iter()
                .map(|&m| store.class(m).name.clone())
                .collect()
        };
        assert_eq!(names(p), ["B", "In", "A"]);
        let b = store.member(p, "B").unwrap();
        assert_eq!(names(b), ["X"]);
        assert_eq!(store.full_name(store.member(b, "X").unwrap()), "P.B.X");
        // `In` is written in package.mo and stored as `In.mo`: package.mo's wins.
        let codes: Vec<&str> = errors.iter().map(LibraryError::code).collect();
        assert_eq!(codes, ["E0210", "E0210"]);
        assert_eq!(
            sources.name(store.class(store.member(p, "In").unwrap()).file.unwrap()),
            "<embedded>/lib/P/package.mo"
        );
    }
}
