//! Forward-mode rules of the built-in functions for `smooth_order_expr`: the chain rule
//! `d f(u) = f'(u) * du` element-wise for the functions of spec 3.7.3, `atan2`, `min`/`max`
//! and `abs` by the side taken (their kink is where `smoothOrder` promises none is
//! crossed), `noEvent`, `smooth` and `homotopy` (the actual expression), `sum`, `sqrt`;
//! piecewise constant functions and Integer results have derivative zero. Reads the
//! call's arguments; produces the tangent or `None` for a function without a rule.

use super::smooth_order_expr::{
    Duals, Tangent, add, call, minus, negate, number, over, relation, square, tangent, times,
};
use crate::syntax::ast::{BinaryOp, Expr, ExprKind, Span};

const ZERO_DERIVATIVE: &[&str] = &[
    "floor", "ceil", "integer", "sign", "div", "mod", "rem", "size", "ndims", "Integer", "String",
    "initial", "terminal",
];

/// The tangent of the built-in call `name(args)`.
pub(super) fn builtin(name: &str, args: &[Expr], duals: &dyn Duals, span: Span) -> Option<Tangent> {
    if ZERO_DERIVATIVE.contains(&name) {
        return Some(Tangent::Zero);
    }
    match (name, args) {
        ("noEvent" | "sum" | "transpose" | "vector" | "scalar", [u]) => {
            Some(wrap(name, tangent(u, duals)?, span))
        }
        ("smooth", [_, u]) | ("homotopy", [u, _]) => tangent(u, duals),
        ("atan2", [y, x]) => atan2(y, x, duals),
        ("min" | "max", [a, b]) => extremum(name, a, b, duals),
        ("abs", [u]) => chain(u, call("sign", vec![u.clone()], span), duals),
        (_, [u]) => {
            let factor = derivative_of(name, u, span)?;
            chain(u, factor, duals)
        }
        _ => None,
    }
}

fn wrap(name: &str, t: Tangent, span: Span) -> Tangent {
    match t {
        Tangent::Zero => Tangent::Zero,
        Tangent::Of(d) => Tangent::Of(call(name, vec![d], span)),
    }
}

/// `factor .* du`.
fn chain(u: &Expr, factor: Expr, duals: &dyn Duals) -> Option<Tangent> {
    Some(match tangent(u, duals)? {
        Tangent::Zero => Tangent::Zero,
        Tangent::Of(d) => Tangent::Of(times(factor, d)),
    })
}

/// `f'(u)` for the elementary functions.
fn derivative_of(name: &str, u: &Expr, span: Span) -> Option<Expr> {
    let f = |n: &str| call(n, vec![u.clone()], span);
    let one = || number("1.0", span);
    Some(match name {
        "sin" => f("cos"),
        "cos" => negate(f("sin")),
        "tan" => over(one(), square(f("cos"))),
        "exp" => f("exp"),
        "log" => over(one(), u.clone()),
        "log10" => over(
            one(),
            times(u.clone(), call("log", vec![number("10.0", span)], span)),
        ),
        "sqrt" => over(number("0.5", span), f("sqrt")),
        "asin" => over(
            one(),
            call("sqrt", vec![minus(one(), square(u.clone()))], span),
        ),
        "acos" => negate(over(
            one(),
            call("sqrt", vec![minus(one(), square(u.clone()))], span),
        )),
        "atan" => over(one(), add(one(), square(u.clone()))),
        "sinh" => f("cosh"),
        "cosh" => f("sinh"),
        "tanh" => minus(one(), square(f("tanh"))),
        _ => return None,
    })
}

/// `d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)`.
fn atan2(y: &Expr, x: &Expr, duals: &dyn Duals) -> Option<Tangent> {
    let (dy, dx) = (tangent(y, duals)?, tangent(x, duals)?);
    if matches!((&dy, &dx), (Tangent::Zero, Tangent::Zero)) {
        return Some(Tangent::Zero);
    }
    let (dy, dx) = (dy.or_zero(y), dx.or_zero(x));
    let numerator = minus(times(x.clone(), dy), times(y.clone(), dx));
    let denominator = add(square(x.clone()), square(y.clone()));
    Some(Tangent::Of(over(numerator, denominator)))
}

/// `min(a, b)`: the tangent of the side taken (`a` on a tie).
fn extremum(name: &str, a: &Expr, b: &Expr, duals: &dyn Duals) -> Option<Tangent> {
    let (ta, tb) = (tangent(a, duals)?, tangent(b, duals)?);
    if matches!((&ta, &tb), (Tangent::Zero, Tangent::Zero)) {
        return Some(Tangent::Zero);
    }
    let op = if name == "min" {
        BinaryOp::Le
    } else {
        BinaryOp::Ge
    };
    let condition = relation(op, a.clone(), b.clone());
    let span = a.span;
    let kind = ExprKind::If {
        branches: vec![(condition, ta.or_zero(a))],
        otherwise: Box::new(tb.or_zero(b)),
    };
    Some(Tangent::Of(Expr { kind, span }))
}
