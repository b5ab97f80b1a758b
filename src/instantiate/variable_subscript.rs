//! A subscript that is not known when compiling (spec 10.5: a subscript may be any Integer
//! expression): `expr[firstActiveIndex]` with an Integer variable, as the MSL's
//! `MultiSwitch` writes it. One subscript of a vector becomes the if-expression
//! `if i == 1 then v[1] elseif i == 2 then v[2] ... else NaN`: an index outside the vector
//! has no value, and a NaN the run meets stops it as not finite.
//!
//! Reads the instance tree; translates the index and returns the flat expression.

use crate::flat::{FlatExpr, Literal};
use crate::syntax::ast::{BinaryOp, ComponentRef, Subscript};

use super::Instantiator;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;
use super::tree::InstanceId;

impl<'a> Instantiator<'a> {
    /// `v[i]` for a vector `v` among the children of `at` and an index `i` not known when
    /// compiling; `None` for every other reference (translated as usual).
    pub(crate) fn variable_subscript(
        &mut self,
        at: InstanceId,
        r: &'a ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Shaped> {
        let [only] = r.parts.as_slice() else {
            return None;
        };
        let [Subscript::Expr(index)] = only.subscripts.as_slice() else {
            return None;
        };
        if self.evaluate_quietly(index, scope, locals).is_ok() {
            return None;
        }
        let vector = self.children_named(at, &only.ident.name);
        if vector.dims.len() != 1 {
            return None;
        }
        let errors = self.errors.len();
        let Some(i) = self.translate_scalar(index, scope, locals) else {
            // Reported where the reference is translated as usual.
            self.errors.truncate(errors);
            return None;
        };
        let elements = self.variables_of(vector, r.span)?.elements;
        Some(Shaped::scalar(indexed(i, elements)))
    }
}

/// `if i == 1 then e1 elseif i == 2 then e2 ... else NaN`.
fn indexed(i: FlatExpr, elements: Vec<FlatExpr>) -> FlatExpr {
    let branches = elements
        .into_iter()
        .enumerate()
        .map(|(k, e)| {
            let position = FlatExpr::Literal(Literal::Integer(k as i64 + 1));
            (FlatExpr::binary(BinaryOp::Eq, i.clone(), position), e)
        })
        .collect::<Vec<_>>();
    if branches.is_empty() {
        return FlatExpr::real(f64::NAN);
    }
    FlatExpr::If {
        branches,
        otherwise: Box::new(FlatExpr::real(f64::NAN)),
    }
}
