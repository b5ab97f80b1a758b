//! Algorithm sections of functions: assignments (also to elements, slices and record fields),
//! multiple assignments from calls, `if`, `for`, `while`, `break`, `return`, `assert`.
//!
//! Reads statements; changes the machine's local variables; produces how control goes on
//! ([`Flow`]). Loops are bounded by [`MAX_LOOP_ITERATIONS`].

use super::arrays::{self, Sel, strides};
use super::error::{EvalErrorKind, KindResult, NotAssignableReason, unsupported, wrong_type};
use super::machine::{Local, Machine, Role};
use super::types::{self, fits};
use super::{EvalError, MAX_LOOP_ITERATIONS, Value};
use crate::syntax::ast::{
    ComponentRef, Expr, ExprKind, ForIndex, FunctionArg, FunctionArgs, Span, Statement,
    StatementKind,
};

/// How control continues after a statement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Flow {
    Next,
    Break,
    Return,
}

/// One step of an assignment target after its variable: a field or subscripts.
enum Step {
    Field(String),
    Index(Vec<Sel>),
}

impl Machine<'_> {
    pub(crate) fn exec_block(&mut self, body: &[Statement]) -> Result<Flow, EvalError> {
        for statement in body {
            let flow = self.exec(statement)?;
            if flow != Flow::Next {
                return Ok(flow);
            }
        }
        Ok(Flow::Next)
    }

    fn exec(&mut self, s: &Statement) -> Result<Flow, EvalError> {
        match &s.kind {
            StatementKind::Assign { target, value } => {
                let value = self.eval(value)?;
                self.assign(target, value)?;
                Ok(Flow::Next)
            }
            StatementKind::Call { function, args } => self.call_statement(function, args, s.span),
            StatementKind::MultiAssign {
                targets,
                function,
                args,
            } => self.multi_assign(targets, function, args, s.span),
            StatementKind::Break => Ok(Flow::Break),
            StatementKind::Return => Ok(Flow::Return),
            StatementKind::If {
                branches,
                otherwise,
            } => {
                for (condition, body) in branches {
                    if self.condition(condition, "the condition of `if`")? {
                        return self.exec_block(body);
                    }
                }
                otherwise
                    .as_ref()
                    .map_or(Ok(Flow::Next), |b| self.exec_block(b))
            }
            StatementKind::For { indices, body } => match self.exec_for(indices, body)? {
                Flow::Break => Ok(Flow::Next),
                flow => Ok(flow),
            },
            StatementKind::While { condition, body } => self.exec_while(condition, body, s.span),
            StatementKind::When { .. } => Err(EvalError::new(
                unsupported("`when` in a function: it has no meaning at compile time"),
                s.span,
            )),
        }
    }

    /// `for i in r, j in s loop ... end for`: nested loops, `i` outermost; a later range may
    /// use an earlier iterator. `break` leaves the whole statement.
    fn exec_for(&mut self, indices: &[ForIndex], body: &[Statement]) -> Result<Flow, EvalError> {
        let Some((first, rest)) = indices.split_first() else {
            return self.exec_block(body);
        };
        let Some(range) = &first.range else {
            let what = format!(
                "the loop `for {}` without `in` (a range deduced from its use)",
                first.name.name
            );
            return Err(EvalError::new(unsupported(what), first.name.span));
        };
        let seq = self.sequence(range)?;
        if seq.len() > MAX_LOOP_ITERATIONS {
            return Err(self.loop_limit(range.span));
        }
        let base = self.locals.len();
        self.locals
            .push(Local::iterator(first.name.name.to_string(), None));
        let mut flow = Ok(Flow::Next);
        for i in 0..seq.len() {
            self.locals[base].value = Some(seq.get(i));
            match self.exec_for(rest, body) {
                Ok(Flow::Next) => {}
                other => {
                    flow = other;
                    break;
                }
            }
        }
        self.locals.truncate(base);
        flow
    }

    fn exec_while(
        &mut self,
        condition: &Expr,
        body: &[Statement],
        span: Span,
    ) -> Result<Flow, EvalError> {
        let mut count = 0usize;
        while self.condition(condition, "the condition of `while`")? {
            count += 1;
            if count > MAX_LOOP_ITERATIONS {
                return Err(self.loop_limit(span));
            }
            match self.exec_block(body)? {
                Flow::Next => {}
                Flow::Break => break,
                Flow::Return => return Ok(Flow::Return),
            }
        }
        Ok(Flow::Next)
    }

    fn loop_limit(&self, span: Span) -> EvalError {
        let kind = EvalErrorKind::LoopLimit {
            function: self.function.clone(),
            limit: MAX_LOOP_ITERATIONS,
        };
        EvalError::new(kind, span)
    }

    /// `assert(...)`, `terminate(...)`, or a call whose outputs are not used.
    fn call_statement(
        &mut self,
        function: &ComponentRef,
        args: &FunctionArgs,
        span: Span,
    ) -> Result<Flow, EvalError> {
        let simple = !function.global && function.parts.len() == 1;
        match function.parts[0].ident.name.as_str() {
            "assert" if simple => self.assert(args, span),
            "terminate" if simple => {
                let message = self.message(args, 0, span)?;
                Err(EvalError::new(
                    EvalErrorKind::AssertionFailed { message },
                    span,
                ))
            }
            _ => {
                self.call_named(function, args, span)?;
                Ok(Flow::Next)
            }
        }
    }

    /// `assert(condition, message, level)`: a false condition is an error with the message,
    /// unless the level is `AssertionLevel.warning`.
    fn assert(&mut self, args: &FunctionArgs, span: Span) -> Result<Flow, EvalError> {
        let Some(condition) = argument(args, 0, "condition") else {
            let kind = EvalErrorKind::ArgumentCount {
                function: "assert".into(),
                given: args.positional.len() + args.named.len(),
                expected: "2 or 3".into(),
            };
            return Err(EvalError::new(kind, span));
        };
        if self.condition(condition, "the condition of `assert`")? {
            return Ok(Flow::Next);
        }
        let warning = argument(args, 2, "level").is_some_and(|level| {
            matches!(&level.kind, ExprKind::Ref(r) if r.parts.last().is_some_and(|p| p.ident.name == "warning"))
        });
        if warning {
            return Ok(Flow::Next);
        }
        let message = self.message(args, 1, span)?;
        Err(EvalError::new(
            EvalErrorKind::AssertionFailed { message },
            span,
        ))
    }

    /// The String argument `message` (the `position`-th).
    fn message(
        &mut self,
        args: &FunctionArgs,
        position: usize,
        span: Span,
    ) -> Result<String, EvalError> {
        let Some(e) = argument(args, position, "message") else {
            return Ok(String::new());
        };
        match self.eval(e)? {
            Value::String(s) => Ok(s),
            other => Err(EvalError::new(
                wrong_type("the message", "a String", other.type_text()),
                span,
            )),
        }
    }

    /// `(a, , c) := f(x)`.
    fn multi_assign(
        &mut self,
        targets: &[Option<Expr>],
        function: &ComponentRef,
        args: &FunctionArgs,
        span: Span,
    ) -> Result<Flow, EvalError> {
        let outputs = self.call_named(function, args, span)?;
        if targets.len() > outputs.len() {
            let kind = EvalErrorKind::OutputCount {
                function: crate::syntax::printer::print_component_ref(function),
                targets: targets.len(),
                outputs: outputs.len(),
            };
            return Err(EvalError::new(kind, span));
        }
        for (target, value) in targets.iter().zip(outputs) {
            match target.as_ref().map(|t| (&t.kind, t.span)) {
                None => {}
                Some((ExprKind::Ref(r), _)) => self.assign(r, value)?,
                Some((_, at)) => {
                    let what = "an assignment target that is not a variable";
                    return Err(EvalError::new(unsupported(what), at));
                }
            }
        }
        Ok(Flow::Next)
    }

    /// `target := value` for a local variable, its elements, slices and fields.
    pub(crate) fn assign(&mut self, target: &ComponentRef, value: Value) -> Result<(), EvalError> {
        let at = |kind| EvalError::new(kind, target.span);
        let name = || target.parts[0].ident.name.clone();
        let not_assignable = |reason| {
            at(EvalErrorKind::NotAssignable {
                name: name().to_string(),
                reason,
            })
        };
        let Some(index) = self.local_of(target) else {
            return Err(not_assignable(NotAssignableReason::NotLocal));
        };
        match self.locals[index].role {
            Role::Input => return Err(not_assignable(NotAssignableReason::Input)),
            Role::Iterator => return Err(not_assignable(NotAssignableReason::Iterator)),
            Role::Output | Role::Protected => {}
        }
        let steps = self.target_steps(index, target)?;
        let local = &mut self.locals[index];
        if steps.is_empty() {
            let what = || format!("the value assigned to `{}`", name());
            let value = types::coerce(&local.ty, value, what).map_err(at)?;
            if let Some(declared) = local.sizes.as_ref().filter(|d| !fits(d, value.dims())) {
                return Err(at(EvalErrorKind::DeclaredSize {
                    name: name().to_string(),
                    declared: declared.clone(),
                    found: value.dims().to_vec(),
                }));
            }
            local.value = Some(value);
            return Ok(());
        }
        let Some(slot) = local.value.as_mut() else {
            return Err(at(EvalErrorKind::Unassigned {
                name: name().to_string(),
            }));
        };
        place(slot, &steps, value).map_err(at)
    }

    /// The fields and evaluated subscripts of an assignment target, after its variable.
    fn target_steps(
        &mut self,
        index: usize,
        target: &ComponentRef,
    ) -> Result<Vec<Step>, EvalError> {
        let mut steps = Vec::new();
        for (i, part) in target.parts.iter().enumerate() {
            if i > 0 {
                steps.push(Step::Field(part.ident.name.to_string()));
            }
            if part.subscripts.is_empty() {
                continue;
            }
            let dims = self
                .dims_at(index, &steps)
                .map_err(|k| EvalError::new(k, target.span))?;
            let sels = self.selections(&dims, &part.subscripts, target.span)?;
            steps.push(Step::Index(sels));
        }
        Ok(steps)
    }

    /// The sizes of the part of local `index` that `steps` lead to.
    fn dims_at(&self, index: usize, steps: &[Step]) -> KindResult<Vec<usize>> {
        let local = &self.locals[index];
        let mut v = local
            .value
            .as_ref()
            .ok_or_else(|| EvalErrorKind::Unassigned {
                name: local.name.clone(),
            })?;
        for step in steps {
            v = match (step, v) {
                (Step::Field(f), Value::Record { fields, type_name }) => fields
                    .iter()
                    .find(|(n, _)| n == f)
                    .map(|(_, v)| v)
                    .ok_or_else(|| no_field(type_name, f))?,
                (Step::Field(f), other) => return Err(no_field(&other.type_text(), f)),
                (Step::Index(sels), Value::Array(a)) => single_position(a.dims(), sels)
                    .map(|p| &a.elements()[p])
                    .ok_or_else(slice_then_field)?,
                (Step::Index(_), _) => return Err(slice_then_field()),
            };
        }
        Ok(v.dims().to_vec())
    }
}

/// The `position`-th positional argument, or the one named `name`.
fn argument<'a>(args: &'a FunctionArgs, position: usize, name: &str) -> Option<&'a Expr> {
    let arg = args.positional.get(position).or_else(|| {
        args.named
            .iter()
            .find(|a| a.name.name == name)
            .map(|a| &a.value)
    })?;
    match arg {
        FunctionArg::Expr(e) => Some(e),
        FunctionArg::Partial { .. } => None,
    }
}

/// Writes `new` at the place `steps` lead to inside `v`.
fn place(v: &mut Value, steps: &[Step], new: Value) -> KindResult<()> {
    let Some((step, rest)) = steps.split_first() else {
        *v = arrays::conform(new, v);
        return Ok(());
    };
    match (step, v) {
        (Step::Field(f), Value::Record { fields, type_name }) => {
            match fields.iter_mut().find(|(n, _)| n == f) {
                Some((_, field)) => place(field, rest, new),
                None => Err(no_field(type_name, f)),
            }
        }
        (Step::Field(f), other) => Err(no_field(&other.type_text(), f)),
        (Step::Index(sels), Value::Array(a)) if rest.is_empty() => {
            arrays::assign_selected(a, sels, new)
        }
        (Step::Index(sels), Value::Array(a)) => {
            let p = single_position(a.dims(), sels).ok_or_else(slice_then_field)?;
            place(&mut a.elements_mut()[p], rest, new)
        }
        (Step::Index(sels), _) => Err(EvalErrorKind::TooManySubscripts {
            given: sels.len(),
            ndims: 0,
        }),
    }
}

/// The flat position of one element, when every dimension has a scalar subscript.
fn single_position(dims: &[usize], sels: &[Sel]) -> Option<usize> {
    if sels.len() != dims.len() {
        return None;
    }
    let strides = strides(dims);
    sels.iter()
        .zip(strides)
        .try_fold(0, |p, (sel, s)| match sel {
            Sel::One(i) => Some(p + i * s),
            _ => None,
        })
}

fn no_field(record: &str, field: &str) -> EvalErrorKind {
    EvalErrorKind::NoSuchField {
        record: record.to_string(),
        field: field.to_string(),
    }
}

fn slice_then_field() -> EvalErrorKind {
    unsupported("an assignment to a field of several array elements at once (`a[1:2].x := ...`)")
}
