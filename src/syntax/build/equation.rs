//! Equation and algorithm sections, equations and statements: the parse tree's pairs ->
//! `ast::Equation`, `ast::Statement`. One builder for both (the `Item` trait); reads the
//! pairs only.

use super::{Builder, Cursor, P, with_stack};
use crate::syntax::ast::*;
use crate::syntax::grammar::Rule;

/// What equations and statements share: a kind, a description and a span, lists of them,
/// and the `for`, `when` and `if` forms built from lists. The two entry points
/// ([`Builder::equation_kind`], [`Builder::statement_kind`]) hold only what differs.
trait Item: Sized {
    type Kind;
    fn kind(b: &mut Builder, p: P) -> Self::Kind;
    fn new(kind: Self::Kind, description: Description, span: Span) -> Self;
}

impl Item for Equation {
    type Kind = EquationKind;
    fn kind(b: &mut Builder, p: P) -> EquationKind {
        b.equation_kind(p)
    }
    fn new(kind: EquationKind, description: Description, span: Span) -> Equation {
        Equation {
            kind,
            description,
            span,
        }
    }
}

impl Item for Statement {
    type Kind = StatementKind;
    fn kind(b: &mut Builder, p: P) -> StatementKind {
        b.statement_kind(p)
    }
    fn new(kind: StatementKind, description: Description, span: Span) -> Statement {
        Statement {
            kind,
            description,
            span,
        }
    }
}

/// Branches of `if`/`when`: each condition with its list.
type Branches<T> = Vec<(Expr, Vec<T>)>;

impl Builder {
    pub(crate) fn equation_section(&mut self, p: P) -> Section {
        let mut c = Cursor::new(p);
        let initial = c.flag(Rule::kw_initial);
        c.flag(Rule::kw_equation);
        Section::Equations {
            initial,
            equations: self.list(c.next()),
        }
    }

    pub(crate) fn algorithm_section(&mut self, p: P) -> Section {
        let mut c = Cursor::new(p);
        let initial = c.flag(Rule::kw_initial);
        c.flag(Rule::kw_algorithm);
        Section::Algorithm {
            initial,
            statements: self.list(c.next()),
        }
    }

    fn list<T: Item>(&mut self, p: P) -> Vec<T> {
        p.into_inner().map(|e| self.item(e)).collect()
    }

    /// One equation or statement: its body, then its description.
    fn item<T: Item>(&mut self, p: P) -> T {
        with_stack(|| {
            let span = self.span(&p);
            let mut c = Cursor::new(p);
            let kind = T::kind(self, c.next());
            T::new(kind, self.description(c.next()), span)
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
                let (function, args) = self.call(c);
                EquationKind::Call { function, args }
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
                EquationKind::For { indices, body }
            }
            Rule::when_equation => EquationKind::When {
                branches: self.branches(c).0,
            },
            _ => {
                let (branches, otherwise) = self.branches(c);
                EquationKind::If {
                    branches,
                    otherwise,
                }
            }
        }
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
                let (function, args) = self.call(c);
                StatementKind::Call { function, args }
            }
            Rule::multi_assignment => {
                let targets = self.output_slots(c.next());
                let (function, args) = self.call(c);
                StatementKind::MultiAssign {
                    targets,
                    function,
                    args,
                }
            }
            Rule::for_statement => {
                let (indices, body) = self.for_loop(c);
                StatementKind::For { indices, body }
            }
            Rule::while_statement => {
                c.flag(Rule::kw_while);
                let condition = self.expression(c.next());
                c.flag(Rule::kw_loop);
                StatementKind::While {
                    condition,
                    body: self.list(c.next()),
                }
            }
            Rule::when_statement => StatementKind::When {
                branches: self.branches(c).0,
            },
            _ => {
                let (branches, otherwise) = self.branches(c);
                StatementKind::If {
                    branches,
                    otherwise,
                }
            }
        }
    }

    /// `name(args)`: the function's name and its arguments.
    fn call(&mut self, mut c: Cursor) -> (ComponentRef, FunctionArgs) {
        let function = self.component_reference(c.next());
        (function, self.function_call_args(c.next()))
    }

    /// `for indices loop <body> end for`: the indices and the body.
    fn for_loop<T: Item>(&mut self, mut c: Cursor) -> (Vec<ForIndex>, Vec<T>) {
        c.flag(Rule::kw_for);
        let indices = self.for_indices(c.next());
        c.flag(Rule::kw_loop);
        (indices, self.list(c.next()))
    }

    /// `if c then body {elseif c then body} [else body] end if`, or `when c then body
    /// {elsewhen c then body} end when` (no `else`): the branches and the `else` body.
    fn branches<T: Item>(&mut self, c: Cursor) -> (Branches<T>, Option<Vec<T>>) {
        let mut branches = Vec::new();
        let mut otherwise = None;
        let mut pending: Option<Expr> = None;
        for child in c.rest() {
            match child.as_rule() {
                Rule::expression => pending = Some(self.expression(child)),
                Rule::equation_list | Rule::statement_list => {
                    let condition = pending.take().expect("condition before body");
                    branches.push((condition, self.list(child)));
                }
                Rule::elseif_equation
                | Rule::elseif_statement
                | Rule::elsewhen_equation
                | Rule::elsewhen_statement => branches.push(self.later_branch(child)),
                Rule::else_equation | Rule::else_statement => {
                    otherwise = Some(self.list(super::class::last_child(child)));
                }
                _ => {}
            }
        }
        (branches, otherwise)
    }

    /// `elseif c then body` or `elsewhen c then body`.
    fn later_branch<T: Item>(&mut self, p: P) -> (Expr, Vec<T>) {
        let mut b = Cursor::new(p);
        if !b.flag(Rule::kw_elseif) {
            b.flag(Rule::kw_elsewhen);
        }
        let condition = self.expression(b.next());
        b.flag(Rule::kw_then);
        (condition, self.list(b.next()))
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
