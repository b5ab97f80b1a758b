//! The fast path's expressions, component references, subscripts and call arguments, read
//! as `grammar/modelica.pest` reads them; operator expressions are put together by the
//! builder's own `assemble` (`build::operators`), which also makes the checks.

use super::Fast;
use super::lexer::{K, Kw};
use crate::syntax::ast::*;
use crate::syntax::build::Builder;
use crate::syntax::build::operators::{Group, Op, unary};

impl Fast<'_> {
    /// `expression = if_expression | simple_expression`.
    pub(super) fn expression(&mut self) -> Option<Expr> {
        self.nested(|p| {
            if p.at_kw(Kw::If) {
                p.if_expression()
            } else {
                p.simple_expression()
            }
        })
    }

    fn if_expression(&mut self) -> Option<Expr> {
        let start = self.here();
        self.expect_kw(Kw::If)?;
        let mut branches = vec![self.condition_value()?];
        while self.at_kw(Kw::Elseif) {
            self.eat_kw(Kw::Elseif);
            branches.push(self.condition_value()?);
        }
        self.expect_kw(Kw::Else)?;
        let otherwise = Box::new(self.expression()?);
        let kind = ExprKind::If {
            branches,
            otherwise,
        };
        Some(Expr::new(kind, self.span(start)))
    }

    /// `expression then expression` of one `if`/`elseif` branch.
    fn condition_value(&mut self) -> Option<(Expr, Expr)> {
        let condition = self.expression()?;
        self.expect_kw(Kw::Then)?;
        Some((condition, self.expression()?))
    }

    /// `simple_expression = operator_expression (":" operator_expression (":" ...)?)?`.
    pub(super) fn simple_expression(&mut self) -> Option<Expr> {
        let start = self.here();
        let first = self.operator_expression()?;
        self.sk();
        if !self.eat(K::Colon) {
            return Some(first);
        }
        let second = self.operator_expression()?;
        self.sk();
        let (step, stop) = if self.eat(K::Colon) {
            (Some(Box::new(second)), self.operator_expression()?)
        } else {
            (None, second)
        };
        let kind = ExprKind::Range {
            start: Box::new(first),
            step,
            stop: Box::new(stop),
        };
        Some(Expr::new(kind, self.span(start)))
    }

    /// Operands with their prefixes and the operators between them, put together by the
    /// builder's `assemble`; `a` alone and `a op b` (the commonest forms) without its queue.
    fn operator_expression(&mut self) -> Option<Expr> {
        let prefixes = self.prefixes();
        let operand = self.primary()?;
        self.sk();
        let Some(op) = self.binary_operator() else {
            if prefixes.is_empty() {
                return Some(operand);
            }
            return self.assemble(vec![group(prefixes, operand)]);
        };
        let mut first = group(prefixes, operand);
        first.infix = Some(self.infix(op));
        let second = group(self.prefixes(), self.primary()?);
        if self.binary_operator().is_none()
            && first.prefixes.is_empty()
            && second.prefixes.is_empty()
        {
            return Some(binary(op, first.operand, second.operand));
        }
        let mut groups = Vec::with_capacity(4);
        groups.extend([first, second]);
        while let Some(op) = self.binary_operator() {
            let infix = self.infix(op);
            groups.last_mut()?.infix = Some(infix);
            let prefixes = self.prefixes();
            groups.push(group(prefixes, self.primary()?));
        }
        self.assemble(groups)
    }

    /// Consumes the binary operator `op` (the next token).
    fn infix(&mut self, op: BinaryOp) -> Op<BinaryOp> {
        self.sk();
        let t = self.bump();
        Op {
            op,
            span: self.tok_span(t),
        }
    }

    /// The builder's operator assembly; `None` when it reports an error (pest then parses).
    fn assemble(&self, groups: Vec<Group>) -> Option<Expr> {
        let mut builder = Builder::new(self.file);
        let expr = builder.assemble(groups);
        builder.errors.is_empty().then_some(expr)
    }

    fn prefixes(&mut self) -> Vec<Op<UnaryOp>> {
        let mut out = Vec::new();
        loop {
            let symbol = match self.peek() {
                K::Kw(Kw::Not) => "not",
                K::Op => match self.op_text() {
                    Some(s @ ("+" | "-" | ".+" | ".-")) => s,
                    _ => return out,
                },
                _ => return out,
            };
            self.sk();
            let t = self.bump();
            out.push(Op {
                op: unary(symbol),
                span: self.tok_span(t),
            });
        }
    }

    fn binary_operator(&self) -> Option<BinaryOp> {
        match self.peek() {
            K::Kw(Kw::And) => Some(BinaryOp::And),
            K::Kw(Kw::Or) => Some(BinaryOp::Or),
            K::Op => BinaryOp::from_symbol(self.op_text()?),
            _ => None,
        }
    }

    /// `primary`: the span is that of the alternative that matched.
    fn primary(&mut self) -> Option<Expr> {
        let start = self.here();
        let kind = match self.peek() {
            K::Int => ExprKind::Integer(self.token_text()),
            K::Real => ExprKind::Real(self.token_text()),
            K::Str => ExprKind::String(self.string()?),
            K::Kw(Kw::False) => self.keyword_value(ExprKind::Bool(false)),
            K::Kw(Kw::True) => self.keyword_value(ExprKind::Bool(true)),
            K::Kw(Kw::End) => self.keyword_value(ExprKind::End),
            K::Kw(Kw::Der) => self.builtin_call(CallTarget::Der)?,
            K::Kw(Kw::Initial) => self.builtin_call(CallTarget::Initial)?,
            K::Kw(Kw::Pure) => self.builtin_call(CallTarget::Pure)?,
            K::Ident | K::Dot => self.reference_or_call()?,
            K::LParen => return self.parenthesized(),
            K::LBrack => self.matrix()?,
            K::LBrace => self.array_constructor()?,
            _ => return None,
        };
        Some(Expr::new(kind, self.span(start)))
    }

    fn token_text(&mut self) -> String {
        self.sk();
        let t = self.bump();
        self.text(t).to_string()
    }

    fn keyword_value(&mut self, kind: ExprKind) -> ExprKind {
        self.sk();
        self.bump();
        kind
    }

    fn builtin_call(&mut self, function: CallTarget) -> Option<ExprKind> {
        self.sk();
        self.bump();
        let args = Box::new(self.function_call_args()?);
        Some(ExprKind::Call { function, args })
    }

    fn reference_or_call(&mut self) -> Option<ExprKind> {
        let reference = self.component_reference()?;
        self.sk();
        if !self.at(K::LParen) {
            return Some(ExprKind::Ref(reference));
        }
        Some(ExprKind::Call {
            function: CallTarget::Ref(reference),
            args: Box::new(self.function_call_args()?),
        })
    }

    /// `(e)` is `e`; `(a, b)` and `()` are tuples; `(e)[i]` indexes `e`.
    fn parenthesized(&mut self) -> Option<Expr> {
        let start = self.here();
        self.expect(K::LParen)?;
        let mut slots = self.output_slots()?;
        self.expect(K::RParen)?;
        self.sk();
        let subscripts = if self.at(K::LBrack) {
            Some(self.subscripts()?)
        } else {
            None
        };
        let span = self.span(start);
        let base = match slots.len() {
            1 => match slots.pop()? {
                Some(e) => e,
                None => Expr::new(ExprKind::Tuple(Vec::new()), span),
            },
            _ => Expr::new(ExprKind::Tuple(slots), span),
        };
        Some(match subscripts {
            Some(subscripts) => {
                let base = Box::new(base);
                Expr::new(ExprKind::Index { base, subscripts }, span)
            }
            None => base,
        })
    }

    /// `output_expression_list`: slots separated by commas, each possibly empty.
    pub(super) fn output_slots(&mut self) -> Option<Vec<Option<Expr>>> {
        let mut slots = vec![self.output_slot()?];
        while self.eat(K::Comma) {
            slots.push(self.output_slot()?);
        }
        Some(slots)
    }

    fn output_slot(&mut self) -> Option<Option<Expr>> {
        if self.at(K::Comma) || self.at(K::RParen) {
            return Some(None);
        }
        Some(Some(self.expression()?))
    }

    fn matrix(&mut self) -> Option<ExprKind> {
        self.expect(K::LBrack)?;
        let mut rows = vec![self.expression_list()?];
        while self.eat(K::Semi) {
            rows.push(self.expression_list()?);
        }
        self.expect(K::RBrack)?;
        Some(ExprKind::Matrix(rows))
    }

    fn array_constructor(&mut self) -> Option<ExprKind> {
        self.expect(K::LBrace)?;
        if self.eat(K::RBrace) {
            return Some(ExprKind::Array(Vec::new()));
        }
        let first = self.expression()?;
        let kind = if self.at_kw(Kw::For) {
            let indices = self.comprehension()?;
            ExprKind::ArrayComprehension {
                body: Box::new(first),
                indices,
            }
        } else {
            let mut elements = vec![first];
            while self.eat(K::Comma) {
                elements.push(self.expression()?);
            }
            ExprKind::Array(elements)
        };
        self.expect(K::RBrace)?;
        Some(kind)
    }

    /// `comprehension = for for_indices`.
    fn comprehension(&mut self) -> Option<Vec<ForIndex>> {
        self.expect_kw(Kw::For)?;
        self.for_indices()
    }

    pub(super) fn expression_list(&mut self) -> Option<Vec<Expr>> {
        let mut list = vec![self.expression()?];
        while self.eat(K::Comma) {
            list.push(self.expression()?);
        }
        Some(list)
    }

    /// `for_indices = for_index ("," for_index)*`, `for_index = IDENT (in expression)?`.
    pub(super) fn for_indices(&mut self) -> Option<Vec<ForIndex>> {
        let mut indices = Vec::new();
        loop {
            let name = self.ident()?;
            self.sk();
            let range = if self.eat_kw(Kw::In) {
                Some(self.expression()?)
            } else {
                None
            };
            indices.push(ForIndex { name, range });
            if !self.at(K::Comma) || self.peek2() != K::Ident {
                return Some(indices);
            }
            self.eat(K::Comma);
        }
    }

    /// `component_reference = "."? reference_part ("." reference_part)*`.
    pub(super) fn component_reference(&mut self) -> Option<ComponentRef> {
        let start = self.here();
        let global = self.eat(K::Dot);
        let mut parts = vec![self.reference_part()?];
        self.sk();
        while self.at(K::Dot) && self.peek2() == K::Ident {
            self.eat(K::Dot);
            parts.push(self.reference_part()?);
        }
        Some(ComponentRef {
            global,
            parts,
            span: self.span(start),
        })
    }

    fn reference_part(&mut self) -> Option<RefPart> {
        let ident = self.ident()?;
        self.sk();
        let subscripts = if self.at(K::LBrack) {
            self.subscripts()?
        } else {
            Vec::new()
        };
        Some(RefPart { ident, subscripts })
    }

    /// `array_subscripts = "[" subscript ("," subscript)* "]"`.
    pub(super) fn subscripts(&mut self) -> Option<Vec<Subscript>> {
        self.expect(K::LBrack)?;
        let mut list = Vec::new();
        loop {
            if self.at(K::Colon) {
                self.sk();
                let t = self.bump();
                list.push(Subscript::All(self.tok_span(t)));
            } else {
                list.push(Subscript::Expr(self.expression()?));
            }
            if !self.eat(K::Comma) {
                break;
            }
        }
        self.expect(K::RBrack)?;
        Some(list)
    }

    /// `function_call_args = "(" function_arguments? ")"`, with the builder's checks: named
    /// arguments last, a reduction after exactly one positional expression.
    pub(super) fn function_call_args(&mut self) -> Option<FunctionArgs> {
        self.expect(K::LParen)?;
        let mut args = FunctionArgs::default();
        if self.eat(K::RParen) {
            return Some(args);
        }
        loop {
            if self.at(K::Ident) && self.peek2() == K::Eq {
                args.named.push(self.named_argument()?);
            } else if !args.named.is_empty() {
                return None;
            } else {
                args.positional.push(self.function_argument()?);
            }
            if self.at_kw(Kw::For) {
                if !matches!(args.positional.as_slice(), [FunctionArg::Expr(_)])
                    || !args.named.is_empty()
                {
                    return None;
                }
                args.comprehension = Some(self.comprehension()?);
                break;
            }
            if !self.eat(K::Comma) {
                break;
            }
        }
        self.expect(K::RParen)?;
        Some(args)
    }

    fn named_argument(&mut self) -> Option<NamedArg> {
        let name = self.ident()?;
        self.expect(K::Eq)?;
        if self.at(K::Eq) {
            return None;
        }
        Some(NamedArg {
            name,
            value: self.function_argument()?,
        })
    }

    fn function_argument(&mut self) -> Option<FunctionArg> {
        if !self.at_kw(Kw::Function) {
            return Some(FunctionArg::Expr(self.expression()?));
        }
        let start = self.here();
        self.expect_kw(Kw::Function)?;
        let function = self.type_specifier()?;
        self.expect(K::LParen)?;
        let mut args = Vec::new();
        if !self.at(K::RParen) {
            args.push(self.named_argument()?);
            while self.eat(K::Comma) {
                args.push(self.named_argument()?);
            }
        }
        self.expect(K::RParen)?;
        Some(FunctionArg::Partial {
            function,
            args,
            span: self.span(start),
        })
    }
}

fn group(prefixes: Vec<Op<UnaryOp>>, operand: Expr) -> Group {
    Group {
        prefixes,
        operand,
        infix: None,
    }
}

/// `a op b` without prefixes: what `assemble` builds for it (one operator cannot chain),
/// without its token queue.
fn binary(op: BinaryOp, lhs: Expr, rhs: Expr) -> Expr {
    let span = lhs.span.to(rhs.span);
    let kind = ExprKind::Binary {
        op,
        lhs: Box::new(lhs),
        rhs: Box::new(rhs),
    };
    Expr::new(kind, span)
}
