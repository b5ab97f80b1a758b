//! What the documentation finds missing in a class: a description string on the class, on
//! a parameter or on a connector; a `Documentation(info = ...)` on a long class definition;
//! a unit on a real parameter (signal blocks are exempt: their signals are generic). Only
//! the class's own declarations are judged (inherited ones are judged at their base). Reads
//! a [`ClassDoc`] only.

use std::fmt;

use super::model::ClassDoc;
use super::units::Unit;
use crate::syntax::ast::ClassKind;

/// One thing a class's documentation lacks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// The full class name.
    pub class: String,
    /// What is missing, in words.
    pub what: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.class, self.what)
    }
}

/// The problems of one class, in declaration order.
pub fn problems(class: &ClassDoc) -> Vec<Problem> {
    let mut out = Vec::new();
    let mut report = |what: String| {
        out.push(Problem {
            class: class.full_name.clone(),
            what,
        })
    };
    if class.description.is_none() {
        report("no description string on the class".into());
    }
    if class.short.is_none() && class.info.is_none() {
        report("no Documentation(info = ...) annotation".into());
    }
    let signals_exempt = matches!(class.class_kind, ClassKind::Block);
    let own = |m: &&super::model::Member| m.inherited_from.is_none();
    for p in class.parameters.iter().filter(own) {
        if p.description.is_none() {
            report(format!("parameter `{}` has no description string", p.name));
        }
        if p.unit == Unit::Missing && !signals_exempt {
            report(format!("parameter `{}` is a Real without a unit", p.name));
        }
    }
    for c in class.connectors.iter().filter(own) {
        if c.description.is_none() {
            report(format!("`{}` has no description string", c.name));
        }
    }
    out
}
