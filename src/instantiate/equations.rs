//! AST equations -> flat equations, in the scope of the instance that brings them: arrays
//! expanded element by element, `for` loops unrolled, `if` on parameters decided, `connect`
//! set aside for the connection sets. Also the experiment annotation.
//!
//! Reads the instance tree and its flat variables; adds equations to the flat model.

use crate::eval::Value;
use crate::flat::{EquationKind, Experiment, FlatExpr, Origin};
use crate::library::ClassId;
use crate::syntax::ast::{
    self, Argument, Equation, ExprKind, FunctionArg, FunctionArgs, ModificationValue, Span,
};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::modifier::Scope;
use super::resolve::Selection;
use super::tree::InstanceId;

/// A `connect` waiting for the connection sets: the instance it is written in and the two
/// connectors it joins.
pub struct PendingConnect {
    pub scope: InstanceId,
    pub from: Selection,
    pub to: Selection,
    /// For a side written through an `outer` component (spec 5.4), whether it is inside:
    /// told by the reference as written, before the outer is resolved (spec 9.1.2).
    pub through_outer: [Option<bool>; 2],
    pub span: Span,
}

impl<'a> Instantiator<'a> {
    /// Every equation (not algorithm) written in the instance tree, with the scope it is
    /// written in, in instance order.
    pub(crate) fn written_equations(&self) -> Vec<(Scope, &'a Equation)> {
        let mut out = Vec::new();
        for (k, instance) in self.tree.instances.iter().enumerate() {
            for source in &instance.equations {
                let scope = Scope {
                    instance: Some(InstanceId(k as u32)),
                    class: source.class,
                };
                out.extend(source.equations.iter().map(|e| (scope, e)));
            }
        }
        out
    }

    pub(crate) fn translate_equations(&mut self) {
        for k in 0..self.tree.instances.len() {
            let id = InstanceId(k as u32);
            for source in self.tree.instances[k].equations.clone() {
                let scope = Scope {
                    instance: Some(id),
                    class: source.class,
                };
                let origin_component = self.instance(id).path.clone();
                let mut out = Vec::new();
                for e in source.equations {
                    self.equation(e, scope, &Locals::default(), &mut out);
                }
                if !source.statements.is_empty() {
                    self.algorithm(source.statements, scope, &mut out);
                }
                for mut eq in out {
                    eq.origin.component = origin_component.clone();
                    if source.initial {
                        self.flat.model.initial_equations.push(eq);
                    } else {
                        self.flat.model.equations.push(eq);
                    }
                }
            }
        }
    }

    fn equation(
        &mut self,
        e: &'a Equation,
        scope: Scope,
        locals: &Locals,
        out: &mut Vec<crate::flat::Equation>,
    ) {
        let origin = Origin {
            component: String::new(),
            span: e.span,
        };
        let push = |out: &mut Vec<crate::flat::Equation>, kind| {
            out.push(crate::flat::Equation {
                kind,
                origin: origin.clone(),
            })
        };
        match &e.kind {
            ast::EquationKind::Simple { lhs, rhs } => {
                if let ast::ExprKind::Tuple(targets) = &lhs.kind {
                    let pairs = self.tuple_equation(targets, rhs, scope, locals);
                    for (a, b) in pairs.unwrap_or_default() {
                        push(out, EquationKind::Equal(a, b));
                    }
                    return;
                }
                if let Some(pairs) = self.record_equation(lhs, rhs, scope, locals, e.span) {
                    for (a, b) in pairs.into_iter().flatten() {
                        push(out, EquationKind::Equal(a, b));
                    }
                    return;
                }
                let (Some(l), Some(r)) = (
                    self.translate(lhs, scope, locals),
                    self.translate(rhs, scope, locals),
                ) else {
                    return;
                };
                if l.dims != r.dims && r.dims.is_empty() {
                    let errors = self.errors.len();
                    let pairs = self.array_output_equation(l.clone(), rhs, scope, locals);
                    if let Some(pairs) = pairs {
                        pairs
                            .into_iter()
                            .for_each(|(a, b)| push(out, EquationKind::Equal(a, b)));
                        return;
                    }
                    self.errors.truncate(errors);
                }
                if l.dims != r.dims {
                    let kind = InstErrorKind::ShapeMismatch {
                        what: "the two sides of the equation".into(),
                        left: format!("{:?}", l.dims),
                        right: format!("{:?}", r.dims),
                    };
                    self.error(kind, e.span);
                    return;
                }
                for (a, b) in l.elements.into_iter().zip(r.elements) {
                    push(out, EquationKind::Equal(a, b));
                }
            }
            ast::EquationKind::For { indices, body } => {
                self.for_equation(indices, body, scope, locals, out)
            }
            ast::EquationKind::If {
                branches,
                otherwise,
            } => {
                if let Some(kind) =
                    self.if_equation(branches, otherwise.as_deref(), scope, locals, out)
                {
                    push(out, kind);
                }
            }
            ast::EquationKind::When { branches } => {
                let mut flat = Vec::new();
                for (c, body) in branches {
                    let mut inner = Vec::new();
                    body.iter()
                        .for_each(|b| self.equation(b, scope, locals, &mut inner));
                    let inner = self.when_body(inner);
                    // `when {c1, c2}` acts when any element becomes true: the same as
                    // `when c1 then .. elsewhen c2 then ..` with the same body (spec 8.3.5)
                    let elements = match &c.kind {
                        ast::ExprKind::Array(items) if !items.is_empty() => items.iter().collect(),
                        _ => vec![c],
                    };
                    for element in elements {
                        let Some(c) = self.translate_scalar(element, scope, locals) else {
                            return;
                        };
                        flat.push((c, inner.clone()));
                    }
                }
                push(out, EquationKind::When { branches: flat });
            }
            ast::EquationKind::Connect { from, to } => {
                self.connect(from, to, scope, locals, e.span)
            }
            ast::EquationKind::Call { function, args } => {
                if let Some(kind) = self.call_equation(function, args, scope, locals, e.span) {
                    push(out, kind);
                }
            }
        }
    }

    fn for_equation(
        &mut self,
        indices: &'a [ast::ForIndex],
        body: &'a [Equation],
        scope: Scope,
        locals: &Locals,
        out: &mut Vec<crate::flat::Equation>,
    ) {
        let Some((first, rest)) = indices.split_first() else {
            body.iter()
                .for_each(|b| self.equation(b, scope, locals, out));
            return;
        };
        let Some(range) = &first.range else {
            self.unsupported(
                "for-loops without `in` (range deduced from use)",
                first.name.span,
            );
            return;
        };
        if self.range_within_limit(range, scope, locals).is_none() {
            return;
        }
        let Some(values) = self.integer_values(range, scope, locals) else {
            return;
        };
        // Nested loops multiply: count the equations written, not the ranges; stop at the
        // first size error (this loop's or a nested one's).
        let (before, errors) = (out.len(), self.errors.len());
        for v in values {
            let inner = locals.with(&first.name.name, v);
            self.for_equation(rest, body, scope, &inner, out);
            let written = out.len() - before;
            if written > super::structural::MAX_DECLARED_ELEMENTS {
                let what = "the equations of this for-loop";
                self.within_size_limit(&[written], what, range.span);
            }
            let too_large =
                |e: &super::error::InstError| matches!(e.kind, InstErrorKind::TooLarge { .. });
            if self.errors[errors..].iter().any(too_large) {
                out.truncate(before);
                return;
            }
        }
    }

    /// The values of a for-range: an Integer vector known at compile time.
    pub(crate) fn integer_values(
        &mut self,
        range: &ast::Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Vec<i64>> {
        if self.type_as_size(range, scope).is_some() {
            let what = "a for-range that is a type (`for e in E loop`, `for b in Boolean loop`)";
            return self.not_here(what, range.span);
        }
        let value = self.structural(range, scope, locals, "a for-range")?;
        let values: Option<Vec<i64>> = match &value {
            Value::Array(a) => a
                .elements()
                .iter()
                .map(|v| {
                    if let Value::Integer(i) = v {
                        Some(*i)
                    } else {
                        None
                    }
                })
                .collect(),
            Value::Integer(i) => {
                let message = format!("the range of this iterator is the scalar {i}");
                self.broken(super::Rule::ScalarForRange, message, range.span);
                return None;
            }
            _ => None,
        };
        if values.is_none() {
            let reason = format!("it is {}, not a vector of Integers", value.type_text());
            self.error(
                InstErrorKind::NotStructural {
                    what: "a for-range".into(),
                    reason,
                },
                range.span,
            );
        }
        values
    }

    /// An if-equation: decided now when its conditions are parameters, else kept.
    fn if_equation(
        &mut self,
        branches: &'a [(ast::Expr, Vec<Equation>)],
        otherwise: Option<&'a [Equation]>,
        scope: Scope,
        locals: &Locals,
        out: &mut Vec<crate::flat::Equation>,
    ) -> Option<EquationKind> {
        if let Some(chosen) = self.decided_branch(branches, otherwise, scope, locals) {
            chosen
                .iter()
                .for_each(|b| self.equation(b, scope, locals, out));
            return None;
        }
        let mut flat = Vec::new();
        for (c, body) in branches {
            let c = self.translate_scalar(c, scope, locals)?;
            let mut inner = Vec::new();
            body.iter()
                .for_each(|b| self.equation(b, scope, locals, &mut inner));
            flat.push((c, inner));
        }
        let mut rest = Vec::new();
        otherwise
            .unwrap_or_default()
            .iter()
            .for_each(|b| self.equation(b, scope, locals, &mut rest));
        Some(EquationKind::If {
            branches: flat,
            otherwise: rest,
        })
    }

    /// The branch taken when every condition up to it is known now; the parameters the
    /// conditions read count as structural only when it is.
    fn decided_branch(
        &mut self,
        branches: &'a [(ast::Expr, Vec<Equation>)],
        otherwise: Option<&'a [Equation]>,
        scope: Scope,
        locals: &Locals,
    ) -> Option<&'a [Equation]> {
        let before = self.structural_uses.len();
        let branch = self.decide_branch(branches, otherwise, scope, locals);
        if branch.is_none() {
            self.structural_uses.truncate(before);
        }
        branch
    }

    fn decide_branch(
        &mut self,
        branches: &'a [(ast::Expr, Vec<Equation>)],
        otherwise: Option<&'a [Equation]>,
        scope: Scope,
        locals: &Locals,
    ) -> Option<&'a [Equation]> {
        for (c, body) in branches {
            let known = match self.quiet_structural(c, scope, locals) {
                Some(v) => v,
                None => self.graph_condition(c, scope, locals)?,
            };
            match known {
                Value::Boolean(true) => return Some(body),
                Value::Boolean(false) => continue,
                _ => return None,
            }
        }
        Some(otherwise.unwrap_or_default())
    }

    /// The branch of an if-expression (an index into `branches`, or `branches.len()` for
    /// the `else`) when every condition up to it is known now; its parameters then count
    /// as structural.
    pub(crate) fn decided_expression_branch(
        &mut self,
        branches: &'a [(ast::Expr, ast::Expr)],
        scope: Scope,
        locals: &Locals,
    ) -> Option<usize> {
        let before = self.structural_uses.len();
        for (k, (c, _)) in branches.iter().enumerate() {
            match self.quiet_structural(c, scope, locals) {
                Some(Value::Boolean(true)) => return Some(k),
                Some(Value::Boolean(false)) => continue,
                _ => {
                    self.structural_uses.truncate(before);
                    return None;
                }
            }
        }
        Some(branches.len())
    }

    /// Evaluates now if possible, recording nothing when it is not.
    fn quiet_structural(&mut self, e: &ast::Expr, scope: Scope, locals: &Locals) -> Option<Value> {
        let errors = self.errors.len();
        let value = self.structural(e, scope, locals, "a condition");
        self.errors.truncate(errors);
        value
    }

    pub(crate) fn call_equation(
        &mut self,
        function: &'a ast::ComponentRef,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<EquationKind> {
        let name: Vec<&str> = function
            .parts
            .iter()
            .map(|p| p.ident.name.as_str())
            .collect();
        let exprs: Vec<&'a ast::Expr> = args
            .positional
            .iter()
            .filter_map(|a| {
                if let FunctionArg::Expr(e) = a {
                    Some(e)
                } else {
                    None
                }
            })
            .collect();
        match (name.as_slice(), exprs.as_slice()) {
            (["assert"], [condition, message, rest @ ..]) => {
                let condition = self.translate_scalar(condition, scope, locals)?;
                let message = self.message(message, scope, locals)?;
                let named = args.named.iter().find(|n| n.name.name == "level");
                let level = match (rest.first(), named.map(|n| &n.value)) {
                    (Some(l), _) => Some(*l),
                    (None, Some(FunctionArg::Expr(l))) => Some(l),
                    _ => None,
                };
                let warning = match level {
                    Some(l) => self.assertion_warning(l, scope, locals)?,
                    None => false,
                };
                Some(EquationKind::Assert {
                    condition,
                    message,
                    warning,
                })
            }
            (["terminate"], [message]) => Some(EquationKind::Terminate(
                self.message(message, scope, locals)?,
            )),
            (["reinit"], [target, value]) => {
                let FlatExpr::Var(v) = self.translate_scalar(target, scope, locals)? else {
                    self.unsupported("`reinit` of something that is not a variable", target.span);
                    return None;
                };
                Some(EquationKind::Reinit(
                    v,
                    self.translate_scalar(value, scope, locals)?,
                ))
            }
            (["Connections", "branch" | "root" | "potentialRoot"], _) => {
                self.connections_equation(function, args, scope, locals, span);
                None
            }
            (["Connections", op], _) => {
                let kind = InstErrorKind::UnknownName {
                    name: format!("Connections.{op}"),
                    suggestions: super::error::suggestions(op, ["branch", "root", "potentialRoot"]),
                };
                self.error(kind, span);
                None
            }
            _ => {
                self.unsupported(
                    &format!("the call equation `{}(...)`", name.join(".")),
                    span,
                );
                None
            }
        }
    }

    fn connect(
        &mut self,
        from: &'a ast::ComponentRef,
        to: &'a ast::ComponentRef,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) {
        let Some(instance) = scope.instance else {
            return;
        };
        if self.disabled_in(instance, from).is_some() || self.disabled_in(instance, to).is_some() {
            // A connection to a disabled conditional component is removed (spec 4.4.5).
            return;
        }
        let (Some(a), Some(b)) = (
            self.select(instance, from, scope, locals),
            self.select(instance, to, scope, locals),
        ) else {
            return;
        };
        let through_outer = [from, to].map(|r| self.outer_side(instance, r));
        if through_outer.contains(&Some(false)) {
            // An outer connector is an outside one of each instance that names it (spec
            // 9.1.2), so one set would hold it from several sides: not handled yet.
            self.unsupported("`connect` of an `outer` connector", span);
            return;
        }
        self.wiring.pending.push(PendingConnect {
            scope: instance,
            from: a,
            to: b,
            through_outer,
            span,
        });
    }

    /// Defaults of the simulation from `annotation(experiment(...))` of the model.
    pub(crate) fn read_experiment(&mut self, class: ClassId) {
        let Some(annotation) = self
            .library
            .def(class)
            .and_then(|d| d.composition())
            .and_then(|c| c.annotation.as_ref())
        else {
            return;
        };
        let mut experiment = Experiment::default();
        for argument in &annotation.arguments {
            let Argument::Modify(m) = argument else {
                continue;
            };
            if m.name.dotted() != "experiment" {
                continue;
            }
            let Some(args) = m.modification.as_ref().and_then(|x| x.arguments.as_ref()) else {
                continue;
            };
            for a in &args.arguments {
                let Argument::Modify(field) = a else { continue };
                let value = field
                    .modification
                    .as_ref()
                    .and_then(|x| x.binding.as_ref())
                    .and_then(|b| match &b.value {
                        ModificationValue::Expr(e) => number(e),
                        ModificationValue::Break(_) => None,
                    });
                match field.name.dotted().as_str() {
                    "StartTime" => experiment.start_time = value,
                    "StopTime" => experiment.stop_time = value,
                    "Interval" => experiment.interval = value,
                    "Tolerance" => experiment.tolerance = value,
                    _ => {}
                }
            }
        }
        self.flat.model.experiment = experiment;
    }
}

impl<'a> Instantiator<'a> {
    /// Whether the `level` of an `assert` (spec 8.3.7), a parameter expression of type
    /// `AssertionLevel`, is `AssertionLevel.warning`.
    fn assertion_warning(
        &mut self,
        level: &'a ast::Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<bool> {
        let value = self.structural(level, scope, locals, "the level of `assert`")?;
        match value {
            Value::Enum {
                type_name, literal, ..
            } if type_name == "AssertionLevel" => Some(literal == "warning"),
            other => {
                let kind = InstErrorKind::WrongArgument {
                    function: "assert".into(),
                    expected: "an `AssertionLevel` as its level".into(),
                    found: other.type_text(),
                };
                self.error(kind, level.span);
                None
            }
        }
    }
}

fn number(e: &ast::Expr) -> Option<f64> {
    match &e.kind {
        ExprKind::Integer(t) | ExprKind::Real(t) => t.parse().ok(),
        ExprKind::Unary {
            op: ast::UnaryOp::Minus,
            operand,
        } => number(operand).map(|x| -x),
        _ => None,
    }
}
