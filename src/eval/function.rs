//! Calls of user functions and record constructors (specification chapter 12).
//!
//! Reads a function's (or record's) class, gathered by `class` (components, with `extends`
//! followed through the environment, and algorithm sections). Binds the arguments to the inputs
//! (positional, then named, then defaults, which may use other inputs), declares outputs and
//! protected variables, runs the algorithm and returns the outputs in declaration order. A
//! scalar input given an array makes a vectorised call, one call per element. `external`
//! functions are not run (`external "builtin"` ones are the built-ins they name; the MSL's
//! table, string and stream C functions run natively: `tables`, `strings_call`).

use super::arrays::{self, check_size};
use super::class::{self, Body, Decl};
use super::error::EvalErrorKind;
use super::machine::{Local, Machine, Role};
use super::statements::Flow;
use super::tables;
use super::types::{self, VarType};
use super::{Array, EvalError, MAX_CALL_DEPTH, ScopeId, Value};
use crate::syntax::ast::{ClassDef, ClassKind, External, Ident, Name, Span, Subscript};

/// A call to run: the class, the scope its names are looked up in, the arguments and where
/// the call is written.
pub(crate) struct Call<'a> {
    pub(crate) def: &'a ClassDef,
    pub(crate) scope: ScopeId,
    pub(crate) args: Vec<Value>,
    pub(crate) named: Vec<(String, Value)>,
    pub(crate) span: Span,
}

impl Machine<'_> {
    /// Runs a call; returns the outputs (a record constructor returns the record).
    pub(crate) fn call_user(&mut self, call: Call) -> Result<Vec<Value>, EvalError> {
        let name = call.def.name.name.to_string();
        let at = |kind| EvalError::new(kind, call.span);
        if self.depth >= MAX_CALL_DEPTH {
            let depth = MAX_CALL_DEPTH;
            return Err(at(EvalErrorKind::RecursionTooDeep {
                function: name,
                depth,
            }));
        }
        if let Some(ctor) = tables::object::constructor(call.def) {
            let scope = self.constructor_scope(call.scope, call.span);
            return self.call_user(Call {
                def: ctor,
                scope,
                ..call
            });
        }
        let record = matches!(call.def.kind, ClassKind::Record | ClassKind::OperatorRecord);
        if !record && !matches!(call.def.kind, ClassKind::Function { .. }) {
            let kind = call.def.kind.keyword().to_string();
            return Err(at(EvalErrorKind::NotAFunction { name, kind }));
        }
        let body = class::body_of(self.env, call.def, call.scope, name, record)?;
        if let Some(ext) = body
            .external
            .filter(|e| !class::is_builtin_external(e) && !tables::external::runs_natively(e))
            .filter(|e| !super::strings::runs_natively(e))
        {
            let name = body.name.clone();
            return Err(EvalError::new(
                EvalErrorKind::ExternalFunction { name },
                ext.span,
            ));
        }
        let slots = bind(&body, call.args, call.named).map_err(at)?;
        match self.vectorized(&body, &slots, call.span) {
            Some(result) => result,
            None => self.run(&body, slots, call.span),
        }
    }

    /// A call with arrays for scalar inputs: one call per element, the first outputs
    /// gathered into an array. `None` when the call is not vectorised.
    fn vectorized(
        &mut self,
        body: &Body,
        slots: &[Option<Value>],
        span: Span,
    ) -> Option<Result<Vec<Value>, EvalError>> {
        let inputs = body.decls.iter().filter(|d| d.role == Role::Input);
        let spread: Vec<usize> = inputs
            .zip(slots)
            .enumerate()
            .filter(|(_, (d, slot))| d.dims.is_empty() && matches!(slot, Some(Value::Array(_))))
            .map(|(i, _)| i)
            .collect();
        let first = *spread.first()?;
        if body.record {
            return None;
        }
        let shape = slots[first].as_ref()?.dims().to_vec();
        for &i in &spread {
            let dims = slots[i].as_ref().map_or(&[][..], |v| v.dims());
            if dims != shape.as_slice() {
                let op = format!("the vectorised call of `{}`", body.name);
                let kind = EvalErrorKind::ShapeMismatch {
                    op,
                    lhs: shape,
                    rhs: dims.to_vec(),
                };
                return Some(Err(EvalError::new(kind, span)));
            }
        }
        Some(self.run_each(body, slots, &spread, shape, span))
    }

    fn run_each(
        &mut self,
        body: &Body,
        slots: &[Option<Value>],
        spread: &[usize],
        shape: Vec<usize>,
        span: Span,
    ) -> Result<Vec<Value>, EvalError> {
        let count = shape.iter().product::<usize>();
        let mut results = Vec::with_capacity(count);
        for k in 0..count {
            let mut one = slots.to_vec();
            for &i in spread {
                if let Some(Value::Array(a)) = &slots[i] {
                    one[i] = a.elements().get(k).cloned();
                }
            }
            let outputs = self.run(body, one, span)?;
            let Some(first) = outputs.into_iter().next() else {
                let function = body.name.clone();
                return Err(EvalError::new(EvalErrorKind::NoOutput { function }, span));
            };
            results.push(first);
        }
        let value = arrays::combine(shape, results, "the results of a vectorised call");
        Ok(vec![value.map_err(|k| EvalError::new(k, span))?])
    }

    /// Runs the body with bound inputs, in a machine of its own.
    fn run(
        &mut self,
        body: &Body,
        slots: Vec<Option<Value>>,
        span: Span,
    ) -> Result<Vec<Value>, EvalError> {
        let mut m = Machine::new(self.env, self.scope);
        m.depth = self.depth + 1;
        m.function = Some(body.name.clone());
        m.declare(body, slots, span)?;
        if let Some(ext) = body.external.filter(|e| super::strings::runs_natively(e)) {
            m.native_external(body, ext, span)?;
            return m.results(body, span);
        }
        if let Some(ext) = body.external {
            return m.builtin_external(body, ext, span).map(|v| vec![v]);
        }
        for (statements, scope) in &body.algorithms {
            m.scope = *scope;
            if let Flow::Return = m.exec_block(statements)? {
                break;
            }
        }
        m.results(body, span)
    }

    /// Declares all variables: inputs from the arguments or their defaults, then outputs and
    /// protected variables from their bindings.
    fn declare(
        &mut self,
        body: &Body,
        slots: Vec<Option<Value>>,
        span: Span,
    ) -> Result<(), EvalError> {
        for d in &body.decls {
            let ty = types::resolve(self.env, d.scope, d.type_name).ty;
            let value = None;
            let (name, role) = (d.name.to_string(), d.role);
            let sizes = None;
            self.locals.push(Local {
                name,
                value,
                role,
                ty,
                sizes,
            });
        }
        let inputs: Vec<usize> = (0..body.decls.len())
            .filter(|&i| body.decls[i].role == Role::Input)
            .collect();
        for (slot, &pos) in slots.into_iter().zip(&inputs) {
            if let Some(v) = slot {
                let value = self.typed(pos, v, body, span)?;
                self.locals[pos].value = Some(value);
            }
        }
        self.input_defaults(body, &inputs, span)?;
        for &pos in &inputs {
            self.check_size(body, pos, span)?;
        }
        for (pos, d) in body.decls.iter().enumerate() {
            if d.role != Role::Input {
                self.initialize(d, pos, body)?;
            }
        }
        Ok(())
    }

    /// `v` converted to the type of local `pos`.
    fn typed(&self, pos: usize, v: Value, body: &Body, span: Span) -> Result<Value, EvalError> {
        let what = || format!("`{}` of `{}`", self.locals[pos].name, body.name);
        types::coerce(&self.locals[pos].ty, v, what).map_err(|k| EvalError::new(k, span))
    }

    /// Evaluates the defaults of inputs without arguments. A default may use other inputs,
    /// also ones declared after it: defaults waiting for another are retried.
    fn input_defaults(
        &mut self,
        body: &Body,
        inputs: &[usize],
        span: Span,
    ) -> Result<(), EvalError> {
        let mut pending: Vec<usize> = inputs
            .iter()
            .copied()
            .filter(|&p| self.locals[p].value.is_none())
            .collect();
        if let Some(&p) = pending.iter().find(|&&p| body.decls[p].binding.is_none()) {
            let (function, name) = (body.name.clone(), body.decls[p].name.to_string());
            let kind = EvalErrorKind::MissingArgument { function, name };
            return Err(EvalError::new(kind, span));
        }
        while !pending.is_empty() {
            let mut waiting = Vec::new();
            let mut blocked = None;
            for &p in &pending {
                let d = &body.decls[p];
                self.scope = d.scope;
                match d.binding.map(|b| self.eval(b)) {
                    Some(Ok(v)) => self.locals[p].value = Some(self.typed(p, v, body, span)?),
                    Some(Err(e)) if self.waits_for(&e, &pending) => {
                        waiting.push(p);
                        blocked = Some(e);
                    }
                    Some(Err(e)) => return Err(e),
                    None => {}
                }
            }
            if waiting.len() == pending.len() {
                return blocked.map_or(Ok(()), Err);
            }
            pending = waiting;
        }
        Ok(())
    }

    /// Whether `e` says that one of the `pending` inputs has no value yet.
    fn waits_for(&self, e: &EvalError, pending: &[usize]) -> bool {
        let EvalErrorKind::Unassigned { name } = &e.kind else {
            return false;
        };
        e.calls.is_empty() && pending.iter().any(|&p| &self.locals[p].name == name)
    }

    /// The declared sizes of `d`; `None` for `:`. A type name as size (`Boolean`, an
    /// enumeration) counts its values.
    fn declared_dims(&mut self, d: &Decl) -> Result<Vec<Option<usize>>, EvalError> {
        let mut dims = Vec::with_capacity(d.dims.len());
        for sub in &d.dims {
            let Subscript::Expr(e) = sub else {
                dims.push(None);
                continue;
            };
            self.scope = d.scope;
            let value = match &e.kind {
                crate::syntax::ast::ExprKind::Ref(r) if self.local_of(r).is_none() => {
                    self.type_size(r).map(|n| Value::Integer(n as i64))
                }
                _ => None,
            };
            let value = match value {
                Some(v) => v,
                None => self.eval(e)?,
            };
            match value.as_integer().and_then(|n| usize::try_from(n).ok()) {
                Some(n) => dims.push(Some(n)),
                None => {
                    let what = format!("the size of `{}`", d.name);
                    let kind = super::error::wrong_type(what, "an Integer >= 0", value.to_string());
                    return Err(EvalError::new(kind, e.span));
                }
            }
        }
        Ok(dims)
    }

    /// Evaluates the declared sizes of local `pos` and keeps them for later assignments
    /// (when its type is known).
    fn declare_sizes(&mut self, d: &Decl, pos: usize) -> Result<Vec<Option<usize>>, EvalError> {
        let declared = self.declared_dims(d)?;
        if self.locals[pos].ty != VarType::Unknown {
            self.locals[pos].sizes = Some(declared.clone());
        }
        Ok(declared)
    }

    /// Checks the value of local `pos` against its declared sizes.
    fn check_size(&mut self, body: &Body, pos: usize, span: Span) -> Result<(), EvalError> {
        let d = &body.decls[pos];
        let declared = self.declare_sizes(d, pos)?;
        let found = self.locals[pos]
            .value
            .as_ref()
            .map_or(Vec::new(), |v| v.dims().to_vec());
        if self.locals[pos].value.is_none() || types::fits(&declared, &found) {
            return Ok(());
        }
        let name = format!("{}.{}", body.name, d.name);
        let kind = EvalErrorKind::DeclaredSize {
            name,
            declared,
            found,
        };
        Err(EvalError::new(kind, span))
    }

    /// An output or protected variable: its binding, or for an array with known sizes its
    /// elements' default, or for a record the record's defaults; else no value yet.
    fn initialize(&mut self, d: &Decl, pos: usize, body: &Body) -> Result<(), EvalError> {
        self.scope = d.scope;
        if let Some(binding) = d.binding {
            let v = self.eval(binding)?;
            self.locals[pos].value = Some(self.typed(pos, v, body, binding.span)?);
            return self.check_size(body, pos, binding.span);
        }
        let dims = self.declare_sizes(d, pos)?;
        let Some(dims) = dims.into_iter().collect::<Option<Vec<usize>>>() else {
            return Ok(());
        };
        let element = match types::default_element(&self.locals[pos].ty) {
            Some(e) => Some(e),
            None => self.default_record(d),
        };
        let Some(element) = element else {
            return Ok(());
        };
        let value = if dims.is_empty() {
            (self.locals[pos].ty == VarType::Record).then_some(element)
        } else {
            let count = check_size(&dims).map_err(|k| EvalError::new(k, d.span))?;
            Some(Value::Array(Array::from_parts(dims, vec![element; count])))
        };
        self.locals[pos].value = value;
        Ok(())
    }

    /// The value of a record constructor call without arguments, if the record has one.
    fn default_record(&mut self, d: &Decl) -> Option<Value> {
        let (def, scope) = types::resolve(self.env, d.scope, d.type_name).record?;
        let call = Call {
            def,
            scope,
            args: Vec::new(),
            named: Vec::new(),
            span: d.span,
        };
        match self.call_user(call) {
            Ok(values) => values.into_iter().next(),
            Err(_) => self.record_skeleton(def, scope, 0),
        }
    }

    /// The outputs in declaration order, or for a record constructor the record.
    fn results(&mut self, body: &Body, span: Span) -> Result<Vec<Value>, EvalError> {
        let mut fields = Vec::new();
        for (pos, d) in body.decls.iter().enumerate() {
            if !body.record && d.role != Role::Output {
                continue;
            }
            let Some(value) = self.locals[pos].value.take() else {
                let (function, name) = (body.name.clone(), d.name.to_string());
                let kind = EvalErrorKind::OutputNotAssigned { function, name };
                return Err(EvalError::new(
                    kind,
                    if body.record { span } else { d.span },
                ));
            };
            fields.push((d.name.to_string(), value));
        }
        if body.record {
            let type_name = body.name.clone();
            return Ok(vec![Value::Record { type_name, fields }]);
        }
        Ok(fields.into_iter().map(|(_, v)| v).collect())
    }

    /// `external "builtin" y = sin(u);`: the built-in of that name, applied to the inputs
    /// (or to the external call's arguments).
    fn builtin_external(
        &mut self,
        body: &Body,
        ext: &External,
        span: Span,
    ) -> Result<Value, EvalError> {
        let (name, args) = match &ext.call {
            Some(call) => {
                let args = call
                    .args
                    .iter()
                    .map(|a| self.eval(a))
                    .collect::<Result<Vec<_>, _>>()?;
                (call.function.name.to_string(), args)
            }
            None => {
                let inputs = (0..body.decls.len()).filter(|&p| body.decls[p].role == Role::Input);
                let args = inputs
                    .filter_map(|p| self.locals[p].value.clone())
                    .collect();
                (body.name.clone(), args)
            }
        };
        if tables::external::is_table_function(&name) {
            let kind = |e| table_error(&name, e);
            return tables::external::call(&name, &args).map_err(|e| EvalError::new(kind(e), span));
        }
        super::builtins::apply(&name, args, Vec::new()).map_err(|k| EvalError::new(k, span))
    }

    /// The scope of an external object's `constructor` (the class's own scope if the
    /// environment cannot name it).
    fn constructor_scope(&self, scope: ScopeId, span: Span) -> ScopeId {
        let ident = Ident {
            name: "constructor".into(),
            span,
        };
        let name = Name {
            global: false,
            parts: vec![ident],
            span,
        };
        self.env.class(scope, &name).map_or(scope, |(_, s)| s)
    }
}

fn table_error(function: &str, e: tables::external::TableError) -> EvalErrorKind {
    let function = function.to_string();
    match e {
        tables::external::TableError::File { file, table } => EvalErrorKind::TableFile {
            function,
            file,
            table,
        },
        tables::external::TableError::Failed(message) => EvalErrorKind::Table { function, message },
    }
}

/// Positional then named arguments -> one slot per input, in declaration order.
fn bind(
    body: &Body,
    args: Vec<Value>,
    named: Vec<(String, Value)>,
) -> Result<Vec<Option<Value>>, EvalErrorKind> {
    let inputs: Vec<&str> = body
        .decls
        .iter()
        .filter(|d| d.role == Role::Input)
        .map(|d| d.name)
        .collect();
    let function = body.name.clone();
    if args.len() > inputs.len() {
        let (given, expected) = (
            args.len() + named.len(),
            format!("at most {}", inputs.len()),
        );
        return Err(EvalErrorKind::ArgumentCount {
            function,
            given,
            expected,
        });
    }
    let mut slots: Vec<Option<Value>> = vec![None; inputs.len()];
    for (slot, v) in slots.iter_mut().zip(args) {
        *slot = Some(v);
    }
    for (name, v) in named {
        let Some(i) = inputs.iter().position(|n| *n == name) else {
            return Err(EvalErrorKind::UnknownArgument { function, name });
        };
        if slots[i].is_some() {
            return Err(EvalErrorKind::DuplicateArgument { function, name });
        }
        slots[i] = Some(v);
    }
    Ok(slots)
}

/// The numbers of a flat call (every value is a Real in the flat model) as the inputs of
/// `def`, in declaration order: an input declared with literal dimensions takes that many
/// numbers, row-major, as one array (instantiation writes the sizes of `:` inputs in);
/// each number is made a value of its input's type by `convert`. Numbers past the inputs
/// stay Reals.
pub fn inputs_from_numbers(
    def: &ClassDef,
    numbers: &[f64],
    convert: impl Fn(f64, &str) -> Value,
) -> Vec<Value> {
    let mut rest = numbers;
    let mut values = Vec::new();
    for (ty, dims) in input_layout(def) {
        let count: usize = dims.iter().product();
        if dims.is_empty() || count > rest.len() {
            let Some((x, tail)) = rest.split_first() else {
                break;
            };
            values.push(convert(*x, &ty));
            rest = tail;
            continue;
        }
        let (taken, tail) = rest.split_at(count);
        let elements = taken.iter().map(|x| convert(*x, &ty)).collect();
        values.push(Array::new(dims, elements).map_or(Value::Real(f64::NAN), Value::Array));
        rest = tail;
    }
    values.extend(rest.iter().map(|x| Value::Real(*x)));
    values
}

/// The public inputs of `def`: the last part of the type name and the dimensions, each
/// an Integer literal (an input with other dimensions counts as a scalar).
pub(crate) fn input_layout(def: &ClassDef) -> Vec<(String, Vec<usize>)> {
    let inputs = super::function_annotation::declared(def, crate::syntax::ast::Causality::Input);
    (inputs.into_iter())
        .map(|d| (d.ty, d.dims.unwrap_or_default()))
        .collect()
}
