//! The equation and algorithm sections of a class as Modelica text for the documentation,
//! printed by the syntax printer (canonical form, one equation a line). Reads the AST only.

use crate::syntax::ast::{ClassBody, ClassDef, Section, StoredClass, StoredDefinition};
use crate::syntax::printer::print;

/// The class's own equations and algorithms (not the inherited ones), or `None` when it has
/// none.
pub fn equations_text(def: &ClassDef) -> Option<String> {
    let mut class = def.clone();
    let composition = match &mut class.body {
        ClassBody::Long { composition, .. } | ClassBody::Extends { composition, .. } => composition,
        _ => return None,
    };
    composition.elements.clear();
    composition.annotation = None;
    composition.external = None;
    composition
        .sections
        .retain(|s| matches!(s, Section::Equations { .. } | Section::Algorithm { .. }));
    if composition.sections.is_empty() {
        return None;
    }
    let text = print(&StoredDefinition {
        within: None,
        classes: vec![StoredClass {
            is_final: false,
            class,
        }],
        span: def.span,
    });
    // Without the class header and the `end` line.
    let lines: Vec<&str> = text.lines().collect();
    let body = lines.get(1..lines.len().saturating_sub(1))?;
    Some(body.join("\n"))
}
