//! External objects (spec 12.9.7): a class that `extends ExternalObject` and holds a
//! `constructor` function. Reads class definitions; changes nothing. A component of such a
//! class is an Integer handle whose binding calls the constructor.

use crate::syntax::ast::{ClassDef, Element, ElementKind, Section};

/// The class's elements, public and protected.
fn elements(def: &ClassDef) -> impl Iterator<Item = &Element> {
    def.composition().into_iter().flat_map(|c| {
        let sections = c.sections.iter().filter_map(|s| match s {
            Section::Public(list) | Section::Protected(list) => Some(list.iter()),
            _ => None,
        });
        c.elements.iter().chain(sections.flatten())
    })
}

/// Whether `def` extends the predefined `ExternalObject`.
pub fn is_external_object(def: &ClassDef) -> bool {
    elements(def).any(|e| match &e.kind {
        ElementKind::Extends(x) => {
            let parts: Vec<&str> = x.base.parts.iter().map(|p| p.name.as_str()).collect();
            parts == ["ExternalObject"]
        }
        _ => false,
    })
}

/// The `constructor` function of an external object class.
pub fn constructor(def: &ClassDef) -> Option<&ClassDef> {
    if !is_external_object(def) {
        return None;
    }
    elements(def).find_map(|e| match &e.kind {
        ElementKind::Class { class, .. } if class.name.name == "constructor" => Some(&**class),
        _ => None,
    })
}
