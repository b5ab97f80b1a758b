//! `Connections.isRoot(a)` and `Connections.rooted(a)` as Boolean constants of the flat
//! model, if-equation conditions made of them, and `Connections.branch/root/
//! potentialRoot` as equations (no equation; their arguments checked).
//!
//! Reads the solved [`Graph`](super::Graph); records errors.

use crate::eval::Value;
use crate::syntax::ast::{self, ComponentRef, FunctionArg, Span};

use super::super::Instantiator;
use super::super::error::InstErrorKind;
use super::super::expr::Locals;
use super::super::modifier::Scope;
use super::super::tree::InstanceId;
use super::operator;

impl<'a> Instantiator<'a> {
    /// `Connections.isRoot(a)` or `Connections.rooted(a)`, for the instance `a` names.
    fn graph_query(&mut self, op: &str, node: InstanceId, span: Span) -> Option<bool> {
        let graph = self.connection_graph();
        if op == "isRoot" {
            return Some(graph.roots.contains(&node));
        }
        let here = graph.distance.get(&node).copied();
        let other = graph.branches.get(&node).and_then(|b| b.first().copied());
        match (here, other.and_then(|o| graph.distance.get(&o).copied())) {
            (Some(d), Some(e)) => Some(d < e),
            _ => {
                let what = format!(
                    "`Connections.rooted({})`: it is not a node of a `Connections.branch`",
                    self.instance(node).path
                );
                self.overconstrained_error(what, span);
                None
            }
        }
    }

    /// `Connections.isRoot(a)` or `Connections.rooted(a)` in an expression: a Boolean
    /// constant of the flat model.
    pub(crate) fn connections_query(
        &mut self,
        op: &str,
        args: &'a ast::FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<super::super::expr::Shaped> {
        use crate::flat::{FlatExpr, Literal};
        let node = match (op, args.positional.as_slice()) {
            (
                "isRoot" | "rooted",
                [
                    FunctionArg::Expr(ast::Expr {
                        kind: ast::ExprKind::Ref(r),
                        ..
                    }),
                ],
            ) => self.node_at(r, scope, locals)?,
            ("isRoot" | "rooted", _) => {
                self.error(wrong_argument(op, "one component"), span);
                return None;
            }
            _ => {
                let name = format!("Connections.{op}");
                let kind = InstErrorKind::UnknownName {
                    name,
                    suggestions: super::super::error::suggestions(op, ["isRoot", "rooted"]),
                };
                self.error(kind, span);
                return None;
            }
        };
        let value = self.graph_query(op, node, span)?;
        Some(super::super::expr::Shaped::scalar(FlatExpr::Literal(
            Literal::Boolean(value),
        )))
    }

    /// `Connections.branch/root/potentialRoot(...)` as an equation: no equation; the
    /// arguments must name components, and the graph is built (its errors reported).
    pub(crate) fn connections_equation(
        &mut self,
        function: &ComponentRef,
        args: &'a ast::FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) {
        let wanted = if operator(function) == Some("branch") {
            2
        } else {
            1
        };
        let refs: Vec<&'a ComponentRef> = args
            .positional
            .iter()
            .filter_map(|a| match a {
                FunctionArg::Expr(ast::Expr {
                    kind: ast::ExprKind::Ref(r),
                    ..
                }) => Some(r),
                _ => None,
            })
            .take(wanted)
            .collect();
        if refs.len() < wanted {
            let op = operator(function).unwrap_or_default();
            let expected = if wanted == 2 {
                "two components"
            } else {
                "a component"
            };
            self.error(wrong_argument(op, expected), span);
            return;
        }
        for r in refs {
            self.node_at(r, scope, locals);
        }
        self.connection_graph();
    }

    /// The value of an if-equation's condition made of `Connections.isRoot/rooted` (and
    /// `not`), known once the graph is solved.
    pub(crate) fn graph_condition(
        &mut self,
        c: &'a ast::Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Value> {
        let (negated, call) = match &c.kind {
            ast::ExprKind::Unary {
                op: ast::UnaryOp::Not,
                operand,
            } => (true, &**operand),
            _ => (false, c),
        };
        let ast::ExprKind::Call {
            function: ast::CallTarget::Ref(r),
            ..
        } = &call.kind
        else {
            return None;
        };
        operator(r)?;
        let value = self.translate_scalar(call, scope, locals)?;
        match value {
            crate::flat::FlatExpr::Literal(crate::flat::Literal::Boolean(b)) => {
                Some(Value::Boolean(b != negated))
            }
            _ => None,
        }
    }
}

fn wrong_argument(op: &str, expected: &str) -> InstErrorKind {
    InstErrorKind::WrongArgument {
        function: format!("Connections.{op}"),
        expected: expected.to_string(),
        found: "other arguments".into(),
    }
}
