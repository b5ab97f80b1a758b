//! What can go wrong while loading a library: plain data, put into words by
//! `diagnostics::library_diagnostic`.
//!
//! Reads nothing; produced by the loader, one value per problem. Paths are as shown to the
//! user (a disk path, or `<embedded>/...` for the trees built into the binary).

use crate::syntax::SyntaxError;
use crate::syntax::ast::{ClassKind, FileId, Span};

/// Where a library root came from, for the messages about it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RootOrigin {
    /// Given on the command line with `--lib`.
    Lib,
    /// Listed in the `MODELICAPATH` environment variable.
    ModelicaPath,
    /// A tree shipped inside the binary.
    Embedded,
}

/// What a file's `within` clause says.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Within {
    /// No within clause.
    Absent,
    /// `within;`: the top level.
    TopLevel,
    /// `within P.Q;`
    Package(String),
}

/// One problem found while loading. Loading goes on after each.
#[derive(Debug)]
pub enum LibraryError {
    /// A library root directory does not exist or is not a directory.
    MissingRoot { path: String, origin: RootOrigin },
    /// A file or directory exists but cannot be read.
    Unreadable { path: String, reason: String },
    /// A library root holds `package.mo` itself: it is a package, not a directory of them.
    RootIsPackage { path: String, origin: RootOrigin },
    /// A symbolic link leads outside its library root; it was not followed.
    SymlinkOutsideRoot {
        path: String,
        target: String,
        root: String,
    },
    /// A directory link leads back into a directory being loaded; it was not followed.
    SymlinkCycle { path: String, target: String },
    /// A file's `within` clause does not name the package its directory stands for.
    WithinMismatch {
        path: String,
        /// The enclosing package, `None` at the top level.
        expected: Option<String>,
        found: Within,
        /// The within clause, or the class header when there is none.
        span: Span,
    },
    /// A file of a package tree defines no class or several.
    ClassCount {
        path: String,
        expected: String,
        /// The names of the classes found, in order.
        found: Vec<String>,
        /// The second class's name, or the start of the file when there is none.
        span: Span,
    },
    /// The one class of `C.mo` (or `C/package.mo`) is not named `C`.
    ClassNameMismatch {
        path: String,
        expected: String,
        found: String,
        span: Span,
    },
    /// `P/package.mo` defines a class that is not a package.
    NotAPackage {
        path: String,
        name: String,
        kind: ClassKind,
        span: Span,
    },
    /// The same class is defined twice in one package; `used` wins, `ignored` is skipped.
    DuplicateClass {
        /// The full name of the class.
        name: String,
        used: String,
        ignored: String,
    },
    /// A line of `package.order` names nothing in the package.
    OrderEntryMissing {
        package: String,
        name: String,
        span: Span,
    },
    /// A name is listed twice in `package.order`.
    OrderEntryTwice {
        package: String,
        name: String,
        span: Span,
        first: Span,
    },
    /// A file is not UTF-8: located at the first bad byte of its lossy text.
    NotUtf8 { file: FileId, at: usize },
    /// A syntax error in a loaded file.
    Syntax(SyntaxError),
}

impl LibraryError {
    /// The error code: `E02xx`, or the code shared with the driver (`E0001`, not UTF-8) and
    /// the syntax stage (`E01xx`).
    pub fn code(&self) -> &'static str {
        match self {
            LibraryError::MissingRoot { .. } => "E0201",
            LibraryError::Unreadable { .. } => "E0202",
            LibraryError::RootIsPackage { .. } => "E0203",
            LibraryError::SymlinkOutsideRoot { .. } => "E0204",
            LibraryError::SymlinkCycle { .. } => "E0205",
            LibraryError::WithinMismatch { .. } => "E0206",
            LibraryError::ClassCount { .. } => "E0207",
            LibraryError::ClassNameMismatch { .. } => "E0208",
            LibraryError::NotAPackage { .. } => "E0209",
            LibraryError::DuplicateClass { .. } => "E0210",
            LibraryError::OrderEntryMissing { .. } => "E0211",
            LibraryError::OrderEntryTwice { .. } => "E0212",
            LibraryError::NotUtf8 { .. } => "E0001",
            LibraryError::Syntax(e) => e.code(),
        }
    }
}
