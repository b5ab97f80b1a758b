//! The outputs of an external function one by one (spec 12.9): a copy of the function
//! that yields one element of one output (`output_selection`) cannot copy the external
//! call, which writes the outputs through pointers. Its algorithm calls the function
//! itself, by its full (global) name, with every input in declaration order and every
//! output as a target: `(stateOut, result) := .P.random(stateIn);`, then the selection.
//!
//! Reads the function's definition; returns the statement, or `None` when the function
//! has no external clause or the statement does not parse.

use crate::syntax::ast::{self, Causality, ClassBody, ClassDef, ElementKind, Section, Statement};

/// The names of the function's inputs and outputs, each in declaration order.
fn interface(c: &ast::Composition) -> (Vec<String>, Vec<String>) {
    let sections = c.sections.iter().filter_map(|s| match s {
        Section::Public(list) => Some(list),
        _ => None,
    });
    let (mut inputs, mut outputs) = (Vec::new(), Vec::new());
    for element in c.elements.iter().chain(sections.flatten()) {
        let ElementKind::Component { clause, .. } = &element.kind else {
            continue;
        };
        let names = clause.components.iter().map(|d| d.name.name.to_string());
        match clause.prefix.causality {
            Some(Causality::Input) => inputs.extend(names),
            Some(Causality::Output) => outputs.extend(names),
            _ => {}
        }
    }
    (inputs, outputs)
}

/// `(o1, o2, ...) := .full(i1, i2, ...);` for external function `def` named `full`.
pub(super) fn call_of_itself(def: &ClassDef, full: &str) -> Option<Statement> {
    let ClassBody::Long { composition, .. } = &def.body else {
        return None;
    };
    composition.external.as_ref()?;
    let (inputs, outputs) = interface(composition);
    let text = format!(
        "function F\nalgorithm\n  ({}) := .{full}({});\nend F;\n",
        outputs.join(", "),
        inputs.join(", ")
    );
    let file = crate::syntax::parser::parse(&text, 0).ok()?;
    let class = file.classes.into_iter().next()?.class;
    let ClassBody::Long { composition, .. } = class.body else {
        return None;
    };
    composition.sections.into_iter().find_map(|s| match s {
        Section::Algorithm { statements, .. } => statements.into_iter().next(),
        _ => None,
    })
}
