//! Values that fix the structure of the model, known at compile time (spec 4.5, 8.3.3):
//! array sizes, conditions of conditional components and of if-equations, for-ranges and
//! subscripts. They are evaluated by `eval` on the AST, with names resolved through the
//! instance tree: a parameter's value is its binding, evaluated in the scope it was written
//! in, and a binding that needs itself is reported as a cycle (the environment is
//! `tree_env::TreeEnv`).

use crate::eval::{self, Env, Value};
use crate::syntax::ast::{Expr, ExprKind, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::modifier::{ModValue, Modifier, Scope};
use super::tree_env::TreeEnv;

/// Elements one array declaration may have: every element becomes an instance (and each
/// scalar a flat variable), so `Real x[1000000000]` is refused before anything is allocated.
pub(crate) const MAX_DECLARED_ELEMENTS: usize = 1_000_000;

impl<'a> Instantiator<'a> {
    /// The element count of an array of sizes `dims` that instantiation is about to
    /// allocate (a declaration, `fill`, a range, a product, a comprehension, the equations
    /// of a for-loop): E0430 above [`MAX_DECLARED_ELEMENTS`], before anything is allocated.
    pub(crate) fn within_size_limit(
        &mut self,
        dims: &[usize],
        what: &str,
        span: Span,
    ) -> Option<usize> {
        let size = dims.iter().fold(1u128, |p, d| p.saturating_mul(*d as u128));
        if size > MAX_DECLARED_ELEMENTS as u128 {
            let what = what.to_string();
            let limit = MAX_DECLARED_ELEMENTS;
            self.error(InstErrorKind::TooLarge { what, size, limit }, span);
            return None;
        }
        Some(size as usize)
    }

    /// A range `a:b` or `a:s:b` whose element count is within the size limit (its bounds
    /// are evaluated first, so `1:1000000000` is refused before the vector is built).
    /// Anything else passes; the evaluator reports bounds that are not numbers.
    pub(crate) fn range_within_limit(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<()> {
        let ExprKind::Range { start, step, stop } = &e.kind else {
            return Some(());
        };
        // Quietly: bounds that cannot be evaluated are reported where the range is.
        let number = |inst: &Self, x: &Expr| match inst.evaluate_quietly(x, scope, locals) {
            Ok(Value::Integer(i)) => Some(i as f64),
            Ok(Value::Real(r)) => Some(r),
            _ => None,
        };
        let (Some(a), Some(b)) = (number(self, start), number(self, stop)) else {
            return Some(());
        };
        let s = match step {
            Some(step) => number(self, step).unwrap_or(0.0),
            None => 1.0,
        };
        let count = ((b - a) / s).floor() + 1.0;
        if s != 0.0 && (count.is_nan() || count > MAX_DECLARED_ELEMENTS as f64) {
            let size = if count.is_finite() {
                count as u128
            } else {
                u128::MAX
            };
            let limit = MAX_DECLARED_ELEMENTS;
            let what = "this range".to_string();
            self.error(InstErrorKind::TooLarge { what, size, limit }, e.span);
            return None;
        }
        Some(())
    }

    /// A subscript's indices, with `end` standing for the size of the dimension: one
    /// Integer, or a vector of Integers (`{1, 3}`, `2:end`; then `true`, spec 10.5).
    pub(crate) fn indices_with_end(
        &mut self,
        e: &'a Expr,
        size: usize,
        scope: Scope,
        locals: &Locals,
    ) -> Option<(Vec<i64>, bool)> {
        let replaced;
        let e = if contains_end(e) {
            replaced = replace_end(e, size);
            &replaced
        } else {
            e
        };
        let value = self.structural(e, scope, locals, "a subscript")?;
        let integers = match &value {
            Value::Array(a) if a.dims().len() == 1 => a
                .elements()
                .iter()
                .map(subscript_position)
                .collect::<Option<Vec<i64>>>(),
            scalar => match subscript_position(scalar) {
                Some(i) => return Some((vec![i], false)),
                None => None,
            },
        };
        if let Some(integers) = integers {
            return Some((integers, true));
        }
        let reason = format!(
            "it is {}, not an Integer or a vector of Integers",
            value.type_text()
        );
        let what = "a subscript".to_string();
        self.error(InstErrorKind::NotStructural { what, reason }, e.span);
        None
    }

    pub(crate) fn structural_integer(
        &mut self,
        e: &Expr,
        scope: Scope,
        locals: &Locals,
        what: &str,
    ) -> Option<i64> {
        match self.structural(e, scope, locals, what)? {
            Value::Integer(i) => Some(i),
            other => {
                let reason = format!("it is {}, not an Integer", other.type_text());
                self.error(
                    InstErrorKind::NotStructural {
                        what: what.to_string(),
                        reason,
                    },
                    e.span,
                );
                None
            }
        }
    }

    /// Evaluates `e` now without recording anything (a cycle is an error like another).
    pub(crate) fn evaluate_quietly(
        &self,
        e: &Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Result<Value, eval::EvalError> {
        let env = TreeEnv::new(self, locals);
        eval::eval(e, env.scope_id(scope), &env)
    }

    /// Whether `e` calls the constructor of an external object (`Table(...)` where `Table`
    /// extends `ExternalObject`).
    pub(crate) fn calls_external_object(&self, e: &Expr, scope: Scope) -> bool {
        let ExprKind::Call {
            function: crate::syntax::ast::CallTarget::Ref(function),
            ..
        } = &e.kind
        else {
            return false;
        };
        let locals = Locals::default();
        let env = TreeEnv::new(self, &locals);
        let found = env.function(env.scope_id(scope), function);
        found.is_some_and(|(def, _)| eval::tables::object::is_external_object(def))
    }

    /// Evaluates `e` now; an error is recorded and gives `None`.
    pub(crate) fn structural(
        &mut self,
        e: &Expr,
        scope: Scope,
        locals: &Locals,
        what: &str,
    ) -> Option<Value> {
        let (result, cycle, reads) = {
            let env = TreeEnv::new(self, locals);
            let result = eval::eval(e, env.scope_id(scope), &env);
            (result, env.cycle.into_inner(), env.reads.into_inner())
        };
        match result {
            Ok(v) => {
                let uses = reads.into_iter().map(|id| (id, what.to_string()));
                self.structural_uses.extend(uses);
                Some(v)
            }
            Err(_) if cycle.is_some() => {
                let cycle = cycle.unwrap_or_default();
                self.error(InstErrorKind::CyclicBindings { cycle }, e.span);
                None
            }
            Err(error) => {
                let span = if error.span.end > 0 {
                    error.span
                } else {
                    e.span
                };
                self.error(
                    InstErrorKind::Evaluation {
                        what: what.to_string(),
                        error,
                    },
                    span,
                );
                None
            }
        }
    }

    /// The modifier of one array element: an array literal value gives element `index` (of
    /// an array declared with `dims`) its own entry, and so does the value of a modified
    /// element that is not `each`; another array expression is picked from when it is
    /// translated. The `each` of the declaration's own modifier (`s[2](each w = {0, 1, 0})`
    /// arriving at `Real w[3]`) was spent on the arrays around it: it does not stop `w`'s
    /// value being split over `w`'s own elements (spec 7.2.5).
    pub(crate) fn modifier_for_element(
        &self,
        modifier: &Modifier<'a>,
        index: &[usize],
        dims: &[usize],
    ) -> Modifier<'a> {
        let mut m = modifier.clone();
        if !index.is_empty() {
            m.value = m.value.and_then(|v| element_of(v, index, dims));
            m.children = children_for_element(m.children, index, dims);
        }
        m
    }
}

/// The modifiers of the elements of one array element's class: a value given `each` is
/// the whole value of every element; another is split as the declaration's own.
fn children_for_element<'a>(
    children: Vec<(String, Modifier<'a>, Span)>,
    index: &[usize],
    dims: &[usize],
) -> Vec<(String, Modifier<'a>, Span)> {
    children
        .into_iter()
        .map(|(name, mut child, span)| {
            if !child.each {
                child.value = child.value.and_then(|v| element_of(v, index, dims));
            }
            child.children = children_for_element(child.children, index, dims);
            (name, child, span)
        })
        .collect()
}

/// Element `index` of an array literal value; another value is picked from later (a scalar
/// one applies to every element).
fn element_of<'a>(mut v: ModValue<'a>, index: &[usize], dims: &[usize]) -> Option<ModValue<'a>> {
    if !v.pick.is_empty() {
        v.pick.extend_from_slice(index);
        v.dims.extend_from_slice(dims);
        return Some(v);
    }
    for (k, &i) in index.iter().enumerate() {
        match &v.expr.kind {
            ExprKind::Array(items) if i <= items.len() => v.expr = &items[i - 1],
            ExprKind::Array(_) => return None,
            _ => {
                v.pick = index[k..].to_vec();
                v.dims = dims[k..].to_vec();
                return Some(v);
            }
        }
    }
    Some(v)
}

/// The element a [`ModValue`] picks from the value of its whole expression: a scalar value
/// applies to every element.
pub(crate) fn picked(value: Value, pick: &[usize], dims: &[usize]) -> Result<Value, Vec<usize>> {
    let Value::Array(array) = value else {
        return Ok(value);
    };
    if pick.is_empty() {
        return Ok(Value::Array(array));
    }
    if array.dims() != dims {
        return Err(array.dims().to_vec());
    }
    let at = pick
        .iter()
        .zip(dims)
        .fold(0, |acc, (i, d)| acc * d + (i - 1));
    Ok(array.elements()[at].clone())
}

fn contains_end(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::End => true,
        ExprKind::Unary { operand, .. } => contains_end(operand),
        ExprKind::Binary { lhs, rhs, .. } => contains_end(lhs) || contains_end(rhs),
        ExprKind::Range { start, step, stop } => {
            contains_end(start) || step.as_deref().is_some_and(contains_end) || contains_end(stop)
        }
        ExprKind::Array(items) => items.iter().any(contains_end),
        _ => false,
    }
}

fn replace_end(e: &Expr, size: usize) -> Expr {
    let kind = match &e.kind {
        ExprKind::End => ExprKind::Integer(size.to_string()),
        ExprKind::Unary { op, operand } => ExprKind::Unary {
            op: *op,
            operand: Box::new(replace_end(operand, size)),
        },
        ExprKind::Binary { op, lhs, rhs } => ExprKind::Binary {
            op: *op,
            lhs: Box::new(replace_end(lhs, size)),
            rhs: Box::new(replace_end(rhs, size)),
        },
        ExprKind::Range { start, step, stop } => ExprKind::Range {
            start: Box::new(replace_end(start, size)),
            step: step.as_ref().map(|s| Box::new(replace_end(s, size))),
            stop: Box::new(replace_end(stop, size)),
        },
        ExprKind::Array(items) => {
            ExprKind::Array(items.iter().map(|x| replace_end(x, size)).collect())
        }
        other => other.clone(),
    };
    Expr::new(kind, e.span)
}

/// The 1-based position a scalar subscript names (spec 10.5): an Integer itself, a Boolean
/// `false` 1 and `true` 2, an enumeration literal its ordinal.
fn subscript_position(v: &Value) -> Option<i64> {
    match v {
        Value::Integer(i) => Some(*i),
        Value::Boolean(b) => Some(i64::from(*b) + 1),
        Value::Enum { index, .. } => Some(i64::from(*index)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::Array;

    fn matrix() -> Value {
        let elements = (1..=6).map(Value::Integer).collect();
        Value::Array(Array::new(vec![2, 3], elements).unwrap())
    }

    #[test]
    fn an_element_is_picked_row_major_from_a_whole_array_value() {
        assert_eq!(picked(matrix(), &[2, 1], &[2, 3]), Ok(Value::Integer(4)));
        assert_eq!(picked(matrix(), &[1, 3], &[2, 3]), Ok(Value::Integer(3)));
    }

    #[test]
    fn a_scalar_applies_to_every_element_and_a_wrong_size_is_reported() {
        assert_eq!(picked(Value::Integer(7), &[2], &[3]), Ok(Value::Integer(7)));
        assert_eq!(picked(matrix(), &[1], &[3]), Err(vec![2, 3]));
    }
}
