//! Subscripts that are not known when compiling (spec 10.5: a subscript may be any Integer,
//! Boolean or enumeration expression), and subscripts of values that are not components
//! (a constant array of a package, `Tables.OrTable[a, b]`).
//!
//! `v[i]` with an Integer variable `i` becomes `if i == 1 then v[1] elseif i == 2 then v[2]
//! ... else NaN`: an index outside the array has no value, and a NaN the run meets stops it
//! as not finite. A Boolean subscript `b` becomes `if b then v[true] else v[false]`; an
//! enumeration subscript `e` compares `Integer(e)` with the positions. Subscripts known when
//! compiling pick (a vector of them keeps the dimension), `:` keeps the dimension.
//!
//! Reads the instance tree; translates the indices and returns flat expressions.

use crate::flat::{BuiltinCall, FlatExpr, Literal, ScalarType};
use crate::syntax::ast::{BinaryOp, ComponentRef, Span, Subscript};

use super::Instantiator;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;
use super::tree::InstanceId;

impl<'a> Instantiator<'a> {
    /// `v[i, ...]` for an array `v` among the children of `at` where some subscript is not
    /// known when compiling; `None` for every other reference (translated as usual).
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
        let all_known = only.subscripts.iter().all(|s| match s {
            Subscript::All(_) => true,
            Subscript::Expr(index) => self.evaluate_quietly(index, scope, locals).is_ok(),
        });
        if all_known {
            return None;
        }
        let array = self.children_named(at, &only.ident.name);
        if array.dims.len() != only.subscripts.len() {
            return None;
        }
        let errors = self.errors.len();
        let translated = only.subscripts.iter().all(|s| match s {
            Subscript::All(_) => true,
            Subscript::Expr(index) => self.translate_scalar(index, scope, locals).is_some(),
        });
        self.errors.truncate(errors);
        if !translated {
            // Reported where the reference is translated as usual.
            return None;
        }
        let value = self.variables_of(array, r.span)?;
        self.subscript_value(value, &only.subscripts, scope, locals, r.span)
    }

    /// Subscripts applied to a translated array, one per dimension.
    pub(crate) fn subscript_value(
        &mut self,
        value: Shaped,
        subscripts: &'a [Subscript],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        self.one_subscript_per_dimension(subscripts.len(), value.dims.len(), span)?;
        self.pick_rows(value, subscripts, scope, locals)
    }

    /// The first subscript applied to the rows of `value` (its first dimension), the rest
    /// to each row picked.
    fn pick_rows(
        &mut self,
        value: Shaped,
        subscripts: &'a [Subscript],
        scope: Scope,
        locals: &Locals,
    ) -> Option<Shaped> {
        let Some((first, rest)) = subscripts.split_first() else {
            return Some(value);
        };
        let rows = split_rows(value);
        let each = |this: &mut Self, rows: Vec<Shaped>| -> Option<Vec<Shaped>> {
            (rows.into_iter())
                .map(|row| this.pick_rows(row, rest, scope, locals))
                .collect()
        };
        let Subscript::Expr(index) = first else {
            let inner = rows.first().map(|r| r.dims.clone()).unwrap_or_default();
            return Some(stack(each(self, rows)?, inner));
        };
        if self.evaluate_quietly(index, scope, locals).is_ok() {
            let (picks, vector) = self.index_values(index, rows.len(), scope, locals)?;
            let inner = rows.first().map(|r| r.dims.clone()).unwrap_or_default();
            let chosen = picks.iter().map(|&k| rows[k - 1].clone()).collect();
            let mut picked = each(self, chosen)?;
            return match vector {
                true => Some(stack(picked, inner)),
                false => picked.pop(),
            };
        }
        let i = self.translate_scalar(index, scope, locals)?;
        let selector = self.selector(i);
        Some(select(&selector, each(self, rows)?))
    }

    /// How a subscript not known when compiling picks a position.
    fn selector(&self, index: FlatExpr) -> Selector {
        let var = match &index {
            FlatExpr::Var(v) => Some(*v),
            FlatExpr::Builtin(BuiltinCall::Pre, args) => match args.as_slice() {
                [FlatExpr::Var(v)] => Some(*v),
                _ => None,
            },
            _ => None,
        };
        let ty = var.map(|v| &self.flat.model.variable(v).ty);
        match ty {
            Some(ScalarType::Boolean) => Selector::Boolean(index),
            Some(ScalarType::Enumeration { .. }) => {
                Selector::Position(FlatExpr::Builtin(BuiltinCall::Ordinal, vec![index]))
            }
            _ => Selector::Position(index),
        }
    }
}

/// A subscript of the run: an Integer (or an enumeration's ordinal), or a Boolean.
enum Selector {
    Position(FlatExpr),
    Boolean(FlatExpr),
}

/// The rows of an array along its first dimension.
fn split_rows(value: Shaped) -> Vec<Shaped> {
    let inner: Vec<usize> = value.dims[1..].to_vec();
    let width: usize = inner.iter().product();
    let count = value.dims.first().copied().unwrap_or(0);
    let mut elements = value.elements.into_iter();
    (0..count)
        .map(|_| Shaped {
            dims: inner.clone(),
            elements: elements.by_ref().take(width).collect(),
        })
        .collect()
}

/// Rows (each of dimensions `inner`) stacked along a new first dimension.
fn stack(rows: Vec<Shaped>, inner: Vec<usize>) -> Shaped {
    let dims = [vec![rows.len()], inner].concat();
    let elements = rows.into_iter().flat_map(|r| r.elements).collect();
    Shaped { dims, elements }
}

/// Element by element, the row the selector names.
fn select(selector: &Selector, rows: Vec<Shaped>) -> Shaped {
    let dims = rows.first().map(|r| r.dims.clone()).unwrap_or_default();
    let width: usize = dims.iter().product();
    let elements = (0..width)
        .map(|p| {
            let column = rows.iter().map(|r| r.elements[p].clone()).collect();
            indexed(selector, column)
        })
        .collect();
    Shaped { dims, elements }
}

/// `if i == 1 then e1 elseif i == 2 then e2 ... else NaN`; `if b then e2 else e1`.
fn indexed(selector: &Selector, elements: Vec<FlatExpr>) -> FlatExpr {
    let nan = || Box::new(FlatExpr::real(f64::NAN));
    match selector {
        Selector::Boolean(b) if elements.len() == 2 => {
            let mut elements = elements.into_iter();
            let (off, on) = (elements.next().unwrap(), elements.next().unwrap());
            FlatExpr::If {
                branches: vec![(b.clone(), on)],
                otherwise: Box::new(off),
            }
        }
        Selector::Boolean(_) => FlatExpr::If {
            branches: Vec::new(),
            otherwise: nan(),
        },
        Selector::Position(i) => {
            let branches: Vec<(FlatExpr, FlatExpr)> = (elements.into_iter().enumerate())
                .map(|(k, e)| {
                    let position = FlatExpr::Literal(Literal::Integer(k as i64 + 1));
                    (FlatExpr::binary(BinaryOp::Eq, i.clone(), position), e)
                })
                .collect();
            match branches.is_empty() {
                true => FlatExpr::real(f64::NAN),
                false => FlatExpr::If {
                    branches,
                    otherwise: nan(),
                },
            }
        }
    }
}
