//! Expressions, component references, names and call arguments, each on one line.
//!
//! Parentheses come from precedence: an operand is wrapped when it binds more loosely than
//! its place in the grammar allows ([`Printer::expr_at`]). The places are those of the
//! specification's productions: `or`, `and`, `+`, `*` are left-associative lists (an operand
//! on the right of the same level needs parentheses); relations and `^` take one operator
//! (both operands one level tighter); `not` takes a relation; a unary sign takes a term and
//! only starts a sum (its precedence, additive, makes the rules above do the rest); range
//! bounds are logical expressions; `if` is only a whole expression.

use super::Printer;
use crate::syntax::ast::*;

/// The next tighter level: what a non-associative or right-hand operand must reach.
fn tighter(p: Precedence) -> Precedence {
    use Precedence::*;
    match p {
        If => Range,
        Range => Or,
        Or => And,
        And => Not,
        Not => Relation,
        Relation => Additive,
        Additive => Multiplicative,
        Multiplicative => Power,
        Power | Primary => Primary,
    }
}

impl Printer {
    pub(super) fn ident(&mut self, i: &Ident) {
        self.w(&i.name);
    }

    pub(super) fn name(&mut self, n: &Name) {
        if n.global {
            self.w(".");
        }
        self.list(&n.parts, ".", Self::ident);
    }

    pub(super) fn string(&mut self, s: &StringLit) {
        self.w("\"");
        self.w(&s.raw);
        self.w("\"");
    }

    pub(super) fn cref(&mut self, r: &ComponentRef) {
        if r.global {
            self.w(".");
        }
        self.list(&r.parts, ".", |p, part| {
            p.ident(&part.ident);
            p.subscripts(&part.subscripts);
        });
    }

    /// `[1, :, end]`, or nothing when there are none.
    pub(super) fn subscripts(&mut self, subscripts: &[Subscript]) {
        if subscripts.is_empty() {
            return;
        }
        self.w("[");
        self.list(subscripts, ", ", |p, s| match s {
            Subscript::All(_) => p.w(":"),
            Subscript::Expr(e) => p.expr(e),
        });
        self.w("]");
    }

    /// A whole expression, as after `=` or inside brackets.
    pub(super) fn expr(&mut self, e: &Expr) {
        self.expr_at(e, Precedence::If);
    }

    /// An expression in a place that needs at least `min`: parenthesized when looser.
    pub(super) fn expr_at(&mut self, e: &Expr, min: Precedence) {
        if e.precedence() < min {
            self.w("(");
            self.expr_kind(&e.kind);
            self.w(")");
        } else {
            self.expr_kind(&e.kind);
        }
    }

    fn expr_kind(&mut self, kind: &ExprKind) {
        match kind {
            ExprKind::Integer(text) | ExprKind::Real(text) => self.w(text),
            ExprKind::String(s) => self.string(s),
            ExprKind::Bool(b) => self.w(if *b { "true" } else { "false" }),
            ExprKind::Ref(r) => self.cref(r),
            ExprKind::Call { function, args } => self.call(function, args),
            ExprKind::Unary { op, operand } => self.unary(*op, operand),
            ExprKind::Binary { op, lhs, rhs } => self.binary(*op, lhs, rhs),
            ExprKind::Range { start, step, stop } => self.range(start, step.as_deref(), stop),
            ExprKind::If {
                branches,
                otherwise,
            } => self.if_expr(branches, otherwise),
            ExprKind::Tuple(slots) => self.slots(slots),
            ExprKind::Index { base, subscripts } => {
                self.w("(");
                self.expr(base);
                self.w(")");
                self.subscripts(subscripts);
            }
            ExprKind::Array(_) | ExprKind::ArrayComprehension { .. } | ExprKind::Matrix(_) => {
                self.array(kind)
            }
            ExprKind::End => self.w("end"),
        }
    }

    fn call(&mut self, function: &CallTarget, args: &FunctionArgs) {
        match function {
            CallTarget::Ref(r) => self.cref(r),
            CallTarget::Der => self.w("der"),
            CallTarget::Initial => self.w("initial"),
            CallTarget::Pure => self.w("pure"),
        }
        self.function_args(args);
    }

    /// `{a, b}`, `{e for i in r}` or `[a, b; c, d]`.
    fn array(&mut self, kind: &ExprKind) {
        match kind {
            ExprKind::Array(items) => {
                self.w("{");
                self.list(items, ", ", Self::expr);
                self.w("}");
            }
            ExprKind::ArrayComprehension { body, indices } => {
                self.w("{");
                self.expr(body);
                self.w(" for ");
                self.for_indices(indices);
                self.w("}");
            }
            ExprKind::Matrix(rows) => {
                self.w("[");
                self.list(rows, "; ", |p, row| p.list(row, ", ", Self::expr));
                self.w("]");
            }
            _ => self.expr_kind(kind),
        }
    }

    /// `not` takes a relation; a sign takes a term (so `-(a + b)` but `-a * b`, `-x ^ 2`).
    fn unary(&mut self, op: UnaryOp, operand: &Expr) {
        if op == UnaryOp::Not {
            self.w("not ");
            self.expr_at(operand, Precedence::Relation);
        } else {
            self.w(op.symbol());
            self.expr_at(operand, Precedence::Multiplicative);
        }
    }

    fn binary(&mut self, op: BinaryOp, lhs: &Expr, rhs: &Expr) {
        let level = op.precedence();
        let right = tighter(level);
        let left = match level {
            Precedence::Relation | Precedence::Power => right,
            _ => level,
        };
        self.expr_at(lhs, left);
        self.w(" ");
        self.w(op.symbol());
        self.w(" ");
        self.expr_at(rhs, right);
    }

    /// `start:stop` or `start:step:stop`, each bound a logical expression.
    fn range(&mut self, start: &Expr, step: Option<&Expr>, stop: &Expr) {
        self.expr_at(start, Precedence::Or);
        self.w(":");
        if let Some(step) = step {
            self.expr_at(step, Precedence::Or);
            self.w(":");
        }
        self.expr_at(stop, Precedence::Or);
    }

    fn if_expr(&mut self, branches: &[(Expr, Expr)], otherwise: &Expr) {
        for (i, (condition, value)) in branches.iter().enumerate() {
            self.w(if i == 0 { "if " } else { " elseif " });
            self.expr(condition);
            self.w(" then ");
            self.expr(value);
        }
        self.w(" else ");
        self.expr(otherwise);
    }

    /// `(a, , b)`: an output expression list, empty slots left blank.
    pub(super) fn slots(&mut self, slots: &[Option<Expr>]) {
        self.w("(");
        self.list(slots, ", ", |p, slot| {
            if let Some(e) = slot {
                p.expr(e);
            }
        });
        self.w(")");
    }

    /// `(a, b, c = 1)` or `(x[i] for i in 1:n)`.
    pub(super) fn function_args(&mut self, args: &FunctionArgs) {
        self.w("(");
        self.list(&args.positional, ", ", Self::function_arg);
        if let Some(indices) = &args.comprehension {
            self.w(" for ");
            self.for_indices(indices);
        }
        if !args.positional.is_empty() && !args.named.is_empty() {
            self.w(", ");
        }
        self.list(&args.named, ", ", Self::named_arg);
        self.w(")");
    }

    fn function_arg(&mut self, arg: &FunctionArg) {
        match arg {
            FunctionArg::Expr(e) => self.expr(e),
            FunctionArg::Partial { function, args, .. } => {
                self.w("function ");
                self.name(function);
                self.w("(");
                self.list(args, ", ", Self::named_arg);
                self.w(")");
            }
        }
    }

    fn named_arg(&mut self, arg: &NamedArg) {
        self.ident(&arg.name);
        self.w(" = ");
        self.function_arg(&arg.value);
    }

    /// `i in 1:n, j`
    pub(super) fn for_indices(&mut self, indices: &[ForIndex]) {
        self.list(indices, ", ", |p, index| {
            p.ident(&index.name);
            if let Some(range) = &index.range {
                p.w(" in ");
                p.expr(range);
            }
        });
    }
}
