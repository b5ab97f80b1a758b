//! The library path: the ordered roots where top-level packages are looked up.
//!
//! Reads the `--lib` directories and the value of `MODELICAPATH` as given by the caller (it
//! never reads the process environment itself). Produces a [`LibraryPath`]: explicit roots
//! first, then `MODELICAPATH`, then the trees embedded in the binary. The first root that
//! holds a top-level name wins.

use std::ffi::OsStr;
use std::path::PathBuf;

use super::embedded;
pub use super::error::RootOrigin;

/// Where one root's files are.
#[derive(Clone, Debug)]
pub enum RootSource {
    /// A directory on disk.
    Dir(PathBuf),
    /// A directory of an embedded file list: the files whose path starts with `dir/`.
    Embedded {
        files: &'static [(&'static str, &'static str)],
        dir: &'static str,
    },
}

/// One directory holding top-level packages, as `Name/package.mo` or `Name.mo`.
#[derive(Clone, Debug)]
pub struct Root {
    pub source: RootSource,
    pub origin: RootOrigin,
}

/// The roots in the order they are searched.
#[derive(Clone, Debug, Default)]
pub struct LibraryPath {
    pub roots: Vec<Root>,
}

/// The embedded trees, in search order.
pub const EMBEDDED_TREES: [&str; 2] = ["stdlib", "models"];

impl LibraryPath {
    /// A path with no roots at all.
    pub fn empty() -> LibraryPath {
        LibraryPath::default()
    }

    /// The standard path: `lib_dirs` (from `--lib`), then the entries of `modelicapath` (the
    /// value of `MODELICAPATH`, `:`-separated on Unix, `;` on Windows; empty entries are
    /// skipped), then the embedded `stdlib/` and `models/` trees.
    pub fn new(lib_dirs: &[PathBuf], modelicapath: Option<&OsStr>) -> LibraryPath {
        let mut path = LibraryPath::empty();
        for dir in lib_dirs {
            path.push_dir(dir.clone(), RootOrigin::Lib);
        }
        for dir in modelicapath.into_iter().flat_map(std::env::split_paths) {
            if !dir.as_os_str().is_empty() {
                path.push_dir(dir, RootOrigin::ModelicaPath);
            }
        }
        path.push_embedded();
        path
    }

    /// Only the embedded trees: what an installed binary finds from any folder.
    pub fn embedded_only() -> LibraryPath {
        let mut path = LibraryPath::empty();
        path.push_embedded();
        path
    }

    pub fn push_dir(&mut self, dir: PathBuf, origin: RootOrigin) {
        self.roots.push(Root {
            source: RootSource::Dir(dir),
            origin,
        });
    }

    /// Appends the embedded `stdlib/` and `models/` trees.
    pub fn push_embedded(&mut self) {
        for dir in EMBEDDED_TREES {
            self.push_files(embedded::files(), dir);
        }
    }

    /// Appends a root made of an in-memory file list (paths `/`-separated): the files under
    /// `dir/`. The embedded trees are such lists; tests can make their own.
    pub fn push_files(
        &mut self,
        files: &'static [(&'static str, &'static str)],
        dir: &'static str,
    ) {
        self.roots.push(Root {
            source: RootSource::Embedded { files, dir },
            origin: RootOrigin::Embedded,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dirs(path: &LibraryPath) -> Vec<(String, RootOrigin)> {
        path.roots
            .iter()
            .map(|r| match &r.source {
                RootSource::Dir(d) => (d.display().to_string(), r.origin),
                RootSource::Embedded { dir, .. } => (format!("<{dir}>"), r.origin),
            })
            .collect()
    }

    #[test]
    fn explicit_roots_come_first_then_modelicapath_then_embedded() {
        let path = LibraryPath::new(&[PathBuf::from("a"), PathBuf::from("b")], None);
        let got = dirs(&path);
        assert_eq!(got[0], ("a".into(), RootOrigin::Lib));
        assert_eq!(got[1], ("b".into(), RootOrigin::Lib));
        assert_eq!(got[2], ("<stdlib>".into(), RootOrigin::Embedded));
        assert_eq!(got[3], ("<models>".into(), RootOrigin::Embedded));
        assert_eq!(got.len(), 4);
    }

    #[cfg(unix)]
    #[test]
    fn modelicapath_is_split_on_colons_and_empty_entries_are_skipped() {
        let path = LibraryPath::new(&[PathBuf::from("lib")], Some(OsStr::new("x::/y/z:")));
        let got = dirs(&path);
        let names: Vec<&str> = got.iter().map(|(d, _)| d.as_str()).collect();
        assert_eq!(names, ["lib", "x", "/y/z", "<stdlib>", "<models>"]);
        assert_eq!(got[1].1, RootOrigin::ModelicaPath);
        assert_eq!(got[2].1, RootOrigin::ModelicaPath);
    }

    #[test]
    fn empty_has_no_roots_and_embedded_only_has_the_two_trees() {
        assert!(LibraryPath::empty().roots.is_empty());
        let names: Vec<String> = dirs(&LibraryPath::embedded_only())
            .into_iter()
            .map(|(d, _)| d)
            .collect();
        assert_eq!(names, ["<stdlib>", "<models>"]);
    }
}
