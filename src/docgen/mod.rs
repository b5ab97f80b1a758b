//! Library documentation: `hydrosim doc PACKAGE` writes Markdown for a package tree from
//! its classes' description strings and `Documentation(info = ...)` annotations, with every
//! class's parameters (type, unit, default, description) and connectors, and reports what is
//! missing (`--check`).
//!
//! Reads a loaded [`Library`] (the `--lib` roots and the embedded library); produces a
//! [`LibraryDoc`], its Markdown text and its [`Problem`]s. Writes a file only in [`cli`], when
//! asked to. `model` reads one class (`equations` prints its equations), `inherit` adds what its `extends` give, `units`
//! follows type definitions to units, `html` turns the documentation HTML into Markdown,
//! `render` lays out the text and `check` judges each class.

mod check;
pub mod cli;
mod equations;
mod html;
mod inherit;
mod model;
mod render;
mod units;

pub use check::Problem;
pub use html::to_markdown;
pub use model::{ClassDoc, Member};
pub use units::Unit;

use crate::diagnostics;
use crate::diagnostics::Report;
use crate::library::{ClassId, Library, LibraryPath};
use crate::pipeline::LibraryOptions;
use crate::syntax::ast::ClassKind;

/// A package and the classes directly in it (packages inside it come as their own entry).
#[derive(Clone, Debug)]
pub struct PackageDoc {
    pub doc: ClassDoc,
    pub classes: Vec<ClassDoc>,
}

impl PackageDoc {
    /// (components, other classes): components are the models and blocks that are not
    /// partial.
    pub fn counts(&self) -> (usize, usize) {
        let components = self
            .classes
            .iter()
            .filter(|c| !c.partial && c.short.is_none())
            .filter(|c| matches!(c.class_kind, ClassKind::Model | ClassKind::Block))
            .count();
        (components, self.classes.len() - components)
    }
}

/// The documentation of a package tree: the root package first, then every package inside
/// it in library order.
#[derive(Clone, Debug)]
pub struct LibraryDoc {
    pub packages: Vec<PackageDoc>,
}

impl LibraryDoc {
    /// The Markdown text (see `render`).
    pub fn markdown(&self) -> String {
        render::markdown(self)
    }

    /// Everything missing, package by package in library order.
    pub fn problems(&self) -> Vec<Problem> {
        let mut out = Vec::new();
        for package in &self.packages {
            out.extend(check::problems(&package.doc));
            for class in &package.classes {
                out.extend(check::problems(class));
            }
        }
        out
    }
}

/// Documents the package `root` of a loaded library and every package inside it.
pub fn document(library: &Library, root: ClassId) -> Option<LibraryDoc> {
    let mut packages = Vec::new();
    collect(library, root, &mut packages);
    (!packages.is_empty()).then_some(LibraryDoc { packages })
}

fn collect(library: &Library, package: ClassId, out: &mut Vec<PackageDoc>) {
    let Some(doc) = model::class_doc(library, package) else {
        return;
    };
    let index = out.len();
    out.push(PackageDoc {
        doc,
        classes: Vec::new(),
    });
    for &member in library.members(package) {
        let Some(mut class) = model::class_doc(library, member) else {
            continue;
        };
        if class.class_kind == ClassKind::Package {
            collect(library, member, out);
            continue;
        }
        inherit::add_inherited(library, &mut class);
        out[index].classes.push(class);
    }
}

/// Loads the package `name` from the library path of `options` and documents it; the
/// rendered errors when it cannot be loaded or is not a package.
pub fn document_named(name: &str, options: &LibraryOptions) -> Result<LibraryDoc, String> {
    let mut report = Report::new();
    let mut library = Library::new(LibraryPath::new(
        &options.lib_dirs,
        options.modelicapath.as_deref(),
    ));
    let root = library.resolve(name, &mut report.sources);
    if let Some(root) = root {
        library.load_within(root, &mut report.sources); // its files' problems come first
    }
    let errors = library.take_errors();
    report
        .diagnostics
        .extend(errors.iter().map(diagnostics::library_diagnostic));
    if report.has_errors() {
        return Err(report.render());
    }
    let Some(root) = root else {
        return Err(format!("no class `{name}` on the library path"));
    };
    if library.def(root).map(|d| d.kind) != Some(ClassKind::Package) {
        return Err(format!("`{name}` is not a package"));
    }
    document(&library, root).ok_or_else(|| format!("`{name}` has no definition"))
}
