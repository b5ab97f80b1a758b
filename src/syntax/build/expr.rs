//! Expressions, component references, subscripts and call arguments. Operator expressions
//! (read flat by the grammar) are put together in `build::operators`.

use super::{Builder, Cursor, P, with_stack};
use crate::syntax::ast::*;
use crate::syntax::error::SyntaxErrorKind;
use crate::syntax::grammar::Rule;

impl Builder {
    pub(crate) fn expression(&mut self, p: P) -> Expr {
        with_stack(|| match p.as_rule() {
            Rule::expression => self.expression(p.into_inner().next().unwrap()),
            Rule::if_expression => self.if_expression(p),
            Rule::simple_expression => self.simple_expression(p),
            Rule::operator_expression => self.operator_expression(p),
            _ => self.primary(p),
        })
    }

    fn if_expression(&mut self, p: P) -> Expr {
        let span = self.span(&p);
        let mut exprs = Vec::new();
        for child in p.into_inner() {
            match child.as_rule() {
                Rule::expression => exprs.push(self.expression(child)),
                Rule::elseif_expression => {
                    for e in child
                        .into_inner()
                        .filter(|e| e.as_rule() == Rule::expression)
                    {
                        exprs.push(self.expression(e));
                    }
                }
                _ => {}
            }
        }
        let otherwise = Box::new(exprs.pop().expect("else branch"));
        let mut branches = Vec::new();
        let mut it = exprs.into_iter();
        while let (Some(c), Some(v)) = (it.next(), it.next()) {
            branches.push((c, v));
        }
        Expr::new(
            ExprKind::If {
                branches,
                otherwise,
            },
            span,
        )
    }

    fn simple_expression(&mut self, p: P) -> Expr {
        let span = self.span(&p);
        let mut parts: Vec<Expr> = p.into_inner().map(|e| self.expression(e)).collect();
        match parts.len() {
            1 => parts.pop().unwrap(),
            2 => {
                let stop = Box::new(parts.pop().unwrap());
                let start = Box::new(parts.pop().unwrap());
                Expr::new(
                    ExprKind::Range {
                        start,
                        step: None,
                        stop,
                    },
                    span,
                )
            }
            _ => {
                let stop = Box::new(parts.pop().unwrap());
                let step = Some(Box::new(parts.pop().unwrap()));
                let start = Box::new(parts.pop().unwrap());
                Expr::new(ExprKind::Range { start, step, stop }, span)
            }
        }
    }

    pub(crate) fn primary(&mut self, p: P) -> Expr {
        let p = if p.as_rule() == Rule::primary {
            p.into_inner().next().unwrap()
        } else {
            p
        };
        let span = self.span(&p);
        let kind = match p.as_rule() {
            Rule::UNSIGNED_INTEGER => ExprKind::Integer(p.as_str().to_string()),
            Rule::UNSIGNED_REAL => ExprKind::Real(p.as_str().to_string()),
            Rule::STRING => ExprKind::String(self.string(p)),
            Rule::kw_false => ExprKind::Bool(false),
            Rule::kw_true => ExprKind::Bool(true),
            Rule::kw_end => ExprKind::End,
            Rule::builtin_call => self.builtin_call(p),
            Rule::reference_or_call => self.reference_or_call(p),
            Rule::parenthesized => return self.parenthesized(p),
            Rule::matrix => ExprKind::Matrix(
                p.into_inner()
                    .map(|row| self.expression_list(row))
                    .collect(),
            ),
            _ => self.array_constructor(p),
        };
        Expr::new(kind, span)
    }

    fn builtin_call(&mut self, p: P) -> ExprKind {
        let mut c = Cursor::new(p);
        let function = match c.next().as_rule() {
            Rule::kw_der => CallTarget::Der,
            Rule::kw_initial => CallTarget::Initial,
            _ => CallTarget::Pure,
        };
        ExprKind::Call {
            function,
            args: Box::new(self.function_call_args(c.next())),
        }
    }

    fn reference_or_call(&mut self, p: P) -> ExprKind {
        let mut c = Cursor::new(p);
        let reference = self.component_reference(c.next());
        match c.take(Rule::function_call_args) {
            Some(args) => ExprKind::Call {
                function: CallTarget::Ref(reference),
                args: Box::new(self.function_call_args(args)),
            },
            None => ExprKind::Ref(reference),
        }
    }

    /// `(e)` is `e`; `(a, b)` and `()` are tuples; `(e)[i]` indexes `e`.
    fn parenthesized(&mut self, p: P) -> Expr {
        let span = self.span(&p);
        let mut c = Cursor::new(p);
        let mut slots = self.output_slots(c.next());
        let base = match slots.len() {
            1 => match slots.pop().unwrap() {
                Some(e) => e,
                None => Expr::new(ExprKind::Tuple(Vec::new()), span),
            },
            _ => Expr::new(ExprKind::Tuple(slots), span),
        };
        match c.take(Rule::array_subscripts) {
            Some(s) => {
                let subscripts = self.subscripts(s);
                Expr::new(
                    ExprKind::Index {
                        base: Box::new(base),
                        subscripts,
                    },
                    span,
                )
            }
            None => base,
        }
    }

    pub(crate) fn output_slots(&mut self, p: P) -> Vec<Option<Expr>> {
        p.into_inner()
            .map(|slot| slot.into_inner().next().map(|e| self.expression(e)))
            .collect()
    }

    fn array_constructor(&mut self, p: P) -> ExprKind {
        let Some(args) = p.into_inner().next() else {
            return ExprKind::Array(Vec::new());
        };
        let mut c = Cursor::new(args);
        let first = self.expression(c.next());
        if let Some(comprehension) = c.take(Rule::comprehension) {
            let indices = self.for_indices(super::class::last_child(comprehension));
            return ExprKind::ArrayComprehension {
                body: Box::new(first),
                indices,
            };
        }
        let mut elements = vec![first];
        elements.extend(c.rest().map(|e| self.expression(e)));
        ExprKind::Array(elements)
    }

    pub(crate) fn expression_list(&mut self, p: P) -> Vec<Expr> {
        p.into_inner().map(|e| self.expression(e)).collect()
    }

    pub(crate) fn component_reference(&mut self, p: P) -> ComponentRef {
        let span = self.span(&p);
        let mut c = Cursor::new(p);
        let global = c.flag(Rule::root_dot);
        let parts = c
            .rest()
            .map(|part| {
                let mut r = Cursor::new(part);
                let ident = self.ident(r.next());
                let subscripts = r
                    .take(Rule::array_subscripts)
                    .map(|s| self.subscripts(s))
                    .unwrap_or_default();
                RefPart { ident, subscripts }
            })
            .collect();
        ComponentRef {
            global,
            parts,
            span,
        }
    }

    pub(crate) fn subscripts(&mut self, p: P) -> Vec<Subscript> {
        p.into_inner()
            .map(|s| {
                let inner = s.into_inner().next().unwrap();
                match inner.as_rule() {
                    Rule::subscript_all => Subscript::All(self.span(&inner)),
                    _ => Subscript::Expr(self.expression(inner)),
                }
            })
            .collect()
    }

    /// Call arguments, checked for what the grammar reads loosely: named arguments last,
    /// and a reduction (`for`) after exactly one positional expression.
    pub(crate) fn function_call_args(&mut self, p: P) -> FunctionArgs {
        let mut args = FunctionArgs::default();
        let Some(list) = p.into_inner().next() else {
            return args;
        };
        for item in list.into_inner() {
            let span = self.span(&item);
            match item.as_rule() {
                Rule::named_argument => args.named.push(self.named_argument(item)),
                Rule::comprehension => {
                    let well_formed = args.named.is_empty()
                        && matches!(args.positional.as_slice(), [FunctionArg::Expr(_)]);
                    if !well_formed {
                        self.error(SyntaxErrorKind::ReductionArguments, span);
                    }
                    args.comprehension = Some(self.for_indices(super::class::last_child(item)));
                }
                _ => {
                    if !args.named.is_empty() {
                        self.error(SyntaxErrorKind::PositionalAfterNamed, span);
                    }
                    args.positional.push(self.function_argument(item));
                }
            }
        }
        args
    }

    fn named_argument(&mut self, p: P) -> NamedArg {
        let mut c = Cursor::new(p);
        let name = self.ident(c.next());
        NamedArg {
            name,
            value: self.function_argument(c.next()),
        }
    }

    fn function_argument(&mut self, p: P) -> FunctionArg {
        let inner = p.into_inner().next().unwrap();
        if inner.as_rule() != Rule::function_partial_application {
            return FunctionArg::Expr(self.expression(inner));
        }
        let span = self.span(&inner);
        let mut c = Cursor::new(inner);
        c.flag(Rule::kw_function);
        let function = self.type_specifier(c.next());
        let args = match c.take(Rule::named_arguments) {
            Some(list) => list.into_inner().map(|a| self.named_argument(a)).collect(),
            None => Vec::new(),
        };
        FunctionArg::Partial {
            function,
            args,
            span,
        }
    }
}
