//! `break` only inside a loop (spec 11.2.7: it leaves the innermost enclosing `while` or
//! `for`): one elsewhere in an algorithm is refused (E0468), in models and blocks as in the
//! functions the model calls, where it would otherwise end the function like `return`.
//!
//! Reads the algorithm sections of the classes the rules visit and of the flat model's
//! functions; adds errors.

use super::Rule;
use crate::instantiate::Instantiator;
use crate::syntax::ast::{ClassDef, Section, Span, Statement, StatementKind};

impl<'a> Instantiator<'a> {
    /// The `break`s outside loops in the algorithms of `def` (named `name`).
    pub(super) fn break_rules(&mut self, name: &str, def: &ClassDef) {
        for span in breaks_in(def) {
            self.break_outside_loop(name, span);
        }
    }

    /// [`Instantiator::break_rules`] for every function of the flat model.
    pub(super) fn function_break_rules(&mut self) {
        let found: Vec<(String, Span)> = (self.flat.model.functions.iter())
            .flat_map(|f| {
                breaks_in(&f.definition)
                    .into_iter()
                    .map(|s| (f.name.clone(), s))
            })
            .collect();
        for (name, span) in found {
            self.break_outside_loop(&name, span);
        }
    }

    fn break_outside_loop(&mut self, name: &str, span: Span) {
        let message = format!("`break` outside a `for` or `while` loop in `{name}`");
        self.broken(Rule::BreakOutsideLoop, message, span);
    }
}

/// Where the algorithms of `def` hold a `break` outside a loop.
fn breaks_in(def: &ClassDef) -> Vec<Span> {
    let mut found = Vec::new();
    for section in def.composition().map_or(&[][..], |c| &c.sections[..]) {
        if let Section::Algorithm { statements, .. } = section {
            breaks_outside_loops(statements, false, &mut found);
        }
    }
    found
}

fn breaks_outside_loops(statements: &[Statement], in_loop: bool, out: &mut Vec<Span>) {
    for s in statements {
        match &s.kind {
            StatementKind::Break if !in_loop => out.push(s.span),
            StatementKind::For { body, .. } | StatementKind::While { body, .. } => {
                breaks_outside_loops(body, true, out)
            }
            StatementKind::If {
                branches,
                otherwise,
            } => {
                for (_, body) in branches {
                    breaks_outside_loops(body, in_loop, out);
                }
                breaks_outside_loops(otherwise.as_deref().unwrap_or(&[]), in_loop, out);
            }
            StatementKind::When { branches } => {
                for (_, body) in branches {
                    breaks_outside_loops(body, in_loop, out);
                }
            }
            _ => {}
        }
    }
}
