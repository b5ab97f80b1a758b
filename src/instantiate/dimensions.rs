//! The array dimensions of one component declaration, known when compiling (spec 10.1):
//! each subscript a non-negative Integer; a `:` takes the size of the binding in that
//! dimension, from its value or, when the value is not known yet (`reset[:] = {a.y, b.y}`
//! with variables `a.y`, `b.y`), from the shape of the expression; and a size may name the
//! declaration itself (`parameter Real A[:, size(A, 1)] = [1, 0; 0, 1]`), read from its
//! binding (a declaration with a `:` only).
//!
//! Reads the instance tree and the binding; records errors. While the sizes are evaluated,
//! the instance tree's `declaring` holds the declaration and its binding's sizes, for the
//! evaluator's `size`.

use crate::eval::Value;
use crate::syntax::ast::{Expr, ExprKind, Span, Subscript};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::modifier::{ModValue, Scope};
use super::tree::InstanceId;

/// A declaration whose sizes are being evaluated: where it is declared, its name and the
/// sizes of its binding (when known).
#[derive(Clone, Debug)]
pub(crate) struct Declaring {
    pub(crate) parent: InstanceId,
    pub(crate) name: String,
    pub(crate) binding_dims: Vec<usize>,
}

impl<'a> Instantiator<'a> {
    /// The dimensions given by the declaration subscripts of `name` (declared under `parent`).
    pub(crate) fn dimensions(
        &mut self,
        (parent, name): (InstanceId, &str),
        subscripts: &[&'a Subscript],
        binding: Option<&ModValue<'a>>,
        scope: Scope,
        span: Span,
    ) -> Option<Vec<usize>> {
        if subscripts.is_empty() {
            return Some(Vec::new());
        }
        // Only a declaration with a `:` needs its binding's sizes (and may read its own).
        let binding_dims = subscripts
            .iter()
            .any(|s| matches!(s, Subscript::All(_)))
            .then(|| self.binding_dims(binding))
            .flatten();
        let saved = self.tree.declaring.take();
        self.tree.declaring = binding_dims.clone().map(|binding_dims| Declaring {
            parent,
            name: name.to_string(),
            binding_dims,
        });
        let dims = self.subscript_sizes(subscripts, binding_dims.as_deref(), scope, span);
        self.tree.declaring = saved;
        let dims = dims?;
        self.within_size_limit(&dims, "this array declaration", span)?;
        Some(dims)
    }

    fn subscript_sizes(
        &mut self,
        subscripts: &[&'a Subscript],
        binding_dims: Option<&[usize]>,
        scope: Scope,
        span: Span,
    ) -> Option<Vec<usize>> {
        let mut dims = Vec::new();
        for (k, s) in subscripts.iter().enumerate() {
            let Subscript::Expr(e) = s else {
                let Some(&size) = binding_dims.and_then(|d| d.get(k)) else {
                    self.unsupported(
                        "array dimensions `:` without a binding known when compiling",
                        span,
                    );
                    return None;
                };
                dims.push(size);
                continue;
            };
            let n = self.structural_integer(e, scope, &Locals::default(), "an array size")?;
            if n < 0 {
                let reason = format!("it is {n}");
                let what = "an array size".into();
                self.error(InstErrorKind::NotStructural { what, reason }, e.span);
                return None;
            }
            dims.push(n as usize);
        }
        Some(dims)
    }

    /// The sizes of a declaration's binding: of its value evaluated now, else of the shape
    /// of its expression.
    fn binding_dims(&self, binding: Option<&ModValue<'a>>) -> Option<Vec<usize>> {
        let binding = binding.filter(|b| b.pick.is_empty() && b.field.is_empty())?;
        match self.evaluate_quietly(binding.expr, binding.scope, &Locals::default()) {
            Ok(Value::Array(a)) => Some(a.dims().to_vec()),
            Ok(_) => Some(Vec::new()),
            Err(_) => self.expression_shape(binding.expr, binding.scope),
        }
    }

    /// The sizes of an expression whose value is not known when compiling: array
    /// constructors and matrices of scalars or of names, and names of arrays.
    fn expression_shape(&self, e: &Expr, scope: Scope) -> Option<Vec<usize>> {
        match &e.kind {
            ExprKind::Array(items) => {
                let Some(first) = items.first() else {
                    return Some(vec![0]);
                };
                let inner = self.expression_shape(first, scope)?;
                Some([vec![items.len()], inner].concat())
            }
            ExprKind::Matrix(rows) => {
                let first = rows.first()?;
                let scalars = rows.iter().flatten().all(|x| {
                    self.expression_shape(x, scope)
                        .is_some_and(|d| d.is_empty())
                });
                let square = rows.iter().all(|r| r.len() == first.len());
                (scalars && square).then(|| vec![rows.len(), first.len()])
            }
            ExprKind::Ref(r) => match scope.instance {
                Some(start) if r.parts.iter().all(|p| p.subscripts.is_empty()) => {
                    self.find_value_instances(start, r).map(|(dims, _)| dims)
                }
                _ => None,
            },
            ExprKind::Integer(_) | ExprKind::Real(_) | ExprKind::Bool(_) => Some(Vec::new()),
            _ => None,
        }
    }

    /// The sizes of the declaration being sized, when `name` (looked up from `at`) names it:
    /// `size(A, 1)` in `A[:, size(A, 1)]`.
    pub(crate) fn own_dims(&self, at: InstanceId, name: &str) -> Option<Vec<usize>> {
        let d = self.tree.declaring.as_ref()?;
        (d.parent == at && d.name == name).then(|| d.binding_dims.clone())
    }
}
