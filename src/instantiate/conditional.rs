//! Conditional components (spec 4.4.5): `R r if use_r;` exists only when its condition, a
//! parameter expression of type Boolean, is true. A disabled component is remembered with
//! its enclosing instance, so that `connect` equations reaching it (directly, through a
//! component of it, or as an element of a disabled array, in for-loops too) are removed, and
//! any other use of it is an error that says why the name is missing.
//!
//! Reads the instance tree and the condition's value (through `structural`); records the
//! disabled components and errors.

use crate::eval::{EvalErrorKind, Value};
use crate::syntax::ast::{ComponentDecl, ComponentRef, Expr};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::modifier::Scope;
use super::tree::InstanceId;

const WHAT: &str = "the condition of a conditional component";

impl<'a> Instantiator<'a> {
    /// Whether the conditional component `decl` of instance `parent` is present; a disabled
    /// one is recorded, one whose condition cannot be decided is recorded as broken.
    pub(crate) fn conditional_present(
        &mut self,
        parent: InstanceId,
        decl: &'a ComponentDecl,
        condition: &'a Expr,
        scope: Scope,
    ) -> bool {
        match self.condition_value(condition, scope) {
            Some(true) => true,
            Some(false) => {
                self.tree
                    .disabled
                    .push((parent, decl.name.name.to_string(), decl.span));
                false
            }
            None => {
                self.tree.broken.push((parent, decl.name.name.to_string()));
                false
            }
        }
    }

    /// The condition's value; an error (not a parameter expression, not a Boolean) is
    /// recorded and gives `None`.
    fn condition_value(&mut self, condition: &'a Expr, scope: Scope) -> Option<bool> {
        let before = self.errors.len();
        let value = self.structural(condition, scope, &Locals::default(), WHAT);
        if value.is_none() {
            self.explain_dynamic_condition(before);
        }
        match value? {
            Value::Boolean(b) => Some(b),
            other => {
                let reason = format!("it is {}, not a Boolean", other.type_text());
                let kind = InstErrorKind::NotStructural {
                    what: WHAT.into(),
                    reason,
                };
                self.error(kind, condition.span);
                None
            }
        }
    }

    /// A condition that uses a variable is not an evaluation failure but a wrong kind of
    /// expression: the error recorded at `at` is restated as such.
    fn explain_dynamic_condition(&mut self, at: usize) {
        let Some(error) = self.errors.get_mut(at) else {
            return;
        };
        let InstErrorKind::Evaluation { error: inner, .. } = &error.kind else {
            return;
        };
        let EvalErrorKind::NotConstant { what } = &inner.kind else {
            return;
        };
        let what = if what.contains(' ') {
            what.clone()
        } else {
            format!("`{what}` has no value when compiling")
        };
        error.kind = InstErrorKind::NotStructural {
            what: WHAT.into(),
            reason: format!("{what}; it must be a parameter expression"),
        };
    }

    /// The disabled component a reference written in instance `start` goes through, if
    /// any: its path.
    pub(crate) fn disabled_in(&self, start: InstanceId, r: &ComponentRef) -> Option<String> {
        // Most references name no disabled component at all: the walk below, which visits
        // every element of the arrays on the way, is only for those that might.
        let may = r.parts.iter().any(|p| {
            self.tree
                .disabled
                .iter()
                .any(|(_, n, _)| *n == p.ident.name)
        });
        if !may {
            return None;
        }
        let mut at = vec![start];
        for part in &r.parts {
            let name = part.ident.name.as_str();
            if let Some(&id) = at.iter().find(|&&id| self.is_disabled(id, name)) {
                return Some(self.child_path_of(id, name));
            }
            at = at
                .iter()
                .flat_map(|&id| {
                    self.instance(id)
                        .by_name
                        .get(name)
                        .cloned()
                        .unwrap_or_default()
                })
                .collect();
            if at.is_empty() {
                return None;
            }
        }
        None
    }

    pub(crate) fn is_disabled(&self, parent: InstanceId, name: &str) -> bool {
        self.tree
            .disabled
            .iter()
            .any(|(p, n, _)| *p == parent && n == name)
    }

    /// Reports a use of disabled component `name` of `parent` outside `connect`.
    pub(crate) fn disabled_used(
        &mut self,
        parent: InstanceId,
        name: &str,
        span: crate::syntax::ast::Span,
    ) {
        let declared = self
            .tree
            .disabled
            .iter()
            .find(|(p, n, _)| *p == parent && n == name)
            .map(|(_, _, s)| *s)
            .unwrap_or_default();
        let path = self.child_path_of(parent, name);
        self.error(InstErrorKind::DisabledComponent { path, declared }, span);
    }

    fn child_path_of(&self, parent: InstanceId, name: &str) -> String {
        let p = &self.instance(parent).path;
        if p.is_empty() {
            name.to_string()
        } else {
            format!("{p}.{name}")
        }
    }
}
