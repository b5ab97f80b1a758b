//! A called function's definition made self-contained for the flat model: each
//! `extends B` without modification (spec 12.2 allows a function to extend another, the
//! Modelica Standard Library's functions extend icon classes such as
//! `Modelica.Math.Icons.AxisCenter`) is replaced by B's elements and sections, looked up
//! from the function's own class (spec 5.6.1), bases of bases first.
//!
//! The run time calls a flat function knowing only the flat model's functions, so a base
//! left as a name there would be an unknown name (E0301) at the first call.
//!
//! Reads the library through `Lookup`; returns a changed copy of the definition. An
//! `extends` it cannot inline (a modification, a short base, a base not found) is kept,
//! and the evaluator reports it as before.

use crate::library::ClassId;
use crate::syntax::ast::{ClassBody, ClassDef, Composition, Element, ElementKind, Section};

use super::Instantiator;
use super::lookup::TypeRef;

/// How deep chains of bases are inlined (the evaluator has the same limit).
const MAX_BASE_DEPTH: usize = 32;

/// A base's parts: its public elements (spliced where the `extends` stands) and its other
/// sections (protected elements, algorithms; put before the function's own sections).
struct BaseParts {
    public: Vec<Element>,
    sections: Vec<Section>,
    external: Option<crate::syntax::ast::External>,
}

impl<'a> Instantiator<'a> {
    /// The definition of function `class` with its inlinable bases inlined.
    pub(crate) fn self_contained_function(&self, class: ClassId) -> Option<ClassDef> {
        self.self_contained_at(class, 0)
    }

    /// [`Self::self_contained_function`] at `depth` in a chain of class extends (spec
    /// 7.3.1, written out as long classes by `class_extends`).
    pub(crate) fn self_contained_at(&self, class: ClassId, depth: usize) -> Option<ClassDef> {
        let mut def = self.library.def(class)?.clone();
        if depth < MAX_BASE_DEPTH {
            self.write_out_extension(class, &mut def, depth);
        }
        if let Some(c) = composition_mut(&mut def) {
            self.inline_bases(class, c, 0);
        }
        Some(def)
    }

    fn inline_bases(&self, class: ClassId, c: &mut Composition, depth: usize) {
        let mut inherited = Vec::new();
        c.elements = self.splice(
            class,
            std::mem::take(&mut c.elements),
            &mut inherited,
            depth,
        );
        for section in &mut c.sections {
            if let Section::Public(list) | Section::Protected(list) = section {
                *list = self.splice(class, std::mem::take(list), &mut inherited, depth);
            }
        }
        let mut sections = Vec::new();
        for base in inherited {
            sections.extend(base.sections);
            if c.external.is_none() {
                c.external = base.external;
            }
        }
        sections.append(&mut c.sections);
        c.sections = sections;
    }

    /// `elements` with each inlinable `extends` replaced by its base's public elements;
    /// the bases' other parts go to `inherited`.
    fn splice(
        &self,
        class: ClassId,
        elements: Vec<Element>,
        inherited: &mut Vec<BaseParts>,
        depth: usize,
    ) -> Vec<Element> {
        let mut out = Vec::with_capacity(elements.len());
        for element in elements {
            match self.base_parts(class, &element, depth) {
                Some(mut parts) => {
                    out.append(&mut parts.public);
                    inherited.push(parts);
                }
                None => out.push(element),
            }
        }
        out
    }

    /// The parts of the base `element` extends, if it is an `extends` that can be inlined.
    fn base_parts(&self, class: ClassId, element: &Element, depth: usize) -> Option<BaseParts> {
        let ElementKind::Extends(ext) = &element.kind else {
            return None;
        };
        if ext.modification.is_some() || depth >= MAX_BASE_DEPTH {
            return None;
        }
        let TypeRef::Class(base) = self.lookup.base_class(class, &ext.base)? else {
            return None;
        };
        let mut def = self.library.def(base)?.clone();
        let c = composition_mut(&mut def)?;
        self.inline_bases(base, c, depth + 1);
        let mut public = std::mem::take(&mut c.elements);
        let mut sections = Vec::new();
        for section in std::mem::take(&mut c.sections) {
            match section {
                Section::Public(mut list) => public.append(&mut list),
                other => sections.push(other),
            }
        }
        let external = c.external.take();
        Some(BaseParts {
            public,
            sections,
            external,
        })
    }
}

/// The composition of a class written out in full.
fn composition_mut(def: &mut ClassDef) -> Option<&mut Composition> {
    match &mut def.body {
        ClassBody::Long { composition, .. } => Some(composition),
        _ => None,
    }
}
