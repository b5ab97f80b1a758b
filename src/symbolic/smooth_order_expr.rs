//! Forward-mode differentiation of one expression of a function body, on the syntax tree:
//! `tangent(e)` is the directional derivative of `e` when every Real variable `v` of the
//! body moves along its dual `der_v` (spec 12.7.2: the derivative of a function with
//! `smoothOrder`). Rules: sums, products, quotients, powers, the elementary functions of
//! spec 3.7.3, `min`/`max`/`abs` (their derivative on the side taken), `noEvent`/`smooth`,
//! `sum`, if-expressions (the branch taken), array constructors and subscripts; piecewise
//! constant functions (`floor`, `sign`, `integer`, relations) have derivative zero.
//!
//! Reads an expression and which names are Real variables; produces a new expression, or
//! `None` when a part has no rule here (a call of another user function, `der`, tuples):
//! the caller then keeps no derivative.

use crate::syntax::ast::{
    BinaryOp, CallTarget, ComponentRef, Expr, ExprKind, FunctionArg, FunctionArgs, Span, UnaryOp,
};

/// A derivative: structurally zero, or an expression.
#[derive(Clone, Debug)]
pub(super) enum Tangent {
    Zero,
    Of(Expr),
}

/// What the differentiation needs to know of the body's names.
pub(super) trait Duals {
    /// The dual of a Real variable named `name` (`None`: not a Real variable).
    fn dual(&self, name: &str) -> Option<String>;
}

pub(super) fn node(kind: ExprKind, span: Span) -> Expr {
    Expr { kind, span }
}

fn bin(op: BinaryOp, a: Expr, b: Expr) -> Expr {
    let span = a.span;
    node(
        ExprKind::Binary {
            op,
            lhs: Box::new(a),
            rhs: Box::new(b),
        },
        span,
    )
}

fn neg(a: Expr) -> Expr {
    let span = a.span;
    let operand = Box::new(a);
    node(
        ExprKind::Unary {
            op: UnaryOp::Minus,
            operand,
        },
        span,
    )
}

fn real(x: &str, span: Span) -> Expr {
    node(ExprKind::Real(x.to_string()), span)
}

pub(super) fn call(name: &str, args: Vec<Expr>, span: Span) -> Expr {
    let r = ComponentRef {
        global: false,
        parts: vec![crate::syntax::ast::RefPart {
            ident: crate::syntax::ast::Ident {
                name: name.into(),
                span,
            },
            subscripts: Vec::new(),
        }],
        span,
    };
    let positional = args.into_iter().map(FunctionArg::Expr).collect();
    let args = FunctionArgs {
        positional,
        named: Vec::new(),
        comprehension: None,
    };
    node(
        ExprKind::Call {
            function: CallTarget::Ref(r),
            args: Box::new(args),
        },
        span,
    )
}

impl Tangent {
    /// The derivative as an expression: a zero of the shape of `primal` (`0.0 * primal`).
    pub(super) fn or_zero(self, primal: &Expr) -> Expr {
        match self {
            Tangent::Of(e) => e,
            Tangent::Zero => bin(BinaryOp::ElemMul, real("0.0", primal.span), primal.clone()),
        }
    }
}

fn plus(a: Tangent, b: Tangent, op: BinaryOp) -> Tangent {
    let minus = matches!(op, BinaryOp::Sub | BinaryOp::ElemSub);
    match (a, b) {
        (Tangent::Zero, Tangent::Zero) => Tangent::Zero,
        (a, Tangent::Zero) => a,
        (Tangent::Zero, Tangent::Of(b)) if minus => Tangent::Of(neg(b)),
        (Tangent::Zero, b) => b,
        (Tangent::Of(a), Tangent::Of(b)) => Tangent::Of(bin(op, a, b)),
    }
}

/// `factor op t` (`None` for a zero tangent).
fn scale(op: BinaryOp, factor: Expr, t: &Tangent) -> Option<Expr> {
    match t {
        Tangent::Zero => None,
        Tangent::Of(d) => Some(bin(op, factor, d.clone())),
    }
}

fn sum_of(terms: Vec<Option<Expr>>, op: BinaryOp) -> Tangent {
    let terms: Vec<Expr> = terms.into_iter().flatten().collect();
    terms
        .into_iter()
        .fold(Tangent::Zero, |acc, t| plus(acc, Tangent::Of(t), op))
}

fn paren(e: &Expr) -> Expr {
    e.clone()
}

/// The tangent of `e`; `None` when some part has no rule.
pub(super) fn tangent(e: &Expr, duals: &dyn Duals) -> Option<Tangent> {
    let span = e.span;
    match &e.kind {
        ExprKind::Integer(_) | ExprKind::Real(_) | ExprKind::Bool(_) | ExprKind::String(_) => {
            Some(Tangent::Zero)
        }
        ExprKind::Ref(r) => Some(reference(r, duals)),
        ExprKind::Unary { op, operand } => {
            let t = tangent(operand, duals)?;
            Some(match (op, t) {
                (UnaryOp::Not, _) | (_, Tangent::Zero) => Tangent::Zero,
                (UnaryOp::Minus | UnaryOp::ElemMinus, Tangent::Of(d)) => Tangent::Of(neg(d)),
                (_, t) => t,
            })
        }
        ExprKind::Binary { op, lhs, rhs } => binary(*op, lhs, rhs, duals),
        ExprKind::If {
            branches,
            otherwise,
        } => {
            let mut out = Vec::new();
            let mut any = false;
            for (c, v) in branches {
                let t = tangent(v, duals)?;
                any |= matches!(t, Tangent::Of(_));
                out.push((c.clone(), t.or_zero(v)));
            }
            let t = tangent(otherwise, duals)?;
            any |= matches!(t, Tangent::Of(_));
            let otherwise = Box::new(t.or_zero(otherwise));
            let kind = ExprKind::If {
                branches: out,
                otherwise,
            };
            Some(if any {
                Tangent::Of(node(kind, span))
            } else {
                Tangent::Zero
            })
        }
        ExprKind::Array(items) => {
            let ts = items
                .iter()
                .map(|i| tangent(i, duals))
                .collect::<Option<Vec<_>>>()?;
            if ts.iter().all(|t| matches!(t, Tangent::Zero)) {
                return Some(Tangent::Zero);
            }
            let items = ts
                .into_iter()
                .zip(items)
                .map(|(t, i)| t.or_zero(i))
                .collect();
            Some(Tangent::Of(node(ExprKind::Array(items), span)))
        }
        ExprKind::Index { base, subscripts } => Some(match tangent(base, duals)? {
            Tangent::Zero => Tangent::Zero,
            Tangent::Of(d) => Tangent::Of(node(
                ExprKind::Index {
                    base: Box::new(d),
                    subscripts: subscripts.clone(),
                },
                span,
            )),
        }),
        ExprKind::Call { function, args } => match function {
            CallTarget::Ref(r) if r.parts.len() == 1 && args.named.is_empty() => {
                let positional = positional(args)?;
                super::smooth_order_calls::builtin(&r.parts[0].ident.name, &positional, duals, span)
            }
            _ => None,
        },
        ExprKind::Range { .. } | ExprKind::End => Some(Tangent::Zero),
        ExprKind::Tuple(_) | ExprKind::ArrayComprehension { .. } | ExprKind::Matrix(_) => None,
    }
}

fn positional(args: &FunctionArgs) -> Option<Vec<Expr>> {
    if args.comprehension.is_some() {
        return None;
    }
    (args.positional.iter())
        .map(|a| match a {
            FunctionArg::Expr(e) => Some(e.clone()),
            FunctionArg::Partial { .. } => None,
        })
        .collect()
}

/// A name: its dual (same subscripts) for a Real variable, else zero (an Integer, a
/// constant of an enclosing package).
fn reference(r: &ComponentRef, duals: &dyn Duals) -> Tangent {
    let Some(first) = r.parts.first() else {
        return Tangent::Zero;
    };
    match duals.dual(&first.ident.name).filter(|_| !r.global) {
        Some(dual) => {
            let mut d = r.clone();
            d.parts[0].ident.name = dual.into();
            Tangent::Of(node(ExprKind::Ref(d), r.span))
        }
        None => Tangent::Zero,
    }
}

fn binary(op: BinaryOp, a: &Expr, b: &Expr, duals: &dyn Duals) -> Option<Tangent> {
    use BinaryOp::*;
    if matches!(op, Lt | Le | Gt | Ge | Eq | Ne | And | Or) {
        return Some(Tangent::Zero);
    }
    let (da, db) = (tangent(a, duals)?, tangent(b, duals)?);
    let elementwise = matches!(op, ElemAdd | ElemSub | ElemMul | ElemDiv | ElemPow);
    let mul = if elementwise { ElemMul } else { Mul };
    let div = if elementwise { ElemDiv } else { Div };
    Some(match op {
        Add | Sub | ElemAdd | ElemSub => plus(da, db, op),
        Mul | ElemMul => sum_of(
            vec![
                scale(mul, paren(b), &da).map(swap),
                scale(mul, paren(a), &db),
            ],
            if elementwise { ElemAdd } else { Add },
        ),
        Div | ElemDiv => {
            // d(a/b) = da/b - (a/b) * db/b
            let first = match &da {
                Tangent::Zero => None,
                Tangent::Of(d) => Some(bin(div, d.clone(), paren(b))),
            };
            let quotient = bin(div, paren(a), paren(b));
            let second = match &db {
                Tangent::Zero => None,
                Tangent::Of(d) => Some(bin(mul, quotient, bin(div, d.clone(), paren(b)))),
            };
            match (first, second) {
                (f, None) => f.map_or(Tangent::Zero, Tangent::Of),
                (None, Some(s)) => Tangent::Of(neg(s)),
                (Some(f), Some(s)) => {
                    Tangent::Of(bin(if elementwise { ElemSub } else { Sub }, f, s))
                }
            }
        }
        Pow | ElemPow => power(a, b, da, db, elementwise),
        _ => return None,
    })
}

/// `b * da` written as `da * b`'s mirror: keeps the factor order of the product rule.
fn swap(e: Expr) -> Expr {
    match e.kind {
        ExprKind::Binary { op, lhs, rhs } => bin(op, *rhs, *lhs),
        other => node(other, e.span),
    }
}

/// `d(a^b)`: `b * a^(b - 1) * da` for an exponent without tangent, else
/// `a^b * (db * log(a) + b * da / a)`.
fn power(a: &Expr, b: &Expr, da: Tangent, db: Tangent, elementwise: bool) -> Tangent {
    use BinaryOp::*;
    let (mul, div, pow, add, sub) = if elementwise {
        (ElemMul, ElemDiv, ElemPow, ElemAdd, ElemSub)
    } else {
        (Mul, Div, Pow, Add, Sub)
    };
    let span = a.span;
    match (da, db) {
        (Tangent::Zero, Tangent::Zero) => Tangent::Zero,
        (Tangent::Of(d), Tangent::Zero) => {
            let lowered = bin(sub, paren(b), real("1.0", span));
            let factor = bin(mul, paren(b), bin(pow, paren(a), lowered));
            Tangent::Of(bin(mul, factor, d))
        }
        (da, Tangent::Of(db)) => {
            let log_a = call("log", vec![paren(a)], span);
            let mut inner = bin(mul, db, log_a);
            if let Tangent::Of(d) = da {
                inner = bin(add, inner, bin(div, bin(mul, paren(b), d), paren(a)));
            }
            let whole = bin(pow, paren(a), paren(b));
            Tangent::Of(bin(mul, whole, inner))
        }
    }
}

pub(super) fn times(a: Expr, t: Expr) -> Expr {
    bin(BinaryOp::ElemMul, a, t)
}

pub(super) fn over(t: Expr, a: Expr) -> Expr {
    bin(BinaryOp::ElemDiv, t, a)
}

pub(super) fn minus(a: Expr, b: Expr) -> Expr {
    bin(BinaryOp::Sub, a, b)
}

pub(super) fn add(a: Expr, b: Expr) -> Expr {
    bin(BinaryOp::Add, a, b)
}

pub(super) fn negate(a: Expr) -> Expr {
    neg(a)
}

pub(super) fn number(x: &str, span: Span) -> Expr {
    real(x, span)
}

pub(super) fn square(a: Expr) -> Expr {
    let span = a.span;
    bin(
        BinaryOp::ElemPow,
        a,
        node(ExprKind::Integer("2".into()), span),
    )
}

pub(super) fn relation(op: BinaryOp, a: Expr, b: Expr) -> Expr {
    bin(op, a, b)
}
