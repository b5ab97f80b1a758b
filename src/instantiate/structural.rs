//! Values that fix the structure of the model, known at compile time (spec 4.5, 8.3.3):
//! array sizes, conditions of conditional components and of if-equations, for-ranges and
//! subscripts. They are evaluated by `eval` on the AST, with names resolved through the
//! instance tree: a parameter's value is its binding, evaluated in the scope it was written
//! in, and a binding that needs itself is reported as a cycle.

use std::cell::{Cell, RefCell};

use crate::eval::{self, Array, Env, EvalError, EvalErrorKind, ScopeId, Value};
use crate::library::ClassId;
use crate::syntax::ast::{ClassDef, ComponentRef, Expr, ExprKind, Span, Variability};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::modifier::{ModValue, Modifier, Scope};
use super::tree::{InstanceId, InstanceKind};

/// Elements one array declaration may have: every element becomes an instance (and each
/// scalar a flat variable), so `Real x[1000000000]` is refused before anything is allocated.
pub(crate) const MAX_DECLARED_ELEMENTS: usize = 1_000_000;

/// Scope ids handed to the evaluator: an instance, or (high bit set) a class alone.
const CLASS_SCOPE: u32 = 1 << 31;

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
            Value::Integer(i) => return Some((vec![*i], false)),
            Value::Array(a) if a.dims().len() == 1 => a
                .elements()
                .iter()
                .map(|v| match v {
                    Value::Integer(i) => Some(*i),
                    _ => None,
                })
                .collect::<Option<Vec<i64>>>(),
            _ => None,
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

    /// The modifier of one array element: an array literal value that is not `each` gives
    /// element `index` (of an array declared with `dims`) its own entry; another array
    /// expression is picked from when it is translated.
    pub(crate) fn modifier_for_element(
        &self,
        modifier: &Modifier<'a>,
        index: &[usize],
        dims: &[usize],
    ) -> Modifier<'a> {
        let mut m = modifier.clone();
        if !index.is_empty() {
            m.value = m.value.and_then(|v| {
                if m.each {
                    Some(v)
                } else {
                    element_of(v, index, dims)
                }
            });
            m.children = m
                .children
                .into_iter()
                .map(|(name, child, span)| {
                    (name, self.modifier_for_element(&child, index, dims), span)
                })
                .collect();
        }
        m
    }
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

fn not_constant(what: &str, span: Span) -> EvalError {
    EvalError {
        kind: EvalErrorKind::NotConstant {
            what: what.to_string(),
        },
        span,
        calls: Vec::new(),
    }
}

/// The instance tree as the evaluator's environment.
struct TreeEnv<'i, 'a> {
    inst: &'i Instantiator<'a>,
    locals: &'i Locals,
    /// Parameters whose binding is being evaluated, innermost last.
    stack: RefCell<Vec<InstanceId>>,
    /// The first cycle of bindings met, by name, closed (`n -> m -> n`).
    cycle: RefCell<Option<Vec<String>>>,
    /// The parameters and constants whose values the evaluation read.
    reads: RefCell<Vec<InstanceId>>,
    /// Package constants being evaluated (`constant Integer n = m; constant Integer m = n;`
    /// must end).
    constants: Cell<usize>,
}

impl<'i, 'a> TreeEnv<'i, 'a> {
    /// An evaluation environment that has read nothing yet.
    fn new(inst: &'i Instantiator<'a>, locals: &'i Locals) -> Self {
        TreeEnv {
            inst,
            locals,
            stack: RefCell::new(Vec::new()),
            cycle: RefCell::new(None),
            reads: RefCell::new(Vec::new()),
            constants: Cell::new(0),
        }
    }
}

impl TreeEnv<'_, '_> {
    /// A constant of an enclosing or imported package (`n`, `P.n`): its binding evaluated
    /// in the package that declares it (`Real x[P.n]` needs its value now).
    fn package_constant(
        &self,
        instance: Option<InstanceId>,
        class: Option<ClassId>,
        name: &ComponentRef,
    ) -> Result<Option<Value>, EvalError> {
        let Some(found) = class.and_then(|c| self.inst.package_constant_binding(instance, c, name))
        else {
            return Ok(None);
        };
        let (owner, binding) = found;
        if self.constants.get() > 64 {
            return Err(not_constant(
                "a package constant whose binding needs itself",
                name.span,
            ));
        }
        self.constants.set(self.constants.get() + 1);
        let value = eval::eval(binding, ScopeId(owner.0 | CLASS_SCOPE), self);
        self.constants.set(self.constants.get() - 1);
        value.map(Some)
    }

    fn scope_id(&self, scope: Scope) -> ScopeId {
        match scope.instance {
            Some(i) => ScopeId(i.0),
            None => ScopeId(scope.class.0 | CLASS_SCOPE),
        }
    }

    fn scope_of(&self, id: ScopeId) -> (Option<InstanceId>, Option<ClassId>) {
        if id.0 & CLASS_SCOPE != 0 {
            (None, Some(ClassId(id.0 & !CLASS_SCOPE)))
        } else {
            let instance = InstanceId(id.0);
            (Some(instance), self.inst.class_of(instance))
        }
    }

    /// The value of a scalar parameter or constant instance, remembered as read.
    fn value_of(&self, id: InstanceId, span: Span) -> Result<Option<Value>, EvalError> {
        let value = self.binding_value(id, span);
        if value.is_ok() {
            self.reads.borrow_mut().push(id);
        }
        value
    }

    /// The value of a scalar parameter or constant instance: its binding, evaluated where it
    /// was written.
    fn binding_value(&self, id: InstanceId, span: Span) -> Result<Option<Value>, EvalError> {
        let instance = self.inst.instance(id);
        let constant = matches!(
            instance.prefix.variability,
            Some(Variability::Parameter | Variability::Constant)
        );
        if !constant {
            return Err(not_constant(
                &format!("`{}` is not a parameter or constant", instance.path),
                span,
            ));
        }
        let Some(value) = &instance.modifier.value else {
            return Err(not_constant(
                &format!("parameter `{}` has no value", instance.path),
                span,
            ));
        };
        if let Some(at) = self.stack.borrow().iter().position(|&i| i == id) {
            let stack = self.stack.borrow();
            let mut cycle: Vec<String> = stack[at..]
                .iter()
                .map(|i| self.inst.instance(*i).path.clone())
                .collect();
            cycle.push(instance.path.clone());
            self.cycle.borrow_mut().get_or_insert(cycle);
            return Err(not_constant(
                "a parameter whose binding depends on itself",
                span,
            ));
        }
        if let Some(known) = self.inst.structural_values.borrow().get(&id) {
            return Ok(Some(known.clone()));
        }
        if !value.field.is_empty() {
            return self.field_of_record(id, value, span);
        }
        self.stack.borrow_mut().push(id);
        let result = eval::eval(value.expr, self.scope_id(value.scope), self).and_then(|v| {
            picked(v, &value.pick, &value.dims).map_err(|found| EvalError {
                kind: EvalErrorKind::DeclaredSize {
                    name: instance.path.clone(),
                    declared: value.dims.iter().map(|&d| Some(d)).collect(),
                    found,
                },
                span: value.expr.span,
                calls: Vec::new(),
            })
        });
        self.stack.borrow_mut().pop();
        if let Ok(v) = &result {
            self.inst
                .structural_values
                .borrow_mut()
                .insert(id, v.clone());
        }
        result.map(Some)
    }
}

impl TreeEnv<'_, '_> {
    /// The value of a field given by a whole record component (`parameter R r = r0`): the
    /// value of the same field of that component.
    fn field_of_record(
        &self,
        id: InstanceId,
        value: &ModValue<'_>,
        span: Span,
    ) -> Result<Option<Value>, EvalError> {
        if value.pick.is_empty() && !matches!(value.expr.kind, ExprKind::Ref(_)) {
            // A call returning a record, an if-expression or a constructor: the whole
            // value evaluated, the field taken from it.
            let whole = eval::eval(value.expr, self.scope_id(value.scope), self)?;
            return Ok(whole.field_path(&value.field));
        }
        let found = match (&value.expr.kind, value.scope.instance) {
            (ExprKind::Ref(r), Some(start)) if value.pick.is_empty() => {
                let record = self.inst.find_scalar(start, r);
                value.field.iter().fold(record, |at, f| {
                    at.and_then(|at| {
                        self.inst
                            .instance(at)
                            .children
                            .iter()
                            .copied()
                            .find(|&c| self.inst.instance(c).name == *f)
                    })
                })
            }
            _ => None,
        };
        match found {
            Some(field) if field != id => self.value_of(field, span),
            _ => Err(not_constant(
                &format!(
                    "the value of `{}` comes from a record that is not known when compiling",
                    self.inst.instance(id).path
                ),
                span,
            )),
        }
    }
}

impl Env for TreeEnv<'_, '_> {
    fn variable(&self, scope: ScopeId, name: &ComponentRef) -> Result<Option<Value>, EvalError> {
        if let [only] = name.parts.as_slice()
            && let Some(i) = self
                .locals
                .get(&only.ident.name)
                .filter(|_| only.subscripts.is_empty())
        {
            return Ok(Some(Value::Integer(i)));
        }
        let (instance, class) = self.scope_of(scope);
        let found = instance.and_then(|start| self.inst.find_value_instances(start, name));
        let Some((dims, ids)) = found else {
            let literal = class.and_then(|c| self.inst.enumeration_value(instance, c, name));
            if literal.is_some() {
                return Ok(literal);
            }
            return self.package_constant(instance, class, name);
        };
        if ids
            .iter()
            .any(|&id| !matches!(self.inst.instance(id).kind, InstanceKind::Scalar(_)))
        {
            return Err(not_constant(
                &format!("`{}` is a record or connector", name_text(name)),
                name.span,
            ));
        }
        if dims.is_empty() {
            return self.value_of(ids[0], name.span);
        }
        let mut elements = Vec::new();
        for id in ids {
            match self.value_of(id, name.span)? {
                Some(v) => elements.push(v),
                None => return Ok(None),
            }
        }
        Ok(Array::new(dims, elements).map(Value::Array))
    }

    fn function(&self, scope: ScopeId, name: &ComponentRef) -> Option<(&ClassDef, ScopeId)> {
        let (instance, _) = self.scope_of(scope);
        match self.inst.function_through_component(instance, name) {
            Some(Ok(c)) => return Some((self.inst.library.def(c)?, ScopeId(c.0 | CLASS_SCOPE))),
            Some(Err(_)) => return None,
            None => {}
        }
        self.class(scope, &name.as_name(name.parts.len()))
    }

    /// Any class visible from `scope`, redeclared classes of the instance first.
    fn class(
        &self,
        scope: ScopeId,
        name: &crate::syntax::ast::Name,
    ) -> Option<(&ClassDef, ScopeId)> {
        let (instance, class) = self.scope_of(scope);
        let found = match class {
            Some(c) => self.inst.class_in_scope(instance, c, name)?,
            None => self.inst.lookup.class(None, name)?,
        };
        match found {
            super::lookup::TypeRef::Class(c) => {
                Some((self.inst.library.def(c)?, ScopeId(c.0 | CLASS_SCOPE)))
            }
            super::lookup::TypeRef::Builtin(_) => None,
        }
    }

    /// The dimensions of an array variable (a state's too): `size(x, 1)` needs no value.
    /// The declaration being sized too (`size(A, 1)` in `A[:, size(A, 1)] = ...`).
    fn dims(&self, scope: ScopeId, name: &ComponentRef) -> Option<Vec<usize>> {
        let (instance, _) = self.scope_of(scope);
        let found = self.inst.find_value_instances(instance?, name);
        let own = || match name.parts.as_slice() {
            [only] => self.inst.own_dims(instance?, &only.ident.name),
            _ => None,
        };
        found.map(|(dims, _)| dims).or_else(own)
    }
}

fn name_text(r: &ComponentRef) -> String {
    r.parts
        .iter()
        .map(|p| p.ident.name.as_str())
        .collect::<Vec<_>>()
        .join(".")
}

#[cfg(test)]
mod tests {
    use super::*;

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
