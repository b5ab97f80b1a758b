//! The declarations and algorithms of a function inlined for operator records, gathered
//! from the library's text along its bases: a `redeclare function extends f` (spec 7.3.1)
//! holds only its algorithm, its inputs and outputs are those of the `f` it extends (the
//! Modelica Standard Library's media: `redeclare function extends dynamicViscosity`), and
//! an `extends B` in a function (spec 12.2) adds B's elements. The extended class's parts
//! come first, as in `Instantiator::self_contained_function`, which the rest of the
//! compiler calls; this walk borrows the library's text instead of copying it, because the
//! inliner translates the expressions it reads where they stand.
//!
//! Reads the library through `Lookup`; changes nothing. A base it cannot take apart (an
//! `extends` with a modification that adds declarations, a base not found) is refused by
//! the caller, never dropped.

use crate::library::ClassId;
use crate::syntax::ast::{ClassBody, Element, ElementKind, Section, Statement};

use super::Instantiator;
use super::lookup::{TypeRef, elements};

/// How deep chains of bases are followed (the other function walks have the same limit).
const MAX_BASE_DEPTH: usize = 32;

/// A function's parts: its elements (with whether protected), the algorithm sections in
/// the order they run, whether a part is external.
#[derive(Default)]
pub(crate) struct InlineParts<'a> {
    pub(crate) elements: Vec<(&'a Element, bool)>,
    pub(crate) algorithms: Vec<&'a [Statement]>,
    pub(crate) external: bool,
}

/// Why a function's parts could not be gathered: the base named.
pub(crate) struct UnsplitBase(pub(crate) String);

impl<'a> Instantiator<'a> {
    /// The parts of function `f`, its bases' parts first.
    pub(crate) fn inline_parts(&self, f: ClassId) -> Result<InlineParts<'a>, UnsplitBase> {
        let mut parts = InlineParts::default();
        self.gather_parts(f, &mut parts, 0)?;
        Ok(parts)
    }

    fn gather_parts(
        &self,
        class: ClassId,
        parts: &mut InlineParts<'a>,
        depth: usize,
    ) -> Result<(), UnsplitBase> {
        let library: &'a crate::library::Library = self.library;
        let unsplit = || UnsplitBase(library.full_name(class));
        let def = library.def(class).ok_or_else(unsplit)?;
        if depth > MAX_BASE_DEPTH {
            return Err(unsplit());
        }
        if let ClassBody::Extends { modification, .. } = &def.body {
            let base = self.lookup.extended_class(class).ok_or_else(unsplit)?;
            if modification.is_some() {
                return Err(UnsplitBase(library.full_name(base)));
            }
            self.gather_parts(base, parts, depth + 1)?;
        }
        for (element, protected) in elements(def) {
            match &element.kind {
                ElementKind::Extends(ext) => self.gather_base(class, ext, parts, depth)?,
                _ => parts.elements.push((element, protected)),
            }
        }
        if let Some(c) = def.composition() {
            parts.external |= c.external.is_some();
            for section in &c.sections {
                if let Section::Algorithm { statements, .. } = section {
                    parts.algorithms.push(statements);
                }
            }
        }
        Ok(())
    }

    /// The parts of the base of `extends B` in `class`: an icon class or a function.
    fn gather_base(
        &self,
        class: ClassId,
        ext: &crate::syntax::ast::Extends,
        parts: &mut InlineParts<'a>,
        depth: usize,
    ) -> Result<(), UnsplitBase> {
        let unsplit = || UnsplitBase(ext.base.dotted());
        let Some(TypeRef::Class(base)) = self.lookup.base_class(class, &ext.base) else {
            return Err(unsplit());
        };
        let mut own = InlineParts::default();
        self.gather_parts(base, &mut own, depth + 1)?;
        // A modification of a base without declarations (an icon) changes nothing.
        if ext.modification.is_some() && !own.elements.is_empty() {
            return Err(unsplit());
        }
        parts.elements.append(&mut own.elements);
        parts.algorithms.append(&mut own.algorithms);
        parts.external |= own.external;
        Ok(())
    }
}
