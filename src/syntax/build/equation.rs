//! Equation and algorithm sections, equations and statements.

use super::{Builder, Cursor, P, with_stack};
use crate::syntax::ast::*;
use crate::syntax::grammar::Rule;

impl Builder {
    pub(crate) fn equation_section(&mut self, p: P) -> Section {
        let mut c = Cursor::new(p);
        let initial = c.flag(Rule::kw_initial);
        c.flag(Rule::kw_equation);
        Section::Equations {
            initial,
            equations: self.equation_list(c.next()),
        }
    }

    pub(crate) fn algorithm_section(&mut self, p: P) -> Section {
        let mut c = Cursor::new(p);
        let initial = c.flag(Rule::kw_initial);
        c.flag(Rule::kw_algorithm);
        Section::Algorithm {
            initial,
            statements: self.statement_list(c.next()),
        }
    }

    fn equation_list(&mut self, p: P) -> Vec<Equation> {
        p.into_inner().map(|e| self.equation(e)).collect()
    }

    fn statement_list(&mut self, p: P) -> Vec<Statement> {
        p.into_inner().map(|s| self.statement(s)).collect()
    }

    fn equation(&mut self, p: P) -> Equation {
        with_stack(|| {
            let span = self.span(&p);
            let mut c = Cursor::new(p);
            let body = c.next();
            let kind = self.equation_kind(body);
            Equation {
                kind,
                description: self.description(c.next()),
                span,
            }
        })
    }

    fn equation_kind(&mut self, p: P) -> EquationKind {
        let rule = p.as_rule();
        let mut c = Cursor::new(p);
        match rule {
            Rule::simple_equation => {
                let lhs = self.expression(c.next());
                EquationKind::Simple {
                    lhs,
                    rhs: self.expression(c.next()),
                }
            }
            Rule::call_equation => {
                let function = self.component_reference(c.next());
                EquationKind::Call {
                    function,
                    args: self.function_call_args(c.next()),
                }
            }
            Rule::connect_clause => {
                c.flag(Rule::kw_connect);
                let from = self.component_reference(c.next());
                EquationKind::Connect {
                    from,
                    to: self.component_reference(c.next()),
                }
            }
            Rule::for_equation => {
                let (indices, body) = self.for_loop(c);
                EquationKind::For {
                    indices,
                    body: self.equation_list(body),
                }
            }
            Rule::when_equation => {
                let branches = self.branches(c, |b, l| b.equation_list(l));
                EquationKind::When { branches }
            }
            _ => {
                let (branches, otherwise) = self.if_branches(c, |b, l| b.equation_list(l));
                EquationKind::If {
                    branches,
                    otherwise,
                }
            }
        }
    }

    fn statement(&mut self, p: P) -> Statement {
        with_stack(|| {
            let span = self.span(&p);
            let mut c = Cursor::new(p);
            let body = c.next();
            let kind = self.statement_kind(body);
            Statement {
                kind,
                description: self.description(c.next()),
                span,
            }
        })
    }

    fn statement_kind(&mut self, p: P) -> StatementKind {
        let rule = p.as_rule();
        let mut c = Cursor::new(p);
        match rule {
            Rule::kw_break => StatementKind::Break,
            Rule::kw_return => StatementKind::Return,
            Rule::assignment => {
                let target = self.component_reference(c.next());
                StatementKind::Assign {
                    target,
                    value: self.expression(c.next()),
                }
            }
            Rule::call_statement => {
                let function = self.component_reference(c.next());
                StatementKind::Call {
                    function,
                    args: self.function_call_args(c.next()),
                }
            }
            Rule::multi_assignment => {
                let targets = self.output_slots(c.next());
                let function = self.component_reference(c.next());
                StatementKind::MultiAssign {
                    targets,
                    function,
                    args: self.function_call_args(c.next()),
                }
            }
            Rule::for_statement => {
                let (indices, body) = self.for_loop(c);
                StatementKind::For {
                    indices,
                    body: self.statement_list(body),
                }
            }
            Rule::while_statement => {
                c.flag(Rule::kw_while);
                let condition = self.expression(c.next());
                c.flag(Rule::kw_loop);
                StatementKind::While {
                    condition,
                    body: self.statement_list(c.next()),
                }
            }
            Rule::when_statement => StatementKind::When {
                branches: self.branches(c, |b, l| b.statement_list(l)),
            },
            _ => {
                let (branches, otherwise) = self.if_branches(c, |b, l| b.statement_list(l));
                StatementKind::If {
                    branches,
                    otherwise,
                }
            }
        }
    }

    /// `for indices loop <body> end for`: the indices and the body's list pair.
    fn for_loop<'i>(&mut self, mut c: Cursor<'i>) -> (Vec<ForIndex>, P<'i>) {
        c.flag(Rule::kw_for);
        let indices = self.for_indices(c.next());
        c.flag(Rule::kw_loop);
        (indices, c.next())
    }

    /// `if c then body {elseif c then body} [else body] end if`.
    #[allow(clippy::type_complexity)]
    fn if_branches<T>(
        &mut self,
        c: Cursor,
        list: impl Fn(&mut Builder, P) -> Vec<T>,
    ) -> (Vec<(Expr, Vec<T>)>, Option<Vec<T>>) {
        let mut branches = Vec::new();
        let mut otherwise = None;
        let mut pending: Option<Expr> = None;
        for child in c.rest() {
            match child.as_rule() {
                Rule::expression => pending = Some(self.expression(child)),
                Rule::equation_list | Rule::statement_list => {
                    let condition = pending.take().expect("condition before body");
                    branches.push((condition, list(self, child)));
                }
                Rule::elseif_equation | Rule::elseif_statement => {
                    let mut b = Cursor::new(child);
                    b.flag(Rule::kw_elseif);
                    let condition = self.expression(b.next());
                    b.flag(Rule::kw_then);
                    branches.push((condition, list(self, b.next())));
                }
                Rule::else_equation | Rule::else_statement => {
                    otherwise = Some(list(self, super::class::last_child(child)));
                }
                _ => {}
            }
        }
        (branches, otherwise)
    }

    /// `when c then body {elsewhen c then body} end when`.
    fn branches<T>(
        &mut self,
        c: Cursor,
        list: impl Fn(&mut Builder, P) -> Vec<T>,
    ) -> Vec<(Expr, Vec<T>)> {
        let mut branches = Vec::new();
        let mut pending: Option<Expr> = None;
        for child in c.rest() {
            match child.as_rule() {
                Rule::expression => pending = Some(self.expression(child)),
                Rule::equation_list | Rule::statement_list => {
                    let condition = pending.take().expect("condition before body");
                    branches.push((condition, list(self, child)));
                }
                Rule::elsewhen_equation | Rule::elsewhen_statement => {
                    let mut b = Cursor::new(child);
                    b.flag(Rule::kw_elsewhen);
                    let condition = self.expression(b.next());
                    b.flag(Rule::kw_then);
                    branches.push((condition, list(self, b.next())));
                }
                _ => {}
            }
        }
        branches
    }

    pub(crate) fn for_indices(&mut self, p: P) -> Vec<ForIndex> {
        p.into_inner()
            .map(|i| {
                let mut c = Cursor::new(i);
                let name = self.ident(c.next());
                c.flag(Rule::kw_in);
                ForIndex {
                    name,
                    range: c.take(Rule::expression).map(|e| self.expression(e)),
                }
            })
            .collect()
    }
}
