//! Rules on values (spec 3, 4.5, 8.3.7): an Integer bound to a Real, constant arguments
//! outside a function's domain, `sign`/`abs` of a Boolean, an `assert` condition that is
//! not a Boolean, a constant bound to a parameter or a variable, `flow` on a non-Real.
//!
//! Reads the flat variables and equations and the instance tree (for spans); adds errors.

use super::Rule;
use crate::flat::{
    BuiltinCall, Connection, EquationKind, FlatExpr, Literal, ScalarType, VarId, Variability,
};
use crate::instantiate::Instantiator;
use crate::syntax::ast::{BinaryOp, Span, UnaryOp};

/// How deep a constant's binding is followed when computing a constant argument.
const MAX_CONSTANT_DEPTH: usize = 16;

impl<'a> Instantiator<'a> {
    pub(super) fn value_rules(&mut self) {
        for k in 0..self.flat.model.variables.len() {
            self.variable_rules(VarId(k as u32));
        }
        let mut found = Vec::new();
        for equation in self.flat.model.equations.iter() {
            let span = equation.origin.span;
            // A parameter's value counts outside if- and when-clauses only (a branch may
            // guard the call).
            let unguarded = matches!(equation.kind, EquationKind::Equal(..));
            equation_exprs(&equation.kind, &mut |e| {
                let faults = self.expr_faults(e, unguarded).into_iter();
                found.extend(faults.map(|(rule, message, _)| (rule, message, span)));
            });
            if let EquationKind::Assert { condition, .. } = &equation.kind
                && self.is_boolean(condition) == Some(false)
            {
                let m = "the condition of this `assert` is a number, not a Boolean".to_string();
                found.push((Rule::AssertCondition, m, equation.origin.span));
            }
        }
        for (rule, message, span) in found {
            self.broken(rule, message, span);
        }
    }

    /// The rules one flat variable and its binding can break.
    fn variable_rules(&mut self, v: VarId) {
        let variable = self.flat.model.variable(v);
        let span = variable.origin.span;
        let name = variable.name.clone();
        let mut found = Vec::new();
        if variable.connection != Connection::Potential && variable.ty != ScalarType::Real {
            let prefix = match variable.connection {
                Connection::Flow => "flow",
                _ => "stream",
            };
            let m = format!("`{name}` is declared `{prefix}` but is not a Real");
            found.push((Rule::FlowNotReal, m, span));
        }
        if let Some(binding) = &variable.binding {
            if variable.ty == ScalarType::Integer && self.is_real(binding) == Some(true) {
                let m = format!("the Integer `{name}` is bound to a Real value");
                found.push((Rule::IntegerFromReal, m, span));
            }
            if let Some(m) = self.variability_fault(variable.variability, &name, binding) {
                found.push((Rule::BindingVariability, m, span));
            }
            found.extend(
                self.expr_faults(binding, true)
                    .into_iter()
                    .map(|(r, m, _)| (r, m, span)),
            );
        }
        for (rule, message, span) in found {
            self.broken(rule, message, span);
        }
    }

    /// Why a variable of `variability` cannot be bound to `binding`, if it cannot.
    fn variability_fault(
        &self,
        variability: Variability,
        name: &str,
        binding: &FlatExpr,
    ) -> Option<String> {
        // A parameter bound to a variable is E0503, found where its value is computed.
        if variability != Variability::Constant {
            return None;
        }
        let allowed = |v: Variability| v == Variability::Constant;
        let what = "constant";
        let mut fault = None;
        visit(binding, &mut |e| match e {
            FlatExpr::Time if fault.is_none() => {
                fault = Some(format!(
                    "the {what} `{name}` is bound to an expression of `time`"
                ));
            }
            FlatExpr::Var(u) if fault.is_none() => {
                let used = self.flat.model.variable(*u);
                if !allowed(used.variability) {
                    let kind = variability_name(used.variability);
                    fault = Some(format!(
                        "the {what} `{name}` is bound to the {kind} `{}`",
                        used.name
                    ));
                }
            }
            _ => {}
        });
        fault
    }

    /// The rules an expression breaks wherever it is written: constant arguments outside a
    /// function's domain, `sign`/`abs` of a Boolean; with `parameters`, also arguments
    /// computed from parameters as declared, outside if-expressions.
    fn expr_faults(&self, expr: &FlatExpr, parameters: bool) -> Vec<(Rule, String, Span)> {
        let mut found = Vec::new();
        visit(expr, &mut |e| {
            let FlatExpr::Builtin(call, args) = e else {
                return;
            };
            let [arg] = args.as_slice() else { return };
            if matches!(call, BuiltinCall::Sign | BuiltinCall::Abs)
                && self.is_boolean(arg) == Some(true)
            {
                let m = format!("`{}` is given a Boolean", call.name());
                found.push((Rule::NumericOfBoolean, m, Span::default()));
            }
            if let Some(x) = self.constant_value(arg, 0, &mut None)
                && outside_domain(*call, x)
            {
                let m = format!(
                    "`{}` is given the constant {x}, outside its domain",
                    call.name()
                );
                found.push((Rule::ConstantOutsideDomain, m, Span::default()));
            }
        });
        if parameters {
            visit_unguarded(expr, &mut |e| found.extend(self.parameter_fault(e)));
        }
        found
    }

    /// A built-in given a value computed from parameters (as declared) outside its domain.
    fn parameter_fault(&self, e: &FlatExpr) -> Option<(Rule, String, Span)> {
        let FlatExpr::Builtin(call, args) = e else {
            return None;
        };
        let [arg] = args.as_slice() else { return None };
        if self.constant_value(arg, 0, &mut None).is_some() {
            return None; // a constant argument: reported as one
        }
        let mut reads = Some(Vec::new());
        let x = self.constant_value(arg, 0, &mut reads)?;
        if !outside_domain(*call, x) {
            return None;
        }
        let names: Vec<String> = reads
            .unwrap_or_default()
            .iter()
            .map(|n| format!("`{n}`"))
            .collect();
        let m = format!(
            "`{}` is given {x}, computed from the declared value of {} {}, outside its domain",
            call.name(),
            if names.len() == 1 {
                "the parameter"
            } else {
                "the parameters"
            },
            names.join(", ")
        );
        Some((Rule::ConstantOutsideDomain, m, Span::default()))
    }

    /// The value of an expression of literals and constants, if it is one; with `reads`
    /// (the parameters read, gathered there), of parameters with their bindings too.
    fn constant_value(
        &self,
        expr: &FlatExpr,
        depth: usize,
        reads: &mut Option<Vec<String>>,
    ) -> Option<f64> {
        if depth > MAX_CONSTANT_DEPTH {
            return None;
        }
        match expr {
            FlatExpr::Literal(Literal::Real(x)) => Some(*x),
            FlatExpr::Literal(Literal::Integer(i)) => Some(*i as f64),
            FlatExpr::Var(v) => {
                let variable = self.flat.model.variable(*v);
                let parameter = variable.variability == Variability::Parameter
                    && variable.attributes.fixed != Some(false);
                match reads {
                    _ if variable.variability == Variability::Constant => {}
                    Some(names) if parameter => {
                        if !names.contains(&variable.name) {
                            names.push(variable.name.clone());
                        }
                    }
                    _ => return None,
                }
                self.constant_value(variable.binding.as_ref()?, depth + 1, reads)
            }
            FlatExpr::Unary(UnaryOp::Minus | UnaryOp::ElemMinus, e) => {
                Some(-self.constant_value(e, depth + 1, reads)?)
            }
            FlatExpr::Unary(UnaryOp::Plus | UnaryOp::ElemPlus, e) => {
                self.constant_value(e, depth + 1, reads)
            }
            FlatExpr::Binary(op, a, b) => {
                let (a, b) = (
                    self.constant_value(a, depth + 1, reads)?,
                    self.constant_value(b, depth + 1, reads)?,
                );
                match op {
                    BinaryOp::Add | BinaryOp::ElemAdd => Some(a + b),
                    BinaryOp::Sub | BinaryOp::ElemSub => Some(a - b),
                    BinaryOp::Mul | BinaryOp::ElemMul => Some(a * b),
                    BinaryOp::Div | BinaryOp::ElemDiv if b != 0.0 => Some(a / b),
                    _ => None,
                }
            }
            _ => None,
        }
    }

    /// Whether an expression is certainly Real (`Some(true)`), certainly not (`Some(false)`:
    /// Integer, Boolean, ...), or of a type not worked out here (a function call).
    fn is_real(&self, expr: &FlatExpr) -> Option<bool> {
        match expr {
            FlatExpr::Literal(Literal::Real(_)) | FlatExpr::Time => Some(true),
            FlatExpr::Literal(_) => Some(false),
            FlatExpr::Var(v) => Some(self.flat.model.variable(*v).ty == ScalarType::Real),
            FlatExpr::Unary(UnaryOp::Not, _) => Some(false),
            FlatExpr::Unary(_, e) => self.is_real(e),
            FlatExpr::Binary(
                BinaryOp::Div | BinaryOp::ElemDiv | BinaryOp::Pow | BinaryOp::ElemPow,
                _,
                _,
            ) => Some(true),
            FlatExpr::Binary(op, a, b) if is_arithmetic(*op) => {
                either_real(self.is_real(a), self.is_real(b))
            }
            FlatExpr::Binary(_, _, _) => Some(false),
            FlatExpr::If {
                branches,
                otherwise,
            } => branches
                .iter()
                .map(|(_, e)| self.is_real(e))
                .fold(self.is_real(otherwise), either_real),
            FlatExpr::Builtin(call, args) => self.builtin_is_real(*call, args),
            FlatExpr::Call(..) => None,
        }
    }

    fn builtin_is_real(&self, call: BuiltinCall, args: &[FlatExpr]) -> Option<bool> {
        use BuiltinCall as B;
        match call {
            B::Abs | B::Min | B::Max | B::Div | B::Mod | B::Rem | B::Pre | B::NoEvent => args
                .iter()
                .map(|a| self.is_real(a))
                .fold(Some(false), either_real),
            B::Integer | B::Ordinal | B::Sign => Some(false),
            B::Edge | B::Change | B::Sample | B::Initial | B::Terminal => Some(false),
            B::Sqrt | B::Sin | B::Cos | B::Tan | B::Asin | B::Acos | B::Atan | B::Atan2 => {
                Some(true)
            }
            B::Sinh | B::Cosh | B::Tanh | B::Exp | B::Log | B::Log10 | B::Der => Some(true),
            _ => None,
        }
    }

    /// Whether an expression is certainly Boolean, certainly a number, or not worked out.
    fn is_boolean(&self, expr: &FlatExpr) -> Option<bool> {
        match expr {
            FlatExpr::Literal(Literal::Boolean(_)) => Some(true),
            FlatExpr::Literal(Literal::Real(_) | Literal::Integer(_)) | FlatExpr::Time => {
                Some(false)
            }
            FlatExpr::Var(v) => match self.flat.model.variable(*v).ty {
                ScalarType::Boolean => Some(true),
                ScalarType::Real | ScalarType::Integer => Some(false),
                _ => None,
            },
            FlatExpr::Unary(UnaryOp::Not, _) => Some(true),
            FlatExpr::Unary(_, e) => self.is_boolean(e),
            FlatExpr::Binary(op, _, _) if is_arithmetic(*op) => Some(false),
            FlatExpr::Binary(..) => Some(true),
            _ => None,
        }
    }
}

fn is_arithmetic(op: BinaryOp) -> bool {
    !matches!(
        op,
        BinaryOp::Lt
            | BinaryOp::Le
            | BinaryOp::Gt
            | BinaryOp::Ge
            | BinaryOp::Eq
            | BinaryOp::Ne
            | BinaryOp::And
            | BinaryOp::Or
    )
}

/// Real if either is; unknown if either is unknown and neither is Real.
fn either_real(a: Option<bool>, b: Option<bool>) -> Option<bool> {
    match (a, b) {
        (Some(true), _) | (_, Some(true)) => Some(true),
        (Some(false), Some(false)) => Some(false),
        _ => None,
    }
}

fn outside_domain(call: BuiltinCall, x: f64) -> bool {
    match call {
        BuiltinCall::Sqrt => x < 0.0,
        BuiltinCall::Log | BuiltinCall::Log10 => x <= 0.0,
        BuiltinCall::Asin | BuiltinCall::Acos => x.abs() > 1.0,
        _ => false,
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Parameter => "parameter",
        Variability::Discrete => "discrete-time variable",
        Variability::Continuous => "continuous-time variable",
    }
}

/// Calls `f` on `expr` and every expression inside it.
pub(super) fn visit<'e>(expr: &'e FlatExpr, f: &mut dyn FnMut(&'e FlatExpr)) {
    f(expr);
    expr.for_each_child(|c| visit(c, f));
}

/// Calls `f` on `expr` and the expressions inside it that are always evaluated: not the
/// branches of an if-expression (nor its later conditions), which a condition may guard.
fn visit_unguarded<'e>(expr: &'e FlatExpr, f: &mut dyn FnMut(&'e FlatExpr)) {
    f(expr);
    match expr {
        FlatExpr::Unary(_, e) => visit_unguarded(e, f),
        FlatExpr::Binary(_, a, b) => {
            visit_unguarded(a, f);
            visit_unguarded(b, f);
        }
        FlatExpr::If { branches, .. } => {
            if let Some((c, _)) = branches.first() {
                visit_unguarded(c, f);
            }
        }
        FlatExpr::Builtin(_, args) | FlatExpr::Call(_, args) => {
            args.iter().for_each(|a| visit_unguarded(a, f))
        }
        FlatExpr::Literal(_) | FlatExpr::Var(_) | FlatExpr::Time => {}
    }
}

/// Calls `f` on each expression an equation holds, nested equations included.
pub(crate) fn equation_exprs<'e>(kind: &'e EquationKind, f: &mut dyn FnMut(&'e FlatExpr)) {
    match kind {
        EquationKind::Equal(a, b) => {
            f(a);
            f(b);
        }
        EquationKind::If {
            branches,
            otherwise,
        } => {
            for (c, body) in branches {
                f(c);
                body.iter().for_each(|e| equation_exprs(&e.kind, f));
            }
            otherwise.iter().for_each(|e| equation_exprs(&e.kind, f));
        }
        EquationKind::When { branches } => {
            for (c, body) in branches {
                f(c);
                body.iter().for_each(|e| equation_exprs(&e.kind, f));
            }
        }
        EquationKind::Reinit(_, e) | EquationKind::Terminate(e) => f(e),
        EquationKind::Assert {
            condition, message, ..
        } => {
            f(condition);
            f(message);
        }
        EquationKind::FlowSum(_) => {}
    }
}
