//! Algorithm sections of models and blocks (spec 11; an `initial algorithm` gives
//! initial equations the same way), lowered to equations by symbolic
//! execution: each assignment rebinds its variable to the expression it computes (the
//! variables it reads replaced by their current values); an `if` statement gives each
//! variable it assigns an if-expression; a `for` loop over a constant range is unrolled.
//! The final value of each assigned variable gives one equation `v = expr` (spec 11.1.2:
//! an algorithm section counts as one equation per assigned variable). A variable read
//! before the algorithm assigns it starts from `pre(v)` if it is discrete and from its
//! `start` value otherwise (spec 11.1.2).
//!
//! A when-statement at the top of the section becomes a when-equation on the variables
//! it assigns, which start from `pre(v)` inside it (spec 11.2.7; `when`). An assignment to
//! an array element with a subscript computed at run time rebinds each element the
//! subscript may select (`targets`). `break` leaves the innermost for-loop, at a
//! condition known at run time too (`loops`). Statements that do not
//! lower this way (`while`, `return`, calls other than `assert` or a top-level
//! `terminate` (of the section or of a when-statement), a when-statement inside another
//! statement) are refused
//! with E0405 naming the statement; a top-level call statement of parameters only (a
//! table check) is run when compiling instead. An `assert` inside an if-statement is checked when
//! its branch is taken. An if-statement whose conditions are known when compiling runs
//! only the branch they choose; `(a, b) := f(x)` assigns each target its output (one
//! flat function per scalar of an output, `output_selection`); a when-condition that is a
//! vector acts on each element.
//!
//! Reads the instance tree and the flat variables; appends equations to `out` and errors.

use std::collections::{BTreeMap, BTreeSet};

use crate::flat::{BuiltinCall, EquationKind, FlatExpr, Literal, ScalarType, VarId, Variability};
use crate::syntax::ast::{Statement, StatementKind};

use super::Instantiator;
use super::expr::Locals;
use super::modifier::Scope;

mod loops;
mod targets;
mod when;

/// The values the statements executed so far gave, and the order of first assignment.
#[derive(Clone, Default)]
struct State {
    values: BTreeMap<VarId, FlatExpr>,
    order: Vec<VarId>,
    /// Every variable the section assigns (from a first execution): read before its
    /// first assignment, one of these has its initial value.
    assigned: BTreeSet<VarId>,
    /// Variables assigned in when-statements (their own when-equations).
    when_assigned: BTreeSet<VarId>,
    /// The when-equations, asserts and terminates of the statements executed so far
    /// (at the top of the section).
    whens: Vec<EquationKind>,
    /// Inside a when-statement: a variable starts from `pre(v)`.
    in_when: bool,
    /// How many if- and for-statements enclose the statement (no when-statement there).
    nested: u32,
    /// How many for-statements enclose the statement (`break` leaves the innermost).
    loops: u32,
    /// Inside a loop: where a `break` has left it (a Boolean expression, or literally
    /// true); `None` while no `break` can have run.
    broken: Option<FlatExpr>,
}

impl State {
    fn assign(&mut self, v: VarId, value: FlatExpr) {
        if self.values.insert(v, value).is_none() {
            self.order.push(v);
        }
    }
}

impl<'a> Instantiator<'a> {
    /// The equations of one algorithm section, appended to `out`.
    pub(crate) fn algorithm(
        &mut self,
        statements: &'a [Statement],
        scope: Scope,
        out: &mut Vec<crate::flat::Equation>,
    ) {
        let locals = Locals::default();
        // A first execution finds the assigned variables; its errors are the second's.
        let errors = self.errors.len();
        let mut first = State::default();
        let _ = self.statements(statements, scope, &locals, &mut first);
        self.errors.truncate(errors);
        let mut state = State {
            assigned: first.order.into_iter().collect(),
            when_assigned: first.when_assigned,
            ..State::default()
        };
        if self
            .statements(statements, scope, &locals, &mut state)
            .is_none()
        {
            return;
        }
        let span = statements.first().map(|s| s.span).unwrap_or_default();
        let equal = |v: &VarId| EquationKind::Equal(FlatExpr::Var(*v), state.values[v].clone());
        let kinds: Vec<EquationKind> = state.order.iter().map(equal).collect();
        for kind in kinds.into_iter().chain(state.whens) {
            out.push(crate::flat::Equation {
                kind,
                origin: crate::flat::Origin {
                    component: String::new(),
                    span,
                },
            });
        }
    }

    fn statements(
        &mut self,
        statements: &'a [Statement],
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        for s in statements {
            match state.broken.clone() {
                Some(b) if loops::is_true(&b) => break,
                Some(b) => self.unless_broken(s, b, scope, locals, state)?,
                None => self.statement(s, scope, locals, state)?,
            }
        }
        Some(())
    }

    fn statement(
        &mut self,
        s: &'a Statement,
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        match &s.kind {
            StatementKind::Assign { target, value } => {
                self.assignment(target, value, s.span, scope, locals, state)
            }
            StatementKind::If {
                branches,
                otherwise,
            } => {
                state.nested += 1;
                let done = self.if_statement(branches, otherwise.as_deref(), scope, locals, state);
                state.nested -= 1;
                done
            }
            StatementKind::For { indices, body } => {
                state.nested += 1;
                let done = self.loop_statement(indices, body, scope, locals, state);
                state.nested -= 1;
                done
            }
            StatementKind::MultiAssign {
                targets,
                function,
                args,
            } => self.multi_assignment(targets, function, args, s.span, (scope, locals), state),
            StatementKind::Break => self.break_statement(state),
            StatementKind::When { branches } if state.nested == 0 && !state.in_when => {
                self.when_statement(branches, scope, locals, state)
            }
            StatementKind::Call { function, args }
                if is_assertion(function) && (state.nested == 0 || is_assert(function)) =>
            {
                let kind = self.call_equation(function, args, scope, locals, s.span)?;
                let kind = self.current_assertion(kind, state);
                state.whens.push(kind);
                Some(())
            }
            StatementKind::Call { function, args }
                if !state.in_when
                    && state.nested == 0
                    && self.checked_now(function, args, scope, locals, s.span) =>
            {
                Some(())
            }
            other => {
                let what = format!(
                    "{} in an algorithm section of a model",
                    statement_name(other)
                );
                self.unsupported(&what, s.span);
                None
            }
        }
    }

    /// A call statement of parameters only, such as the table check
    /// `isValidTable(table)` of `Modelica.Blocks.Sources.BooleanTable`: run now with the
    /// parameters as declared. It holds (true: nothing more to do) or its assert fails
    /// (true, the failure reported); false when it reads variables.
    fn checked_now(
        &mut self,
        function: &crate::syntax::ast::ComponentRef,
        args: &crate::syntax::ast::FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: crate::syntax::ast::Span,
    ) -> bool {
        use crate::eval::EvalErrorKind;
        let call = crate::syntax::ast::Expr::new(
            crate::syntax::ast::ExprKind::Call {
                function: crate::syntax::ast::CallTarget::Ref(function.clone()),
                args: Box::new(args.clone()),
            },
            span,
        );
        match self.evaluate_quietly(&call, scope, locals) {
            Ok(_) => true,
            Err(e) if matches!(e.kind, EvalErrorKind::NoOutput { .. }) => true,
            Err(e) if matches!(e.kind, EvalErrorKind::AssertionFailed { .. }) => {
                let what = "the check this call statement makes".to_string();
                let kind = super::InstErrorKind::Evaluation { what, error: e };
                self.error(kind, span);
                true
            }
            Err(_) => false,
        }
    }

    fn assignment(
        &mut self,
        target: &'a crate::syntax::ast::ComponentRef,
        value: &'a crate::syntax::ast::Expr,
        span: crate::syntax::ast::Span,
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        let value = self.translate(value, scope, locals)?;
        if let Some(done) = self.run_time_target(target, &value, span, (scope, locals), state) {
            return done;
        }
        let target = self.reference(target, scope, locals)?;
        if target.dims != value.dims {
            let what = "an assignment whose two sides have different sizes";
            self.unsupported(what, span);
            return None;
        }
        let mut assigned = Vec::new();
        for (t, e) in target.elements.iter().zip(value.elements) {
            let FlatExpr::Var(v) = t else {
                self.unsupported("an assignment to something other than a variable", span);
                return None;
            };
            assigned.push((*v, self.current(e, state)));
        }
        for (v, e) in assigned {
            state.assign(v, e);
        }
        Some(())
    }
}

impl<'a> Instantiator<'a> {
    fn if_statement(
        &mut self,
        branches: &'a [(crate::syntax::ast::Expr, Vec<Statement>)],
        otherwise: Option<&'a [Statement]>,
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        let errors = self.errors.len();
        let mut both = state.clone();
        if self
            .both_branches(branches, otherwise, scope, locals, &mut both)
            .is_some()
        {
            *state = both;
            return Some(());
        }
        // A branch that cannot be translated (`table[1, 1]` of an empty table) is skipped
        // when the conditions known when compiling do not take it.
        let failed = self.errors.split_off(errors);
        if let Some(chosen) = self.decided_statements(branches, otherwise, scope, locals) {
            return self.statements(chosen, scope, locals, state);
        }
        self.errors.extend(failed);
        None
    }

    /// Every branch executed, each variable given an if-expression over the conditions.
    fn both_branches(
        &mut self,
        branches: &'a [(crate::syntax::ast::Expr, Vec<Statement>)],
        otherwise: Option<&'a [Statement]>,
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        let base = state.whens.len();
        let mut outcomes = Vec::new();
        for (condition, body) in branches {
            let c = self.translate_scalar(condition, scope, locals)?;
            let c = self.current(c, state);
            let mut inner = state.clone();
            self.statements(body, scope, locals, &mut inner)?;
            outcomes.push((c, inner));
        }
        let mut rest = state.clone();
        if let Some(body) = otherwise {
            self.statements(body, scope, locals, &mut rest)?;
        }
        let mut earlier = Vec::new();
        for (c, inner) in &outcomes {
            let guard = branch_taken(&earlier, Some(c));
            state.whens.extend(guarded(&inner.whens[base..], &guard));
            earlier.push(c.clone());
        }
        state
            .whens
            .extend(guarded(&rest.whens[base..], &branch_taken(&earlier, None)));
        let conditions: Vec<FlatExpr> = outcomes.iter().map(|(c, _)| c.clone()).collect();
        let left: Vec<Option<FlatExpr>> = (outcomes.iter().map(|(_, s)| s.broken.clone()))
            .chain([rest.broken.clone()])
            .collect();
        let mut assigned: Vec<VarId> = Vec::new();
        for s in outcomes.iter().map(|(_, s)| s).chain([&rest]) {
            for v in &s.order {
                if !assigned.contains(v) {
                    assigned.push(*v);
                }
            }
        }
        for v in assigned {
            let branches = outcomes
                .iter()
                .map(|(c, s)| (c.clone(), self.value_of(v, s)))
                .collect();
            let otherwise = self.value_of(v, &rest);
            state.assign(v, loops::choice(branches, otherwise));
        }
        state.broken = loops::broken_after_if(&conditions, &left);
        Some(())
    }

    /// The branch of an if-statement whose conditions up to it are known when compiling
    /// (`if size(table, 1) > 1 then`): only it is executed, as for if-equations.
    fn decided_statements(
        &mut self,
        branches: &'a [(crate::syntax::ast::Expr, Vec<Statement>)],
        otherwise: Option<&'a [Statement]>,
        scope: Scope,
        locals: &Locals,
    ) -> Option<&'a [Statement]> {
        let (errors, uses) = (self.errors.len(), self.structural_uses.len());
        for (condition, body) in branches {
            let known = self.structural(condition, scope, locals, "a condition");
            self.errors.truncate(errors);
            match known {
                Some(crate::eval::Value::Boolean(true)) => return Some(body),
                Some(crate::eval::Value::Boolean(false)) => continue,
                _ => {
                    self.structural_uses.truncate(uses);
                    return None;
                }
            }
        }
        Some(otherwise.unwrap_or_default())
    }

    /// `(a, , b) := f(x)`: each target variable assigned its element of its output.
    fn multi_assignment(
        &mut self,
        targets: &'a [Option<crate::syntax::ast::Expr>],
        function: &'a crate::syntax::ast::ComponentRef,
        args: &'a crate::syntax::ast::FunctionArgs,
        span: crate::syntax::ast::Span,
        (scope, locals): (Scope, &Locals),
        state: &mut State,
    ) -> Option<()> {
        let pairs = self.tuple_call(targets, function, args, span, scope, locals)?;
        let mut assigned = Vec::new();
        for (t, e) in pairs {
            let FlatExpr::Var(v) = t else {
                self.unsupported("an assignment to something other than a variable", span);
                return None;
            };
            assigned.push((v, self.current(e, state)));
        }
        for (v, e) in assigned {
            state.assign(v, e);
        }
        Some(())
    }

    /// An `assert` or `terminate` with the current values of the variables it reads.
    fn current_assertion(&self, kind: EquationKind, state: &State) -> EquationKind {
        match kind {
            EquationKind::Assert {
                condition,
                message,
                warning,
            } => EquationKind::Assert {
                condition: self.current(condition, state),
                message: self.current(message, state),
                warning,
            },
            EquationKind::Terminate(m) => EquationKind::Terminate(self.current(m, state)),
            other => other,
        }
    }

    /// The value of `v` after the statements that gave `state`.
    fn value_of(&self, v: VarId, state: &State) -> FlatExpr {
        match state.values.get(&v) {
            Some(e) => e.clone(),
            None => self.initial_value(v, state.in_when),
        }
    }

    /// The value an assigned variable has before its first assignment (spec 11.1.2):
    /// `pre(v)` for a discrete variable, its `start` value otherwise.
    fn initial_value(&self, v: VarId, in_when: bool) -> FlatExpr {
        let var = &self.flat.model.variables[v.0 as usize];
        let discrete = var.variability == Variability::Discrete || var.ty != ScalarType::Real;
        if discrete || in_when {
            return FlatExpr::Builtin(BuiltinCall::Pre, vec![FlatExpr::Var(v)]);
        }
        var.attributes
            .start
            .clone()
            .unwrap_or(FlatExpr::Literal(Literal::Real(0.0)))
    }

    /// `e` with each variable the algorithm assigns replaced by its current value; the
    /// arguments of `der`, `pre`, `edge`, `change` and `delay` are left as written.
    fn current(&self, e: FlatExpr, state: &State) -> FlatExpr {
        let sub = |e: FlatExpr| self.current(e, state);
        match e {
            FlatExpr::Var(v) if state.assigned.contains(&v) => self.value_of(v, state),
            FlatExpr::Unary(op, a) => FlatExpr::Unary(op, Box::new(sub(*a))),
            FlatExpr::Binary(op, a, b) => FlatExpr::binary(op, sub(*a), sub(*b)),
            FlatExpr::If {
                branches,
                otherwise,
            } => FlatExpr::If {
                branches: branches
                    .into_iter()
                    .map(|(c, v)| (sub(c), sub(v)))
                    .collect(),
                otherwise: Box::new(sub(*otherwise)),
            },
            FlatExpr::Builtin(b, args) if !reads_as_written(b) => {
                FlatExpr::Builtin(b, args.into_iter().map(sub).collect())
            }
            FlatExpr::Call(f, args) => FlatExpr::Call(f, args.into_iter().map(sub).collect()),
            other => other,
        }
    }
}

/// Whether the branch of an if-statement with condition `c` (the else-branch if `None`) is
/// the one taken, the conditions of the branches before it being `earlier`.
fn branch_taken(earlier: &[FlatExpr], c: Option<&FlatExpr>) -> FlatExpr {
    let boolean = |b| FlatExpr::Literal(Literal::Boolean(b));
    let mut branches: Vec<(FlatExpr, FlatExpr)> = earlier
        .iter()
        .map(|e| (e.clone(), boolean(false)))
        .collect();
    branches.extend(c.map(|c| (c.clone(), boolean(true))));
    let otherwise = Box::new(boolean(c.is_none()));
    FlatExpr::If {
        branches,
        otherwise,
    }
}

/// The asserts of a branch of an if-statement, checked only when the branch is taken:
/// `assert(guard implies condition)` (spec 11.2.7 reads the if-statement as executed).
fn guarded(asserts: &[EquationKind], guard: &FlatExpr) -> Vec<EquationKind> {
    let boolean = |b| FlatExpr::Literal(Literal::Boolean(b));
    asserts
        .iter()
        .map(|kind| match kind {
            EquationKind::Assert {
                condition,
                message,
                warning,
            } => EquationKind::Assert {
                condition: FlatExpr::If {
                    branches: vec![(guard.clone(), condition.clone())],
                    otherwise: Box::new(boolean(true)),
                },
                message: message.clone(),
                warning: *warning,
            },
            other => other.clone(),
        })
        .collect()
}

fn is_assert(function: &crate::syntax::ast::ComponentRef) -> bool {
    matches!(function.parts.as_slice(), [p] if p.ident.name == "assert") && !function.global
}

/// `assert(...)` and `terminate(...)`: statements that become equations as they are.
fn is_assertion(function: &crate::syntax::ast::ComponentRef) -> bool {
    matches!(function.parts.as_slice(), [p] if p.ident.name == "assert" || p.ident.name == "terminate")
        && !function.global
}

fn reads_as_written(b: BuiltinCall) -> bool {
    use BuiltinCall::*;
    matches!(b, Der | Pre | Edge | Change | Delay)
}

fn statement_name(kind: &StatementKind) -> &'static str {
    match kind {
        StatementKind::Assign { .. } => "an assignment",
        StatementKind::Call { .. } => "a call statement",
        StatementKind::MultiAssign { .. } => "an assignment of several outputs `(a, b) := f(x)`",
        StatementKind::Break => "`break`",
        StatementKind::Return => "`return`",
        StatementKind::If { .. } => "an if-statement",
        StatementKind::For { .. } => "a for-statement",
        StatementKind::While { .. } => "a while-statement",
        StatementKind::When { .. } => "a when-statement",
    }
}
