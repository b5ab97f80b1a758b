//! The imports of a flat function's own definition (spec 13.2): reads the `import`
//! clauses of its class and writes the full names a call's name may stand for through
//! them (`asinh` for `Modelica.Math.asinh` after `import Modelica.Math.asinh;`), for the
//! run-time lookup of callees (`call::resolve_function`). Changes nothing.

use crate::syntax::ast::{ClassDef, ElementKind, ImportKind, Name, Section};

/// The full names `name` (dotted, as called) stands for through the imports of `def`, in
/// the order the clauses are written.
pub fn through_imports(def: &ClassDef, name: &str) -> Vec<String> {
    let Some(c) = def.composition() else {
        return Vec::new();
    };
    let (first, rest) = match name.split_once('.') {
        Some((first, rest)) => (first, format!(".{rest}")),
        None => (name, String::new()),
    };
    let sections = c.sections.iter().filter_map(|s| match s {
        Section::Public(list) | Section::Protected(list) => Some(list),
        _ => None,
    });
    let imports = (c.elements.iter().chain(sections.flatten())).filter_map(|e| match &e.kind {
        ElementKind::Import(i) => Some(&i.kind),
        _ => None,
    });
    imports
        .filter_map(|kind| imported(kind, first).map(|full| format!("{full}{rest}")))
        .collect()
}

/// The full name `first` stands for through one import clause, if it names it.
fn imported(kind: &ImportKind, first: &str) -> Option<String> {
    match kind {
        ImportKind::Renaming { alias, name } if alias.name == first => Some(dotted(name)),
        ImportKind::Qualified(name) if name.parts.last().is_some_and(|p| p.name == first) => {
            Some(dotted(name))
        }
        ImportKind::Unqualified(name) => Some(format!("{}.{first}", dotted(name))),
        ImportKind::Multiple { name, idents } if idents.iter().any(|i| i.name == first) => {
            Some(format!("{}.{first}", dotted(name)))
        }
        _ => None,
    }
}

fn dotted(name: &Name) -> String {
    let parts: Vec<&str> = name.parts.iter().map(|p| p.name.as_str()).collect();
    parts.join(".")
}
