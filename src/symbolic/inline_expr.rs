//! The expressions of an inlined function body (see `inline`): reads their syntax trees and
//! the body's variables, writes graph nodes. Literals, the body's own variables, unary and
//! binary operators, if-expressions, built-in functions with a graph node, and calls of
//! other functions of the model. Every relation is `noEvent` (spec 8.5: a function's
//! relations never generate events). Anything else cannot be lowered.

use super::expr_graph::ExprGraph;
use super::inline::{Inliner, Lowering, NotLowerable, Scope};
use super::node::{Crossing, ExprId, Fn1, Fn2, Relation};
use crate::flat::BuiltinCall;
use crate::syntax::ast::{
    BinaryOp, CallTarget, ComponentRef, Expr, ExprKind, FunctionArg, FunctionArgs, UnaryOp,
};

impl Inliner<'_, '_> {
    /// `e`, read inside function `f` with the variables of `scope`.
    pub(super) fn expr(&mut self, f: usize, e: &Expr, scope: &Scope) -> Lowering<ExprId> {
        match &e.kind {
            ExprKind::Integer(text) => {
                let i: i64 = text.parse().map_err(|_| NotLowerable)?;
                Ok(self.graph.constant(i as f64))
            }
            ExprKind::Real(text) => {
                let x: f64 = text.parse().map_err(|_| NotLowerable)?;
                Ok(self.graph.constant(x))
            }
            ExprKind::Bool(b) => Ok(self.graph.boolean(*b)),
            ExprKind::Ref(r) => variable(r, scope),
            ExprKind::Unary { op, operand } => {
                let a = self.expr(f, operand, scope)?;
                Ok(match op {
                    UnaryOp::Minus | UnaryOp::ElemMinus => self.graph.neg(a),
                    UnaryOp::Plus | UnaryOp::ElemPlus => a,
                    UnaryOp::Not => self.graph.not(a),
                })
            }
            ExprKind::Binary { op, lhs, rhs } => {
                let a = self.expr(f, lhs, scope)?;
                let b = self.expr(f, rhs, scope)?;
                Ok(binary(self.graph, *op, a, b))
            }
            ExprKind::If {
                branches,
                otherwise,
            } => {
                let mut result = self.expr(f, otherwise, scope)?;
                for (c, v) in branches.iter().rev() {
                    let (c, v) = (self.expr(f, c, scope)?, self.expr(f, v, scope)?);
                    result = self.graph.if_(c, v, result);
                }
                Ok(result)
            }
            ExprKind::Call {
                function: CallTarget::Ref(name),
                args,
            } => self.call_expr(f, name, args, scope),
            _ => Err(NotLowerable),
        }
    }

    /// A call inside the body: a built-in (as the evaluator does, a one-part name that is
    /// a built-in is the built-in), else a function of the model, inlined in turn.
    fn call_expr(
        &mut self,
        f: usize,
        name: &ComponentRef,
        args: &FunctionArgs,
        scope: &Scope,
    ) -> Lowering<ExprId> {
        if !args.named.is_empty() || args.comprehension.is_some() {
            return Err(NotLowerable);
        }
        let mut lowered = Vec::with_capacity(args.positional.len());
        for a in &args.positional {
            let FunctionArg::Expr(a) = a else {
                return Err(NotLowerable);
            };
            lowered.push(self.expr(f, a, scope)?);
        }
        if name.parts.iter().any(|p| !p.subscripts.is_empty()) {
            return Err(NotLowerable);
        }
        let dotted: Vec<&str> = name.parts.iter().map(|p| p.ident.name.as_str()).collect();
        let dotted = dotted.join(".");
        let callee = crate::flat::resolve_function(self.defs, f, &dotted, name.global);
        let top_level_function = name.global && callee.is_some();
        if let (1, Some(b), false) = (
            name.parts.len(),
            BuiltinCall::from_name(&dotted),
            top_level_function,
        ) {
            return builtin(self.graph, b, &lowered);
        }
        // A callee that cannot be lowered makes this function a call too: inside an
        // inlined body it would run on both sides of every `if` (the tape evaluates both
        // branches), and fail where the evaluator never runs it.
        let callee = callee.ok_or(NotLowerable)?;
        self.call(callee, &lowered)
    }
}

/// A variable of the body that has a value here.
fn variable(r: &ComponentRef, scope: &Scope) -> Lowering<ExprId> {
    let [part] = r.parts.as_slice() else {
        return Err(NotLowerable);
    };
    if r.global || !part.subscripts.is_empty() {
        return Err(NotLowerable);
    }
    scope.get(&part.ident.name).flatten().ok_or(NotLowerable)
}

fn binary(g: &mut ExprGraph, op: BinaryOp, a: ExprId, b: ExprId) -> ExprId {
    let c = Crossing::NoEvent;
    match op {
        BinaryOp::Add | BinaryOp::ElemAdd => g.add(a, b),
        BinaryOp::Sub | BinaryOp::ElemSub => g.sub(a, b),
        BinaryOp::Mul | BinaryOp::ElemMul => g.mul(a, b),
        BinaryOp::Div | BinaryOp::ElemDiv => g.div(a, b),
        BinaryOp::Pow | BinaryOp::ElemPow => g.pow(a, b),
        BinaryOp::Lt => g.compare(Relation::Lt, c, a, b),
        BinaryOp::Le => g.compare(Relation::Le, c, a, b),
        BinaryOp::Gt => g.compare(Relation::Gt, c, a, b),
        BinaryOp::Ge => g.compare(Relation::Ge, c, a, b),
        BinaryOp::Eq => g.compare(Relation::Eq, c, a, b),
        BinaryOp::Ne => g.compare(Relation::Ne, c, a, b),
        BinaryOp::And => g.and(a, b),
        BinaryOp::Or => g.or(a, b),
    }
}

/// A built-in of the body with a graph node: the functions of one and two scalars, and
/// `noEvent`/`smooth` (which change nothing here).
fn builtin(g: &mut ExprGraph, b: BuiltinCall, args: &[ExprId]) -> Lowering<ExprId> {
    use BuiltinCall as B;
    Ok(match (b, args) {
        (B::NoEvent, [a]) | (B::Smooth, [_, a]) => *a,
        (_, [a]) => g.fn1(Fn1::of_builtin(b).ok_or(NotLowerable)?, *a),
        (_, [a, c]) => g.fn2(Fn2::of_builtin(b).ok_or(NotLowerable)?, *a, *c),
        _ => return Err(NotLowerable),
    })
}
