//! The evaluator's state and its walk over expressions: literals, names, subscripts, calls,
//! operators, if-expressions and array constructors.
//!
//! Reads an [`Expr`] and, for names, the machine's local variables (function variables and
//! iterators) and then the [`Env`]. Produces a [`Value`]. The pieces of work live in sibling
//! modules (`ops`, `arrays`, `iterate`, `builtins`, `function`); this file dispatches.

use super::arrays::{self, Sel};
use super::error::{EvalErrorKind, KindResult, unsupported, wrong_type};
use super::function::Call;
use super::types::VarType;
use super::value::unescape;
use super::{Env, EvalError, ScopeId, Value, ops};
use crate::syntax::ast::{
    BinaryOp, CallTarget, ComponentRef, Expr, ExprKind, FunctionArg, FunctionArgs, Ident, Name,
    RefPart, Span, Subscript, UnaryOp,
};
use crate::syntax::printer::print_component_ref;

/// Stack left free before evaluation moves to a fresh stack segment.
const RED_ZONE: usize = 256 * 1024;
/// Size of each fresh stack segment.
const STACK_SEGMENT: usize = 8 * 1024 * 1024;

/// Evaluated arguments of a call: positional ones, then named ones.
pub(crate) type Arguments = (Vec<Value>, Vec<(String, Value)>);

/// The state of one evaluation: where names are looked up, the local variables of the
/// function being run (or the iterators of the expression), and the sizes `end` stands for.
pub(crate) struct Machine<'e> {
    pub(crate) env: &'e dyn Env,
    pub(crate) scope: ScopeId,
    pub(crate) locals: Vec<Local>,
    /// One entry per subscript being evaluated: the size `end` stands for, `None` when it is
    /// not known (subscripts of an inner part of a name, which the environment resolves).
    ends: Vec<Option<usize>>,
    /// Nesting of function calls: 0 outside any function.
    pub(crate) depth: usize,
    /// The function whose body runs, for messages.
    pub(crate) function: Option<String>,
}

/// A local variable: an input, output or protected variable of a function, or an iterator.
pub(crate) struct Local {
    pub(crate) name: String,
    pub(crate) value: Option<Value>,
    pub(crate) role: Role,
    pub(crate) ty: VarType,
    /// The declared sizes (`None` for `:`) that assignments must keep; `None` when they are
    /// not checked (iterators, variables of a type the environment does not know).
    pub(crate) sizes: Option<Vec<Option<usize>>>,
}

impl Local {
    pub(crate) fn iterator(name: String, value: Option<Value>) -> Local {
        Local {
            name,
            value,
            role: Role::Iterator,
            ty: VarType::Unknown,
            sizes: None,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    Input,
    Output,
    Protected,
    Iterator,
}

impl<'e> Machine<'e> {
    pub(crate) fn new(env: &'e dyn Env, scope: ScopeId) -> Machine<'e> {
        Machine {
            env,
            scope,
            locals: Vec::new(),
            ends: Vec::new(),
            depth: 0,
            function: None,
        }
    }

    /// Evaluates one expression; deep nesting moves to fresh stack segments.
    pub(crate) fn eval(&mut self, e: &Expr) -> Result<Value, EvalError> {
        match &e.kind {
            // Leaves do not recurse: no need to check the stack.
            ExprKind::Integer(_) | ExprKind::Real(_) | ExprKind::Bool(_) | ExprKind::Ref(_) => {
                self.eval_kind(e)
            }
            _ => stacker::maybe_grow(RED_ZONE, STACK_SEGMENT, || self.eval_kind(e)),
        }
    }

    fn eval_kind(&mut self, e: &Expr) -> Result<Value, EvalError> {
        let at = |kind| EvalError::new(kind, e.span);
        match &e.kind {
            ExprKind::Integer(text) => integer_literal(text).map_err(at),
            ExprKind::Real(text) => real_literal(text).map_err(at),
            ExprKind::String(s) => Ok(Value::String(unescape(&s.raw))),
            ExprKind::Bool(b) => Ok(Value::Boolean(*b)),
            ExprKind::Ref(r) => self.reference(r),
            ExprKind::Call { function, args } => self.call_expr(function, args, e.span),
            ExprKind::Unary { op, operand } => self.unary(*op, operand, e.span),
            ExprKind::Binary { op, lhs, rhs } => self.binary(*op, lhs, rhs, e.span),
            ExprKind::Range { start, step, stop } => {
                self.range_value(start, step.as_deref(), stop, e.span)
            }
            ExprKind::If {
                branches,
                otherwise,
            } => self.if_expr(branches, otherwise),
            ExprKind::Tuple(_) => Err(at(unsupported(
                "a parenthesised list `(a, b)` outside a multiple assignment",
            ))),
            ExprKind::Index { base, subscripts } => {
                let value = self.eval(base)?;
                self.subscript(value, subscripts, e.span)
            }
            ExprKind::Array(items) => self.array_literal(items, e.span),
            ExprKind::ArrayComprehension { body, indices } => {
                self.comprehension(body, indices, e.span)
            }
            ExprKind::Matrix(rows) => self.matrix(rows, e.span),
            ExprKind::End => match self.ends.last() {
                Some(Some(n)) => Ok(Value::Integer(*n as i64)),
                Some(None) => Err(at(unsupported(
                    "`end` in a subscript before the last part of a name",
                ))),
                None => Err(at(EvalErrorKind::EndOutsideSubscript)),
            },
        }
    }

    fn unary(&mut self, op: UnaryOp, operand: &Expr, span: Span) -> Result<Value, EvalError> {
        let value = self.eval(operand)?;
        ops::unary(op, value).map_err(|k| EvalError::new(k, span))
    }

    /// `and`/`or` with a scalar left operand that decides the result do not evaluate the
    /// right one.
    fn binary(&mut self, op: BinaryOp, l: &Expr, r: &Expr, span: Span) -> Result<Value, EvalError> {
        let lhs = self.eval(l)?;
        let decided = matches!(
            (op, &lhs),
            (BinaryOp::And, Value::Boolean(false)) | (BinaryOp::Or, Value::Boolean(true))
        );
        if decided {
            return Ok(lhs);
        }
        let rhs = self.eval(r)?;
        ops::binary(op, lhs, rhs).map_err(|k| EvalError::new(k, span))
    }

    fn if_expr(&mut self, branches: &[(Expr, Expr)], otherwise: &Expr) -> Result<Value, EvalError> {
        for (condition, value) in branches {
            if self.condition(condition, "the condition of an if-expression")? {
                return self.eval(value);
            }
        }
        self.eval(otherwise)
    }

    /// Evaluates a condition, which must be one Boolean.
    pub(crate) fn condition(&mut self, e: &Expr, what: &str) -> Result<bool, EvalError> {
        match self.eval(e)? {
            Value::Boolean(b) => Ok(b),
            other => Err(EvalError::new(
                wrong_type(what, "Boolean", other.type_text()),
                e.span,
            )),
        }
    }

    fn array_literal(&mut self, items: &[Expr], span: Span) -> Result<Value, EvalError> {
        let values = items
            .iter()
            .map(|e| self.eval(e))
            .collect::<Result<Vec<_>, _>>()?;
        arrays::stack(values).map_err(|k| EvalError::new(k, span))
    }

    /// `[a, b; c, d]`: each row concatenated along dimension 2, the rows along dimension 1.
    fn matrix(&mut self, rows: &[Vec<Expr>], span: Span) -> Result<Value, EvalError> {
        let mut blocks = Vec::with_capacity(rows.len());
        for row in rows {
            let values = row
                .iter()
                .map(|e| self.eval(e))
                .collect::<Result<Vec<_>, _>>()?;
            blocks.push(
                arrays::concatenate_promoted(1, values).map_err(|k| EvalError::new(k, span))?,
            );
        }
        arrays::concatenate_promoted(0, blocks).map_err(|k| EvalError::new(k, span))
    }

    /// A name: a local variable (and fields and subscripts of it), `time`, or a variable of
    /// the environment.
    pub(crate) fn reference(&mut self, r: &ComponentRef) -> Result<Value, EvalError> {
        if let Some(index) = self.local_of(r) {
            return self.local_reference(index, r);
        }
        if !r.global && r.parts.len() == 1 && r.parts[0].ident.name == "time" {
            let what = "time".to_string();
            return Err(EvalError::new(EvalErrorKind::NotConstant { what }, r.span));
        }
        self.env_reference(r)
    }

    /// The innermost local variable the first part of `r` names.
    pub(crate) fn local_of(&self, r: &ComponentRef) -> Option<usize> {
        let name = &r.parts.first()?.ident.name;
        if r.global {
            return None;
        }
        self.locals.iter().rposition(|l| &l.name == name)
    }

    fn local_reference(&mut self, index: usize, r: &ComponentRef) -> Result<Value, EvalError> {
        let at = |kind| EvalError::new(kind, r.span);
        if let ([part], Some(value)) = (r.parts.as_slice(), &self.locals[index].value)
            && part.subscripts.is_empty()
        {
            return Ok(value.clone());
        }
        let unassigned = || {
            let name = r.parts[0].ident.name.clone();
            at(EvalErrorKind::Unassigned {
                name: name.to_string(),
            })
        };
        let dims = match &self.locals[index].value {
            Some(v) => v.dims().to_vec(),
            None => return Err(unassigned()),
        };
        let sels = self.selections(&dims, &r.parts[0].subscripts, r.span)?;
        let Some(whole) = &self.locals[index].value else {
            return Err(unassigned());
        };
        let mut value = arrays::select_value(whole, &sels).map_err(at)?;
        for part in &r.parts[1..] {
            value = arrays::field(value, &part.ident.name).map_err(at)?;
            value = self.subscript(value, &part.subscripts, r.span)?;
        }
        Ok(value)
    }

    fn env_reference(&mut self, r: &ComponentRef) -> Result<Value, EvalError> {
        let lookup = self.lookup_name(r)?;
        let found = self
            .env
            .variable(self.scope, &lookup)
            .map_err(|e| e.located(r.span))?;
        match found {
            Some(value) => self.subscript(value, &r.parts[r.parts.len() - 1].subscripts, r.span),
            None => self.env_prefix(r, lookup),
        }
    }

    /// A name the environment does not know as a whole: the longest prefix it knows as a
    /// value (a record), with the remaining parts taken as fields.
    fn env_prefix(&mut self, r: &ComponentRef, lookup: ComponentRef) -> Result<Value, EvalError> {
        for k in (1..r.parts.len()).rev() {
            let mut prefix = lookup.clone();
            prefix.parts.truncate(k);
            let subscripts = std::mem::take(&mut prefix.parts[k - 1].subscripts);
            let Ok(Some(value)) = self.env.variable(self.scope, &prefix) else {
                continue;
            };
            let mut value = self.subscript(value, &subscripts, r.span)?;
            for (i, part) in r.parts.iter().enumerate().skip(k) {
                value = arrays::field(value, &part.ident.name)
                    .map_err(|kind| EvalError::new(kind, r.span))?;
                let subscripts = if i + 1 == r.parts.len() {
                    &part.subscripts
                } else {
                    &lookup.parts[i].subscripts
                };
                value = self.subscript(value, subscripts, r.span)?;
            }
            return Ok(value);
        }
        let name = print_component_ref(&lookup);
        Err(EvalError::new(EvalErrorKind::UnknownName { name }, r.span))
    }

    /// `r` as the environment is asked for it: subscripts of inner parts evaluated to
    /// literals, the last part's subscripts removed.
    fn lookup_name(&mut self, r: &ComponentRef) -> Result<ComponentRef, EvalError> {
        let mut lookup = r.clone();
        let count = lookup.parts.len();
        for (i, part) in lookup.parts.iter_mut().enumerate() {
            if i + 1 == count {
                part.subscripts.clear();
                continue;
            }
            for sub in part.subscripts.iter_mut() {
                if let Subscript::Expr(e) = sub {
                    self.ends.push(None);
                    let value = self.eval(e);
                    self.ends.pop();
                    *e = literal_expr(&value?, e.span).map_err(|k| EvalError::new(k, e.span))?;
                }
            }
        }
        Ok(lookup)
    }

    /// Applies subscripts to a value.
    pub(crate) fn subscript(
        &mut self,
        value: Value,
        subs: &[Subscript],
        span: Span,
    ) -> Result<Value, EvalError> {
        if subs.is_empty() {
            return Ok(value);
        }
        let dims = value.dims().to_vec();
        let sels = self.selections(&dims, subs, span)?;
        arrays::select_value(&value, &sels).map_err(|k| EvalError::new(k, span))
    }

    /// Evaluates subscripts of a value with sizes `dims`; `end` in the k-th is `dims[k]`.
    pub(crate) fn selections(
        &mut self,
        dims: &[usize],
        subs: &[Subscript],
        span: Span,
    ) -> Result<Vec<Sel>, EvalError> {
        if subs.len() > dims.len() {
            let kind = EvalErrorKind::TooManySubscripts {
                given: subs.len(),
                ndims: dims.len(),
            };
            return Err(EvalError::new(kind, span));
        }
        let mut sels = Vec::with_capacity(subs.len());
        for (k, (sub, &size)) in subs.iter().zip(dims).enumerate() {
            let Subscript::Expr(e) = sub else {
                sels.push(Sel::All);
                continue;
            };
            self.ends.push(Some(size));
            let value = self.eval(e);
            self.ends.pop();
            let sel = arrays::selection(value?, size, k + 1);
            sels.push(sel.map_err(|kind| EvalError::new(kind, e.span))?);
        }
        Ok(sels)
    }

    fn call_expr(
        &mut self,
        target: &CallTarget,
        args: &FunctionArgs,
        span: Span,
    ) -> Result<Value, EvalError> {
        let not_constant = |what: &str| {
            let what = what.to_string();
            Err(EvalError::new(EvalErrorKind::NotConstant { what }, span))
        };
        match target {
            CallTarget::Der => not_constant("der"),
            CallTarget::Initial => not_constant("initial()"),
            CallTarget::Pure => match args.positional.as_slice() {
                [FunctionArg::Expr(e)] if args.named.is_empty() => self.eval(e),
                _ => Err(EvalError::new(
                    unsupported("`pure` with other than one argument"),
                    span,
                )),
            },
            CallTarget::Ref(name) => {
                let outputs = self.call_named(name, args, span)?;
                outputs.into_iter().next().ok_or_else(|| {
                    let function = print_component_ref(name);
                    EvalError::new(EvalErrorKind::NoOutput { function }, span)
                })
            }
        }
    }

    /// Calls a built-in or a function of the environment; returns all its outputs.
    pub(crate) fn call_named(
        &mut self,
        name: &ComponentRef,
        args: &FunctionArgs,
        span: Span,
    ) -> Result<Vec<Value>, EvalError> {
        let text = print_component_ref(name);
        // A global `.sin(u)` is a top-level function if there is one, else the built-in.
        let top_level = name.global && self.env.function(self.scope, name).is_some();
        if !top_level
            && let [only] = name.parts.as_slice()
            && let Some(result) = self.builtin(&only.ident.name, args, span)
        {
            return result.map(|v| vec![v]);
        }
        let Some((def, scope)) = self.env.function(self.scope, name) else {
            let kind = EvalErrorKind::UnknownFunction { name: text };
            return Err(EvalError::new(kind, span));
        };
        if args.comprehension.is_some() {
            let what = "a reduction `f(e for i in r)` of a function other than `sum`, `product`, \
                        `min`, `max` and `array`";
            return Err(EvalError::new(unsupported(what), span));
        }
        let (positional, named) = self.call_arguments(args)?;
        let call = Call {
            def,
            scope,
            args: positional,
            named,
            span,
        };
        self.call_user(call).map_err(|e| e.called_from(&text, span))
    }

    /// The values of a call's arguments: positional ones, then named ones.
    pub(crate) fn call_arguments(&mut self, args: &FunctionArgs) -> Result<Arguments, EvalError> {
        let mut positional = Vec::with_capacity(args.positional.len());
        for arg in &args.positional {
            positional.push(self.argument(arg)?);
        }
        let mut named = Vec::with_capacity(args.named.len());
        for arg in &args.named {
            named.push((arg.name.name.to_string(), self.argument(&arg.value)?));
        }
        Ok((positional, named))
    }

    fn argument(&mut self, arg: &FunctionArg) -> Result<Value, EvalError> {
        match arg {
            FunctionArg::Expr(e) => self.eval(e),
            FunctionArg::Partial { span, .. } => Err(EvalError::new(
                unsupported("a function argument `function f(...)` (partial application)"),
                *span,
            )),
        }
    }
}

fn integer_literal(text: &str) -> KindResult<Value> {
    text.parse::<i64>()
        .map(Value::Integer)
        .map_err(|_| EvalErrorKind::BadLiteral {
            text: text.to_string(),
        })
}

fn real_literal(text: &str) -> KindResult<Value> {
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(Value::Real(x)),
        _ => Err(EvalErrorKind::BadLiteral {
            text: text.to_string(),
        }),
    }
}

/// A subscript value written back as an expression, for the environment.
fn literal_expr(value: &Value, span: Span) -> KindResult<Expr> {
    let kind = match value {
        Value::Integer(i) if *i >= 0 => ExprKind::Integer(i.to_string()),
        Value::Integer(i) => ExprKind::Unary {
            op: UnaryOp::Minus,
            operand: Box::new(Expr::new(
                ExprKind::Integer(i.unsigned_abs().to_string()),
                span,
            )),
        },
        Value::Boolean(b) => ExprKind::Bool(*b),
        Value::Enum {
            type_name, literal, ..
        } => ExprKind::Ref(dotted_ref(&format!("{type_name}.{literal}"), span)),
        Value::Array(a) if a.ndims() == 1 => ExprKind::Array(
            a.elements()
                .iter()
                .map(|e| literal_expr(e, span))
                .collect::<KindResult<_>>()?,
        ),
        other => return Err(wrong_type("a subscript", "Integer", other.type_text())),
    };
    Ok(Expr::new(kind, span))
}

/// A class name as a component reference, for [`Env::function`].
pub(crate) fn name_ref(name: &Name) -> ComponentRef {
    let parts = name
        .parts
        .iter()
        .map(|ident| RefPart {
            ident: ident.clone(),
            subscripts: Vec::new(),
        })
        .collect();
    ComponentRef {
        global: name.global,
        parts,
        span: name.span,
    }
}

/// `A.B.c` as a component reference without subscripts.
pub(crate) fn dotted_ref(text: &str, span: Span) -> ComponentRef {
    let parts = text
        .split('.')
        .map(|name| RefPart {
            ident: Ident {
                name: name.into(),
                span,
            },
            subscripts: Vec::new(),
        })
        .collect();
    ComponentRef {
        global: false,
        parts,
        span,
    }
}
