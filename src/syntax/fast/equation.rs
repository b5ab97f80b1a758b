//! The fast path's equation and algorithm sections: equations and statements read as
//! `grammar/modelica.pest` reads them, built as `build::equation` builds them.

use super::Fast;
use super::lexer::{K, Kw};
use crate::syntax::ast::*;

/// Branches of `if`/`when`: each condition with its list.
type Branches<T> = Vec<(Expr, Vec<T>)>;

/// Which list a body is: equations or statements.
trait Item: Sized {
    /// Whether the next token can begin one item (`None`: unsure, give up).
    fn starts(p: &Fast) -> Option<bool>;
    fn parse(p: &mut Fast) -> Option<Self>;
}

impl Item for Equation {
    fn starts(p: &Fast) -> Option<bool> {
        Some(match p.peek() {
            K::Kw(Kw::End) => match p.peek2() {
                K::Ident | K::Kw(Kw::If | Kw::For | Kw::When | Kw::While) => false,
                _ => return None,
            },
            K::Kw(Kw::Initial) => p.peek2() == K::LParen,
            K::Kw(
                Kw::If
                | Kw::For
                | Kw::Connect
                | Kw::When
                | Kw::Not
                | Kw::True
                | Kw::False
                | Kw::Der
                | Kw::Pure,
            ) => true,
            K::Kw(_) => false,
            K::Ident | K::Dot | K::Int | K::Real | K::Str | K::Op => true,
            K::LParen | K::LBrack | K::LBrace => true,
            _ => false,
        })
    }

    fn parse(p: &mut Fast) -> Option<Equation> {
        let start = p.here();
        let kind = p.equation_kind()?;
        let description = p.description()?;
        Some(Equation {
            kind,
            description,
            span: p.span(start),
        })
    }
}

impl Item for Statement {
    fn starts(p: &Fast) -> Option<bool> {
        Some(matches!(
            p.peek(),
            K::Ident
                | K::Dot
                | K::LParen
                | K::Kw(Kw::Break | Kw::Return | Kw::If | Kw::For | Kw::While | Kw::When)
        ))
    }

    fn parse(p: &mut Fast) -> Option<Statement> {
        let start = p.here();
        let kind = p.statement_kind()?;
        let description = p.description()?;
        Some(Statement {
            kind,
            description,
            span: p.span(start),
        })
    }
}

impl Fast<'_> {
    /// `initial? equation equation_list` (the caller knows it is one).
    pub(super) fn equation_section(&mut self) -> Option<Section> {
        let initial = self.eat_kw(Kw::Initial);
        self.expect_kw(Kw::Equation)?;
        Some(Section::Equations {
            initial,
            equations: self.list()?,
        })
    }

    pub(super) fn algorithm_section(&mut self) -> Option<Section> {
        let initial = self.eat_kw(Kw::Initial);
        self.expect_kw(Kw::Algorithm)?;
        Some(Section::Algorithm {
            initial,
            statements: self.list()?,
        })
    }

    /// `(item ";")*`.
    fn list<T: Item>(&mut self) -> Option<Vec<T>> {
        self.sk();
        let mut items = Vec::new();
        while T::starts(self)? {
            items.push(self.nested(T::parse)?);
            self.expect(K::Semi)?;
        }
        Some(items)
    }

    fn equation_kind(&mut self) -> Option<EquationKind> {
        match self.peek() {
            K::Kw(Kw::If) => {
                let (branches, otherwise) = self.branches(Kw::If, Kw::Elseif)?;
                Some(EquationKind::If {
                    branches,
                    otherwise,
                })
            }
            K::Kw(Kw::For) => {
                let (indices, body) = self.for_loop()?;
                Some(EquationKind::For { indices, body })
            }
            K::Kw(Kw::When) => Some(EquationKind::When {
                branches: self.branches(Kw::When, Kw::Elsewhen)?.0,
            }),
            K::Kw(Kw::Connect) => {
                self.expect_kw(Kw::Connect)?;
                self.expect(K::LParen)?;
                let from = self.component_reference()?;
                self.expect(K::Comma)?;
                let to = self.component_reference()?;
                self.expect(K::RParen)?;
                Some(EquationKind::Connect { from, to })
            }
            _ => self.simple_or_call_equation(),
        }
    }

    /// `simple_expression = expression`, or else `name(args)` (pest tries them in this
    /// order; a call equation is a simple expression that is a call of a reference).
    fn simple_or_call_equation(&mut self) -> Option<EquationKind> {
        let start = self.here();
        let by_name = matches!(self.peek(), K::Ident | K::Dot);
        let lhs = self.simple_expression()?;
        if self.eat(K::Eq) {
            let rhs = self.expression()?;
            return Some(EquationKind::Simple { lhs, rhs });
        }
        match lhs.kind {
            ExprKind::Call {
                function: CallTarget::Ref(function),
                args,
            } if by_name && lhs.span.start as usize == start => Some(EquationKind::Call {
                function,
                args: *args,
            }),
            _ => None,
        }
    }

    fn statement_kind(&mut self) -> Option<StatementKind> {
        match self.peek() {
            K::Kw(Kw::Break) => {
                self.expect_kw(Kw::Break)?;
                Some(StatementKind::Break)
            }
            K::Kw(Kw::Return) => {
                self.expect_kw(Kw::Return)?;
                Some(StatementKind::Return)
            }
            K::Kw(Kw::If) => {
                let (branches, otherwise) = self.branches(Kw::If, Kw::Elseif)?;
                Some(StatementKind::If {
                    branches,
                    otherwise,
                })
            }
            K::Kw(Kw::For) => {
                let (indices, body) = self.for_loop()?;
                Some(StatementKind::For { indices, body })
            }
            K::Kw(Kw::When) => Some(StatementKind::When {
                branches: self.branches(Kw::When, Kw::Elsewhen)?.0,
            }),
            K::Kw(Kw::While) => {
                self.expect_kw(Kw::While)?;
                let condition = self.expression()?;
                self.expect_kw(Kw::Loop)?;
                let body = self.list()?;
                self.end_keyword(Kw::While)?;
                Some(StatementKind::While { condition, body })
            }
            K::LParen => self.multi_assignment(),
            _ => self.assignment_or_call(),
        }
    }

    fn multi_assignment(&mut self) -> Option<StatementKind> {
        self.expect(K::LParen)?;
        let targets = self.output_slots()?;
        self.expect(K::RParen)?;
        self.expect(K::Assign)?;
        let function = self.component_reference()?;
        let args = self.function_call_args()?;
        Some(StatementKind::MultiAssign {
            targets,
            function,
            args,
        })
    }

    fn assignment_or_call(&mut self) -> Option<StatementKind> {
        let target = self.component_reference()?;
        if self.eat(K::Assign) {
            let value = self.expression()?;
            return Some(StatementKind::Assign { target, value });
        }
        let args = self.function_call_args()?;
        Some(StatementKind::Call {
            function: target,
            args,
        })
    }

    /// `for indices loop <body> end for`.
    fn for_loop<T: Item>(&mut self) -> Option<(Vec<ForIndex>, Vec<T>)> {
        self.expect_kw(Kw::For)?;
        let indices = self.for_indices()?;
        self.expect_kw(Kw::Loop)?;
        let body = self.list()?;
        self.end_keyword(Kw::For)?;
        Some((indices, body))
    }

    /// `if c then body {elseif c then body} [else body] end if`, or the `when` form with
    /// `elsewhen` (no `else`).
    fn branches<T: Item>(&mut self, open: Kw, later: Kw) -> Option<(Branches<T>, Option<Vec<T>>)> {
        self.expect_kw(open)?;
        let mut branches = vec![self.branch()?];
        while self.at_kw(later) {
            self.eat_kw(later);
            branches.push(self.branch()?);
        }
        let mut otherwise = None;
        if open == Kw::If && self.eat_kw(Kw::Else) {
            otherwise = Some(self.list()?);
        }
        self.end_keyword(open)?;
        Some((branches, otherwise))
    }

    fn branch<T: Item>(&mut self) -> Option<(Expr, Vec<T>)> {
        let condition = self.expression()?;
        self.expect_kw(Kw::Then)?;
        Some((condition, self.list()?))
    }

    fn end_keyword(&mut self, kw: Kw) -> Option<()> {
        self.expect_kw(Kw::End)?;
        self.expect_kw(kw)?;
        Some(())
    }
}
