//! Arrays of records written as values (spec 10.4, 10.3.3, 12.6): an array comprehension
//! of records (`{if c[k] then conj(u[k]) else u[k] for k in 1:n}`, `{b[i]*powerOfJ(i)
//! for i in 1:n}`), `fill(r, n)` of a record value and array literals of them, read as the
//! scalar fields of each element. They serve equations between arrays of records (`y =
//! fill(u, n)`: one equation per element and field) and the bindings of arrays of records
//! (`Complex k[n] = fill(Complex(1, 0), n)`: each element's field picked).
//!
//! Reads the expressions and the instance tree; records errors; adds nothing to the flat
//! model.

use crate::syntax::ast::{CallTarget, ComponentRef, Expr, ExprKind, ForIndex, FunctionArg, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::modifier::{ModValue, Scope};
use super::records::Fields;

/// An array of record values: its dimensions and each element's scalar fields, the last
/// index varying fastest.
pub(crate) struct RecordArray {
    pub dims: Vec<usize>,
    pub elements: Vec<Fields>,
}

impl<'a> Instantiator<'a> {
    /// The elements of an array of records written as a comprehension, a `fill` or an
    /// array literal; `None`: not one of these forms.
    pub(crate) fn record_array(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<RecordArray>> {
        match &e.kind {
            ExprKind::Array(items) => Some(self.literal_records(items, scope, locals, e.span)),
            ExprKind::ArrayComprehension { body, indices } => {
                // `{e for i in r, j in s}` is `{{e for i in r} for j in s}` (spec 10.4.2.1).
                let outermost_first: Vec<&'a ForIndex> = indices.iter().rev().collect();
                Some(self.comprehension_records(body, &outermost_first, scope, locals, e.span))
            }
            ExprKind::Call {
                function: CallTarget::Ref(r),
                args,
            } if is_fill(r) => {
                let [FunctionArg::Expr(value), sizes @ ..] = args.positional.as_slice() else {
                    return Some(self.not_here("`fill` of records without a value", e.span));
                };
                Some(self.filled_records(value, sizes, scope, locals, e.span))
            }
            _ => None,
        }
    }

    /// The fields of an array of records as one list named by element: `[2].re`.
    pub(crate) fn record_array_fields(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Fields>> {
        let array = self.record_array(e, scope, locals)?;
        Some(array.map(|a| named_by_element(a.elements)))
    }

    /// One element of an array of records, itself an array of records or one record.
    fn element_records(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<RecordArray> {
        if let Some(nested) = self.record_array(e, scope, locals) {
            return nested;
        }
        let fields = self.record_fields_of(e, scope, locals)?;
        Some(RecordArray {
            dims: Vec::new(),
            elements: vec![fields],
        })
    }

    /// Parts of one shape stacked along a new first dimension.
    fn stacked(&mut self, parts: Vec<RecordArray>, span: Span) -> Option<RecordArray> {
        let inner = parts.first().map(|p| p.dims.clone()).unwrap_or_default();
        if parts.iter().any(|p| p.dims != inner) {
            return self.not_here("arrays of records whose elements differ in size", span);
        }
        let dims = [vec![parts.len()], inner].concat();
        self.within_size_limit(&dims, "this array of records", span)?;
        Some(RecordArray {
            dims,
            elements: parts.into_iter().flat_map(|p| p.elements).collect(),
        })
    }

    fn literal_records(
        &mut self,
        items: &'a [Expr],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<RecordArray> {
        let mut parts = Vec::with_capacity(items.len());
        for item in items {
            parts.push(self.element_records(item, scope, locals)?);
        }
        self.stacked(parts, span)
    }

    /// `{body for i in r, ...}`: `body` for every value of the indices, the first given
    /// outermost.
    fn comprehension_records(
        &mut self,
        body: &'a Expr,
        indices: &[&'a ForIndex],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<RecordArray> {
        let Some((first, rest)) = indices.split_first() else {
            return self.element_records(body, scope, locals);
        };
        let Some(range) = &first.range else {
            return self.not_here("iterators without `in` (range deduced from use)", span);
        };
        self.range_within_limit(range, scope, locals)?;
        let values = self.integer_values(range, scope, locals)?;
        let mut parts = Vec::with_capacity(values.len());
        for v in values {
            let inner = locals.with(&first.name.name, v);
            parts.push(self.comprehension_records(body, rest, scope, &inner, span)?);
        }
        self.stacked(parts, span)
    }

    /// `fill(r, n1, n2, ...)` of a record value `r`.
    fn filled_records(
        &mut self,
        value: &'a Expr,
        sizes: &'a [FunctionArg],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<RecordArray> {
        let mut dims = Vec::with_capacity(sizes.len());
        for s in sizes {
            let FunctionArg::Expr(s) = s else {
                return self.not_here("function partial application", span);
            };
            let n = self.structural_integer(s, scope, locals, "a size in `fill`")?;
            dims.push(usize::try_from(n).unwrap_or(0));
        }
        if dims.is_empty() {
            return self.not_here("`fill` of records without a size", span);
        }
        let count = self.within_size_limit(&dims, "the array built by `fill`", span)?;
        let fields = self.record_fields_of(value, scope, locals)?;
        Some(RecordArray {
            dims,
            elements: vec![fields; count],
        })
    }

    /// Whether `e` is an array of records: a comprehension, `fill` or array literal of
    /// them, or a reference to a whole array of record components (`u`, not `u[k]`).
    pub(crate) fn is_record_array(&self, e: &'a Expr, scope: Scope, locals: &Locals) -> bool {
        match &e.kind {
            ExprKind::Array(_) | ExprKind::ArrayComprehension { .. } => true,
            ExprKind::Call {
                function: CallTarget::Ref(r),
                ..
            } => is_fill(r),
            ExprKind::Ref(r) if super::operator_records::bound(locals, r).is_none() => {
                let Some(mut at) = scope.instance else {
                    return false;
                };
                for part in &r.parts {
                    let found = self.children_named(at, &part.ident.name);
                    if !found.dims.is_empty() && part.subscripts.is_empty() {
                        return true;
                    }
                    let Some(&next) = found.ids.first() else {
                        return false;
                    };
                    at = next;
                }
                false
            }
            _ => false,
        }
    }

    /// The field `m.field` of element `m.pick` of the array of records `m.expr`: a binding
    /// of one field of one element of an array of records.
    pub(crate) fn picked_record_field(
        &mut self,
        m: &ModValue<'a>,
    ) -> Option<crate::flat::FlatExpr> {
        let Some(array) = self.record_array(m.expr, m.scope, &Locals::default()) else {
            let what = "an array of records given a record value other than a component, \
                        an array, an array comprehension or `fill`";
            self.unsupported(what, m.expr.span);
            return None;
        };
        let array = array?;
        if array.dims != m.dims {
            let kind = InstErrorKind::ShapeMismatch {
                what: "the array of records and the declared size".into(),
                left: format!("an array {}", crate::eval::dims_text(&array.dims)),
                right: format!("an array {}", crate::eval::dims_text(&m.dims)),
            };
            self.error(kind, m.expr.span);
            return None;
        }
        let at = (m.pick.iter().zip(&m.dims)).fold(0, |acc, (i, d)| acc * d + (i - 1));
        let fields = array.elements.into_iter().nth(at)?;
        self.pick_field(fields, &m.field, m.expr.span)
    }
}

pub(crate) fn is_fill(r: &ComponentRef) -> bool {
    !r.global && r.parts.len() == 1 && r.parts[0].ident.name == "fill"
}

/// Each element's fields prefixed by its position, `[k].re`, as a component array's are.
fn named_by_element(elements: Vec<Fields>) -> Fields {
    let mut out = Vec::new();
    for (k, fields) in elements.into_iter().enumerate() {
        out.extend((fields.into_iter()).map(|(n, x)| (format!("[{}].{n}", k + 1), x)));
    }
    out
}
