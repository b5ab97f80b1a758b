//! The instance tree as the evaluator's environment (`eval::Env`): names in an expression
//! evaluated when compiling resolve through the instances, a parameter's value is its
//! binding evaluated in the scope it was written in, package constants and functions are
//! found through the library. Reads the instance tree and the library; records the
//! parameters read and the first cycle of bindings met, and changes nothing else.

use std::cell::{Cell, RefCell};

use crate::eval::{self, Array, Env, EvalError, EvalErrorKind, ScopeId, Value};
use crate::library::ClassId;
use crate::syntax::ast::{ClassDef, ComponentRef, ExprKind, Span, Variability};

use super::Instantiator;
use super::expr::Locals;
use super::modifier::{ModValue, Scope};
use super::structural::picked;
use super::tree::{InstanceId, InstanceKind};

/// Scope ids handed to the evaluator: an instance, or (high bit set) a class alone, or
/// (next bit set) an index into the environment's table of instances met in a class
/// other than their own: text inherited from a base class (`extends PartialNoise`)
/// resolves names from the base, where its imports are (imports are not inherited,
/// spec 13.2.1), and components from the instance.
const CLASS_SCOPE: u32 = 1 << 31;
const WRITTEN_IN: u32 = 1 << 30;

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
pub(super) struct TreeEnv<'i, 'a> {
    inst: &'i Instantiator<'a>,
    locals: &'i Locals,
    /// Parameters whose binding is being evaluated, innermost last.
    stack: RefCell<Vec<InstanceId>>,
    /// The first cycle of bindings met, by name, closed (`n -> m -> n`).
    pub(super) cycle: RefCell<Option<Vec<String>>>,
    /// The parameters and constants whose values the evaluation read.
    pub(super) reads: RefCell<Vec<InstanceId>>,
    /// Package constants being evaluated (`constant Integer n = m; constant Integer m = n;`
    /// must end).
    constants: Cell<usize>,
    /// The scopes of instances written in an inherited class (see [`WRITTEN_IN`]).
    written_in: RefCell<Vec<(InstanceId, ClassId)>>,
}

impl<'i, 'a> TreeEnv<'i, 'a> {
    /// An evaluation environment that has read nothing yet.
    pub(super) fn new(inst: &'i Instantiator<'a>, locals: &'i Locals) -> Self {
        TreeEnv {
            inst,
            locals,
            stack: RefCell::new(Vec::new()),
            cycle: RefCell::new(None),
            reads: RefCell::new(Vec::new()),
            constants: Cell::new(0),
            written_in: RefCell::new(Vec::new()),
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

    pub(super) fn scope_id(&self, scope: Scope) -> ScopeId {
        match scope.instance {
            Some(i) if self.inst.class_of(i).is_none_or(|c| c == scope.class) => ScopeId(i.0),
            Some(i) => {
                let mut table = self.written_in.borrow_mut();
                let at = match table.iter().position(|&e| e == (i, scope.class)) {
                    Some(at) => at,
                    None => {
                        table.push((i, scope.class));
                        table.len() - 1
                    }
                };
                ScopeId(at as u32 | WRITTEN_IN)
            }
            None => ScopeId(scope.class.0 | CLASS_SCOPE),
        }
    }

    fn scope_of(&self, id: ScopeId) -> (Option<InstanceId>, Option<ClassId>) {
        if id.0 & CLASS_SCOPE != 0 {
            (None, Some(ClassId(id.0 & !CLASS_SCOPE)))
        } else if id.0 & WRITTEN_IN != 0 {
            let (i, c) = self.written_in.borrow()[(id.0 & !WRITTEN_IN) as usize];
            (Some(i), Some(c))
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
    fn cardinality(
        &self,
        scope: ScopeId,
        connector: &ComponentRef,
    ) -> Option<Result<Value, EvalError>> {
        let instance = self.scope_of(scope).0?;
        let path = super::cardinality::literal_path(connector)?;
        if !self.inst.names_connector(instance, &path) {
            return None;
        }
        Some(match self.inst.cardinality_of(instance, &path) {
            Ok(n) => Ok(Value::Integer(n)),
            Err(what) => Err(not_constant(&what, connector.span)),
        })
    }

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
