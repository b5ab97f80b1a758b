//! The equations of a `connect` left out of the spanning forest (spec 9.4.2): the
//! overdetermined components it joins get `0 = R.equalityConstraint(A.R, B.R)` in place of
//! `A.R = B.R`; the connect's other variables are joined as usual. A residue of size 0
//! (`output Real residue[0]`, the quasi-static reference angle) is no equation; a larger
//! residue is reported as not supported.
//!
//! Reads the solved graph and the instance tree; records errors. connect.rs leaves out the
//! joins of the variables returned.

use std::collections::BTreeSet;

use crate::flat::VarId;
use crate::library::ClassId;
use crate::syntax::ast::{self, Span};

use super::super::Instantiator;
use super::super::lookup::elements;
use super::super::tree::InstanceId;

impl<'a> Instantiator<'a> {
    /// The variables of the overdetermined components that the `connect` at `span` joins
    /// between connectors `a` and `b` outside the spanning forest (empty for most).
    pub(crate) fn broken_variables(
        &mut self,
        a: InstanceId,
        b: InstanceId,
        span: Span,
    ) -> BTreeSet<VarId> {
        let mut out = BTreeSet::new();
        if !self.wiring.graph.as_ref().is_some_and(|g| g.has_broken()) {
            return out;
        }
        for (p, q, class) in self.overdetermined_pairs(a, b) {
            if !self.broken_connect(p, q, span) {
                continue;
            }
            if !self.empty_residue(class) {
                let what = format!(
                    "`equalityConstraint` of `{}` with a residue of nonzero size, for a `connect` \
                     outside the spanning tree",
                    self.instance(p).path
                );
                self.unsupported(&what, span);
            }
            for id in [p, q] {
                out.extend(self.leaves(id, "").into_iter().map(|(_, v)| v));
            }
        }
        out
    }

    /// Whether the `equalityConstraint` of `class` declares its output of size 0.
    pub(super) fn empty_residue(&self, class: ClassId) -> bool {
        let Some(def) = self
            .lookup
            .member(class, "equalityConstraint")
            .and_then(|f| self.library.def(f))
        else {
            return false;
        };
        elements(def).into_iter().any(|(element, _)| {
            let ast::ElementKind::Component { clause, .. } = &element.kind else {
                return false;
            };
            clause.prefix.causality == Some(ast::Causality::Output)
                && clause.components.iter().all(|d| {
                    clause
                        .subscripts
                        .iter()
                        .chain(&d.subscripts)
                        .any(is_literal_zero)
                })
        })
    }
}

fn is_literal_zero(s: &ast::Subscript) -> bool {
    matches!(
        s,
        ast::Subscript::Expr(ast::Expr {
            kind: ast::ExprKind::Integer(digits),
            ..
        }) if digits.trim_start_matches('0').is_empty()
    )
}
