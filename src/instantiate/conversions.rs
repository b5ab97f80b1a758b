//! The conversion functions of the predefined types (spec 3.7.1, 4.9.5) and the string
//! operations on constants: `String(x, ...)` is evaluated when compiling (the flat model
//! holds strings only as literals), `Integer(e)` of an enumeration value is its ordinal,
//! and `==`, `<>`, `<`... and `+` of two string literals are folded. `String` and `Integer`
//! name these conversions only where no component or class of that name is visible.
//!
//! The message of an `assert` or `terminate` is computed now when it can be (`"n = " +
//! String(n)` of a parameter `n`); one that converts a value of the simulation with
//! `String` is kept as the text written (the report shows the expression, not its value).
//!
//! Reads the instance tree (for the evaluator's values); produces flat expressions or
//! records errors.

use crate::eval::Value;
use crate::flat::{FlatExpr, Literal, ScalarType};
use crate::syntax::ast::{BinaryOp, CallTarget, Expr, ExprKind, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::{Locals, Shaped};
use super::lookup::TypeRef;
use super::modifier::Scope;

impl<'a> Instantiator<'a> {
    /// Whether the call `e` is the predefined conversion `name` (`String` or `Integer`): a
    /// one-part name that no class of the scope redefines.
    pub(crate) fn is_conversion(&self, target: &CallTarget, name: &str, scope: Scope) -> bool {
        let CallTarget::Ref(r) = target else {
            return false;
        };
        if r.global || r.parts.len() != 1 || r.parts[0].ident.name != name {
            return false;
        }
        let written = r.as_name(1);
        matches!(
            self.class_in_scope(scope.instance, scope.class, &written),
            None | Some(TypeRef::Builtin(_))
        )
    }

    /// `String(x, minimumLength = n, leftJustified = b, significantDigits = d)` or
    /// `String(r, format = "6.2f")`: the text, computed now from the constant arguments.
    pub(crate) fn string_conversion(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Shaped> {
        let quiet = self.evaluate_quietly(e, scope, locals);
        if let Err(error) = &quiet
            && matches!(error.kind, crate::eval::EvalErrorKind::NotConstant { .. })
        {
            let what = "`String` of a value that changes during the simulation (hydrosim \
                        has strings only as constants)";
            self.unsupported(what, e.span);
            return None;
        }
        let what = "the value converted by `String`";
        let value = match quiet {
            Ok(v) => v,
            Err(_) => self.structural(e, scope, locals, what)?,
        };
        match value {
            Value::String(s) => Some(Shaped::scalar(FlatExpr::Literal(Literal::String(escape(
                &s,
            ))))),
            other => {
                let kind = InstErrorKind::WrongArgument {
                    function: "String".into(),
                    expected: "a Real, Integer, Boolean or enumeration value".into(),
                    found: other.type_text(),
                };
                self.error(kind, e.span);
                None
            }
        }
    }

    /// The message of an `assert` or `terminate`: its value when known now, the text as
    /// written when it converts values of the simulation to strings, else translated.
    pub(crate) fn message(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<FlatExpr> {
        if !calls_string(e) {
            return self.translate_scalar(e, scope, locals);
        }
        let text = match self.evaluate_quietly(e, scope, locals) {
            Ok(Value::String(s)) => s,
            Err(error) if matches!(error.kind, crate::eval::EvalErrorKind::NotConstant { .. }) => {
                crate::syntax::printer::print_expr(e)
            }
            _ => return self.translate_scalar(e, scope, locals),
        };
        Some(FlatExpr::Literal(Literal::String(escape(&text))))
    }

    /// `Integer(e)`: the ordinal (1, 2, ...) of an enumeration value (spec 4.9.5.2).
    pub(crate) fn integer_conversion(
        &mut self,
        mut args: Vec<Shaped>,
        span: Span,
    ) -> Option<Shaped> {
        let wrong = |found: String| InstErrorKind::WrongArgument {
            function: "Integer".into(),
            expected: "one enumeration value".into(),
            found,
        };
        if args.len() != 1 {
            self.error(wrong(format!("{} arguments", args.len())), span);
            return None;
        }
        let arg = args.pop()?;
        let Some(x) = arg.clone().into_scalar() else {
            self.error(wrong(arg.shape_text()), span);
            return None;
        };
        match &x {
            FlatExpr::Literal(Literal::Enum { index, .. }) => Some(Shaped::scalar(
                FlatExpr::Literal(Literal::Integer(i64::from(*index))),
            )),
            x if self.is_enumeration_valued(x) => Some(Shaped::scalar(FlatExpr::Builtin(
                crate::flat::BuiltinCall::Ordinal,
                vec![x.clone()],
            ))),
            other => {
                let found = self.kind_text(other);
                self.error(wrong(found), span);
                None
            }
        }
    }
}

impl Instantiator<'_> {
    /// Whether `x` is a value of an enumeration type: a literal, a variable, its `pre`, or
    /// an if-expression of such (a package constant's element picked by a variable, NaN
    /// outside the array).
    fn is_enumeration_valued(&self, x: &FlatExpr) -> bool {
        match x {
            FlatExpr::Literal(Literal::Enum { .. }) => true,
            FlatExpr::Var(v) => matches!(
                self.flat.model.variable(*v).ty,
                ScalarType::Enumeration { .. }
            ),
            FlatExpr::Builtin(crate::flat::BuiltinCall::Pre, args) => {
                args.len() == 1 && self.is_enumeration_valued(&args[0])
            }
            FlatExpr::If {
                branches,
                otherwise,
            } => {
                // An index outside the array picks NaN (variable_subscript.rs).
                let no_value =
                    matches!(**otherwise, FlatExpr::Literal(Literal::Real(r)) if r.is_nan());
                branches.iter().all(|(_, e)| self.is_enumeration_valued(e))
                    && (no_value || self.is_enumeration_valued(otherwise))
            }
            _ => false,
        }
    }

    /// What a non-enumeration argument is, for the message.
    fn kind_text(&self, x: &FlatExpr) -> String {
        match x {
            FlatExpr::Var(v) => match &self.flat.model.variable(*v).ty {
                ScalarType::Real => "a Real variable".into(),
                ScalarType::Integer => "an Integer variable".into(),
                ScalarType::Boolean => "a Boolean variable".into(),
                _ => "a String variable".into(),
            },
            FlatExpr::Literal(Literal::Real(_)) => "a Real number".into(),
            FlatExpr::Literal(Literal::Integer(_)) => "an Integer number".into(),
            _ => "an expression that is not an enumeration value".into(),
        }
    }
}

/// `a op b` for two string literals, folded: comparisons give a Boolean, `+` joins; `None`
/// when either side is not a string literal.
pub(crate) fn fold_strings(op: BinaryOp, l: &Shaped, r: &Shaped) -> Option<Shaped> {
    let (FlatExpr::Literal(Literal::String(a)), FlatExpr::Literal(Literal::String(b))) =
        (single(l)?, single(r)?)
    else {
        return None;
    };
    let (x, y) = (crate::eval::unescape(a), crate::eval::unescape(b));
    let boolean = |v: bool| Some(Shaped::scalar(FlatExpr::Literal(Literal::Boolean(v))));
    match op {
        BinaryOp::Eq => boolean(x == y),
        BinaryOp::Ne => boolean(x != y),
        BinaryOp::Lt => boolean(x < y),
        BinaryOp::Le => boolean(x <= y),
        BinaryOp::Gt => boolean(x > y),
        BinaryOp::Ge => boolean(x >= y),
        BinaryOp::Add => Some(Shaped::scalar(FlatExpr::Literal(Literal::String(format!(
            "{a}{b}"
        ))))),
        _ => None,
    }
}

fn single(s: &Shaped) -> Option<&FlatExpr> {
    match s.elements.as_slice() {
        [one] if s.dims.is_empty() => Some(one),
        _ => None,
    }
}

/// A string value written back as the text of a literal (`"` and `\` escaped).
fn escape(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

/// Whether `e` calls `String` anywhere (in a concatenation of messages).
fn calls_string(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Call {
            function: CallTarget::Ref(r),
            ..
        } => r.parts.len() == 1 && r.parts[0].ident.name == "String",
        ExprKind::Binary { lhs, rhs, .. } => calls_string(lhs) || calls_string(rhs),
        ExprKind::If {
            branches,
            otherwise,
        } => branches.iter().any(|(_, v)| calls_string(v)) || calls_string(otherwise),
        _ => false,
    }
}
