//! One library root seen as a tree of files: a directory on disk or an embedded file list.
//!
//! Reads directory listings and file bytes under the root, and nothing else: a symbolic link
//! is followed only when it resolves to a place inside the root ([`Tree::real_dir`] lets the
//! reader refuse a directory link back into an enclosing package). Produces sorted [`Entry`] lists, file contents
//! and [`LibraryError`]s for what cannot be read. Never writes, never runs anything.

use std::borrow::Cow;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use super::error::{LibraryError, RootOrigin};
use super::path::{Root, RootSource};

/// A path inside a root, one component a step.
pub(crate) type RelPath = [String];

/// One name in a directory.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Entry {
    pub name: String,
    pub is_dir: bool,
}

/// An opened root.
#[derive(Debug)]
pub(crate) struct Tree {
    source: RootSource,
    pub origin: RootOrigin,
    /// The root directory with links resolved (disk roots only).
    canonical: PathBuf,
}

/// `rel` with `name` appended.
pub(crate) fn child(rel: &RelPath, name: &str) -> Vec<String> {
    let mut path = rel.to_vec();
    path.push(name.to_string());
    path
}

/// Could this name matter to a package tree? Dot files never do, nor names with a dot other
/// than `*.mo` and `package.order` (a package directory's name is an identifier), nor names
/// with white space (such as the versioned `Modelica 4.0.0/`, not supported yet).
fn relevant(name: &str) -> bool {
    !name.starts_with('.')
        && !name.contains(char::is_whitespace)
        && (name.ends_with(".mo") || name == "package.order" || !name.contains('.'))
}

impl Tree {
    /// Opens a root; a disk root must be an existing directory.
    pub fn open(root: &Root) -> Result<Tree, LibraryError> {
        let canonical = match &root.source {
            RootSource::Dir(dir) => open_dir(dir, root.origin)?,
            RootSource::Embedded { .. } => PathBuf::new(),
        };
        Ok(Tree {
            source: root.source.clone(),
            origin: root.origin,
            canonical,
        })
    }

    /// The path as shown to people: a disk path, or `<embedded>/dir/...`.
    pub fn display(&self, rel: &RelPath) -> String {
        match &self.source {
            RootSource::Dir(dir) => disk_path(dir, rel).display().to_string(),
            RootSource::Embedded { dir, .. } => {
                let mut shown = format!("<embedded>/{dir}");
                for part in rel {
                    shown.push('/');
                    shown.push_str(part);
                }
                shown
            }
        }
    }

    /// The entries of a directory that may matter to a package tree, sorted by name.
    /// Problems (an unreadable directory, a link leaving the root) join `errors`.
    pub fn list(&self, rel: &RelPath, errors: &mut Vec<LibraryError>) -> Vec<Entry> {
        let mut entries = match &self.source {
            RootSource::Dir(dir) => self.list_disk(&disk_path(dir, rel), errors),
            RootSource::Embedded { files, dir } => list_embedded(files, &embedded_path(dir, rel)),
        };
        entries.retain(|e| relevant(&e.name));
        entries.sort();
        entries.dedup();
        entries
    }

    /// True when `rel` is a file (a link to one inside the root counts).
    pub fn is_file(&self, rel: &RelPath) -> bool {
        match &self.source {
            RootSource::Dir(dir) => disk_path(dir, rel).is_file(),
            RootSource::Embedded { files, dir } => {
                let path = embedded_path(dir, rel);
                files.iter().any(|(p, _)| *p == path)
            }
        }
    }

    /// The bytes of a file.
    pub fn read(&self, rel: &RelPath) -> Result<Cow<'static, [u8]>, LibraryError> {
        let unreadable = |reason: String| LibraryError::Unreadable {
            path: self.display(rel),
            reason,
        };
        match &self.source {
            RootSource::Dir(dir) => fs::read(disk_path(dir, rel))
                .map(Cow::Owned)
                .map_err(|e| unreadable(e.to_string())),
            RootSource::Embedded { files, dir } => {
                let path = embedded_path(dir, rel);
                let found = files.iter().find(|(p, _)| *p == path);
                found
                    .map(|(_, text)| Cow::Borrowed(text.as_bytes()))
                    .ok_or_else(|| unreadable("not in the embedded tree".into()))
            }
        }
    }

    /// A directory with links resolved, to tell a link cycle (disk roots only; `None` for
    /// an embedded tree).
    pub fn real_dir(&self, rel: &RelPath) -> Result<Option<PathBuf>, LibraryError> {
        let RootSource::Dir(dir) = &self.source else {
            return Ok(None);
        };
        let path = disk_path(dir, rel);
        fs::canonicalize(&path)
            .map(Some)
            .map_err(|e| LibraryError::Unreadable {
                path: path.display().to_string(),
                reason: e.to_string(),
            })
    }

    fn list_disk(&self, dir: &Path, errors: &mut Vec<LibraryError>) -> Vec<Entry> {
        let unreadable = |e: io::Error| LibraryError::Unreadable {
            path: dir.display().to_string(),
            reason: e.to_string(),
        };
        let read = match fs::read_dir(dir) {
            Ok(read) => read,
            Err(e) => {
                errors.push(unreadable(e));
                return Vec::new();
            }
        };
        let mut entries = Vec::new();
        for entry in read {
            let entry = match entry {
                Ok(entry) => entry,
                Err(e) => {
                    errors.push(unreadable(e));
                    continue;
                }
            };
            // A name that is not UTF-8 cannot name a Modelica class.
            let Ok(name) = entry.file_name().into_string() else {
                continue;
            };
            if relevant(&name)
                && let Some(is_dir) = self.disk_kind(&entry.path(), errors)
            {
                entries.push(Entry { name, is_dir });
            }
        }
        entries
    }

    /// Directory (`true`) or file, following a link only when it stays inside the root.
    fn disk_kind(&self, path: &Path, errors: &mut Vec<LibraryError>) -> Option<bool> {
        let meta = fs::symlink_metadata(path).ok()?;
        if !meta.file_type().is_symlink() {
            return Some(meta.is_dir());
        }
        let Ok(target) = fs::canonicalize(path) else {
            return None; // a dangling link names nothing
        };
        if !target.starts_with(&self.canonical) {
            errors.push(LibraryError::SymlinkOutsideRoot {
                path: path.display().to_string(),
                target: target.display().to_string(),
                root: self.canonical.display().to_string(),
            });
            return None;
        }
        Some(target.is_dir())
    }
}

/// Checks a disk root and resolves its links.
fn open_dir(dir: &Path, origin: RootOrigin) -> Result<PathBuf, LibraryError> {
    let missing = || LibraryError::MissingRoot {
        path: dir.display().to_string(),
        origin,
    };
    match fs::metadata(dir) {
        Ok(meta) if meta.is_dir() => {}
        Ok(_) => return Err(missing()),
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Err(missing()),
        Err(e) => {
            return Err(LibraryError::Unreadable {
                path: dir.display().to_string(),
                reason: e.to_string(),
            });
        }
    }
    fs::canonicalize(dir).map_err(|e| LibraryError::Unreadable {
        path: dir.display().to_string(),
        reason: e.to_string(),
    })
}

fn disk_path(dir: &Path, rel: &RelPath) -> PathBuf {
    rel.iter().fold(dir.to_path_buf(), |p, part| p.join(part))
}

fn embedded_path(dir: &str, rel: &RelPath) -> String {
    std::iter::once(dir)
        .chain(rel.iter().map(String::as_str))
        .collect::<Vec<_>>()
        .join("/")
}

/// The names directly under `dir` in a `/`-separated file list.
fn list_embedded(files: &[(&str, &str)], dir: &str) -> Vec<Entry> {
    let prefix = format!("{dir}/");
    let names = files.iter().filter_map(|(p, _)| p.strip_prefix(&prefix));
    names
        .map(|rest| match rest.split_once('/') {
            Some((name, _)) => Entry {
                name: name.to_string(),
                is_dir: true,
            },
            None => Entry {
                name: rest.to_string(),
                is_dir: false,
            },
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::library::path::LibraryPath;

    static FILES: &[(&str, &str)] = &[
        ("lib/A/package.mo", "within;\npackage A end A;"),
        ("lib/A/B.mo", "within A; model B end B;"),
        ("lib/A/Sub/package.mo", "within A; package Sub end Sub;"),
        ("lib/A/.hidden.mo", ""),
        ("lib/A/notes.txt", ""),
        ("other/X.mo", ""),
    ];

    fn tree() -> Tree {
        let mut path = LibraryPath::empty();
        path.push_files(FILES, "lib");
        Tree::open(&path.roots[0]).unwrap()
    }

    #[test]
    fn embedded_listing_is_sorted_relevant_and_limited_to_its_directory() {
        let mut errors = Vec::new();
        let top = tree().list(&[], &mut errors);
        assert_eq!(
            top,
            [Entry {
                name: "A".into(),
                is_dir: true
            }]
        );
        let names: Vec<(String, bool)> = tree()
            .list(&["A".to_string()], &mut errors)
            .into_iter()
            .map(|e| (e.name, e.is_dir))
            .collect();
        let expected = [("B.mo", false), ("Sub", true), ("package.mo", false)];
        let expected: Vec<(String, bool)> =
            expected.iter().map(|(n, d)| (n.to_string(), *d)).collect();
        assert_eq!(names, expected);
        assert!(errors.is_empty());
    }

    #[test]
    fn embedded_files_read_and_display_with_the_embedded_prefix() {
        let t = tree();
        let rel = ["A".to_string(), "B.mo".to_string()];
        assert!(t.is_file(&rel));
        assert!(!t.is_file(&["A".to_string()]));
        assert_eq!(&*t.read(&rel).unwrap(), b"within A; model B end B;");
        assert_eq!(t.display(&rel), "<embedded>/lib/A/B.mo");
        let missing = t.read(&["Nope.mo".to_string()]).unwrap_err();
        assert!(
            matches!(missing, LibraryError::Unreadable { path, .. } if path == "<embedded>/lib/Nope.mo")
        );
    }

    #[test]
    fn a_missing_disk_root_is_an_error_with_its_path() {
        let mut path = LibraryPath::empty();
        path.push_dir("no/such/dir".into(), RootOrigin::Lib);
        let Err(e) = Tree::open(&path.roots[0]) else {
            panic!("opened a missing directory");
        };
        assert!(
            matches!(e, LibraryError::MissingRoot { path, origin: RootOrigin::Lib } if path == "no/such/dir")
        );
    }

    #[test]
    fn relevant_names() {
        assert!(relevant("C.mo") && relevant("package.order") && relevant("Sub"));
        assert!(!relevant(".git") && !relevant("README.md") && !relevant(".C.mo"));
        assert!(!relevant("Modelica 4.0.0") && !relevant("Modelica 4.0.0.mo"));
    }
}
