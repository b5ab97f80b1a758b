//! If-expressions (spec 3.6.5): the branches translated side by side, each element an
//! if-expression of the elements; or, when the branches cannot be kept side by side (sizes
//! that differ, a branch that fails, Strings a run cannot evaluate) and the conditions are
//! known when compiling, the branch they pick alone (its parameters then structural).
//!
//! Reads the instance tree and the flat variables; returns the translated expression.

use crate::flat::FlatExpr;
use crate::syntax::ast::Expr;

use super::Instantiator;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;

impl<'a> Instantiator<'a> {
    pub(crate) fn if_expression(
        &mut self,
        branches: &'a [(Expr, Expr)],
        otherwise: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Shaped> {
        let errors = self.errors.len();
        let mut conditions = Vec::new();
        let mut values = Vec::new();
        for (c, v) in branches {
            conditions.push(self.translate_scalar(c, scope, locals));
            values.push((self.translate(v, scope, locals), v.span));
        }
        let last = self.translate(otherwise, scope, locals);
        // Branches that cannot be kept side by side: a misfit, a failure, or Strings (which
        // a run cannot evaluate) are decided now when the conditions are known.
        let fits = values.iter().all(|(v, _)| {
            v.as_ref()
                .zip(last.as_ref())
                .is_some_and(|(v, last)| v.dims == last.dims)
        }) && !values
            .iter()
            .map(|(v, _)| v)
            .chain([&last])
            .flatten()
            .any(|v| v.elements.iter().any(|e| self.mentions_string(e)));
        if !fits && let Some(k) = self.decided_expression_branch(branches, scope, locals) {
            // A condition known now picks its branch (spec 3.6.5: the branches of a
            // parameter condition may differ in size); the others are not part of the model.
            let chosen = values.get(k).map_or(last.clone(), |(v, _)| v.clone());
            if chosen.is_some() {
                self.errors.truncate(errors);
                return chosen;
            }
        }
        let conditions = conditions.into_iter().collect::<Option<Vec<_>>>()?;
        let values = values
            .into_iter()
            .map(|(v, span)| v.map(|v| (v, span)))
            .collect::<Option<Vec<_>>>()?;
        super::record_values::if_of_arrays(self, conditions, values, last?)
    }

    /// Whether `e` reads a String variable or holds a String literal.
    fn mentions_string(&self, e: &FlatExpr) -> bool {
        let string = |e: &FlatExpr| self.mentions_string(e);
        match e {
            FlatExpr::Literal(l) => matches!(l, crate::flat::Literal::String(_)),
            FlatExpr::Var(v) => self.flat.model.variable(*v).ty == crate::flat::ScalarType::String,
            FlatExpr::Time => false,
            FlatExpr::Unary(_, a) => string(a),
            FlatExpr::Binary(_, a, b) => string(a) || string(b),
            FlatExpr::If {
                branches,
                otherwise,
            } => branches.iter().any(|(c, v)| string(c) || string(v)) || string(otherwise),
            FlatExpr::Builtin(_, args) | FlatExpr::Call(_, args) => args.iter().any(string),
        }
    }
}
