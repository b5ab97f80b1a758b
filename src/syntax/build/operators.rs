//! Operator expressions: the flat sequence `prefix* operand (operator prefix* operand)*` read
//! by the grammar -> a tree with the specification's precedence and associativity.
//!
//! First the sequence is checked against what the specification's productions allow (a sign
//! only at the start of an arithmetic expression, `not` only at the start of a logical factor,
//! no chained `^` or relations); each violation is an error at the offending operator. Then
//! precedence climbing builds the tree. Binding strengths, loosest first: `or`, `and`, `not`
//! (its operand is a relation), relations, `+ -` (a leading sign applies to the first term,
//! so `-a*b` is `-(a*b)` and `-x^2` is `-(x^2)`), `* /`, `^`. All binary operators group to
//! the left.

use std::collections::VecDeque;

use super::{Builder, P};
use crate::syntax::ast::*;
use crate::syntax::error::SyntaxErrorKind;
use crate::syntax::grammar::Rule;

#[derive(Clone, Copy)]
pub(crate) struct Op<T> {
    pub(crate) op: T,
    pub(crate) span: Span,
}

/// One operand with the prefix operators written before it and the operator after it.
pub(crate) struct Group {
    pub(crate) prefixes: Vec<Op<UnaryOp>>,
    pub(crate) operand: Expr,
    pub(crate) infix: Option<Op<BinaryOp>>,
}

impl Builder {
    pub(crate) fn operator_expression(&mut self, p: P) -> Expr {
        let groups = self.groups(p);
        self.assemble(groups)
    }

    /// The checked groups of one operator expression -> its tree (also the fast path's).
    pub(crate) fn assemble(&mut self, groups: Vec<Group>) -> Expr {
        self.check_prefixes(&groups);
        self.check_chains(&groups);
        climb(&mut tokens(groups), 0)
    }

    fn groups(&mut self, p: P) -> Vec<Group> {
        let mut groups = Vec::new();
        let mut prefixes = Vec::new();
        for child in p.into_inner() {
            let span = self.span(&child);
            match child.as_rule() {
                Rule::prefix_operator => prefixes.push(Op {
                    op: unary(child.as_str()),
                    span,
                }),
                Rule::binary_operator => {
                    let op = BinaryOp::from_symbol(child.as_str()).expect("binary operator token");
                    let last: &mut Group =
                        groups.last_mut().expect("an operand before an operator");
                    last.infix = Some(Op { op, span });
                }
                _ => {
                    let operand = self.primary(child);
                    groups.push(Group {
                        prefixes: std::mem::take(&mut prefixes),
                        operand,
                        infix: None,
                    });
                }
            }
        }
        groups
    }

    /// Prefix operators stand where a logical factor (`not`, then a sign) or an arithmetic
    /// expression (a sign) begins: at the start, after `and`/`or`, or (a sign) after a
    /// relation; at most one of each.
    fn check_prefixes(&mut self, groups: &[Group]) {
        let mut before: Option<BinaryOp> = None;
        for group in groups {
            let logical_start = matches!(before, None | Some(BinaryOp::And | BinaryOp::Or));
            let arithmetic_start =
                logical_start || before.is_some_and(|b| b.precedence() == Precedence::Relation);
            let mut seen_sign: Option<Op<UnaryOp>> = None;
            let mut seen_not = false;
            for (k, prefix) in group.prefixes.iter().enumerate() {
                let after = if k == 0 {
                    before.map(|b| b.symbol().to_string())
                } else {
                    Some(group.prefixes[k - 1].op.symbol().to_string())
                };
                if prefix.op == UnaryOp::Not {
                    if !logical_start || seen_not || seen_sign.is_some() {
                        let kind = SyntaxErrorKind::MisplacedNot {
                            after: after.unwrap_or_default(),
                        };
                        self.error(kind, prefix.span);
                    }
                    seen_not = true;
                } else {
                    if !arithmetic_start || seen_sign.is_some() {
                        let operator = after.unwrap_or_default();
                        self.error(
                            SyntaxErrorKind::SignAfterOperator {
                                operator,
                                sign: prefix.op.symbol().into(),
                            },
                            prefix.span,
                        );
                    }
                    seen_sign = Some(*prefix);
                }
            }
            before = group.infix.map(|i| i.op);
        }
    }

    /// `a^b^c` and `a < b < c` (relations between the same `and`/`or`) are errors.
    fn check_chains(&mut self, groups: &[Group]) {
        let mut previous: Option<BinaryOp> = None;
        let mut relation_in_factor = false;
        for infix in groups.iter().filter_map(|g| g.infix) {
            let is_power = matches!(infix.op, BinaryOp::Pow | BinaryOp::ElemPow);
            if is_power && previous.is_some_and(|p| matches!(p, BinaryOp::Pow | BinaryOp::ElemPow))
            {
                self.error(SyntaxErrorKind::PowerChain, infix.span);
            }
            match infix.op.precedence() {
                Precedence::Relation if relation_in_factor => {
                    self.error(SyntaxErrorKind::RelationChain, infix.span)
                }
                Precedence::Relation => relation_in_factor = true,
                Precedence::And | Precedence::Or => relation_in_factor = false,
                _ => {}
            }
            previous = Some(infix.op);
        }
    }
}

pub(crate) fn unary(symbol: &str) -> UnaryOp {
    match symbol {
        "-" => UnaryOp::Minus,
        "+" => UnaryOp::Plus,
        ".-" => UnaryOp::ElemMinus,
        ".+" => UnaryOp::ElemPlus,
        _ => UnaryOp::Not,
    }
}

/// Binding strength of a binary operator for climbing (higher binds tighter).
fn strength(op: BinaryOp) -> u8 {
    match op.precedence() {
        Precedence::Or => 1,
        Precedence::And => 2,
        Precedence::Relation => 4,
        Precedence::Additive => 5,
        Precedence::Multiplicative => 6,
        _ => 7,
    }
}

/// The loosest operator inside the operand of a prefix: `not` takes a relation, a sign a
/// term.
fn operand_strength(op: UnaryOp) -> u8 {
    if op == UnaryOp::Not { 4 } else { 6 }
}

enum Token {
    Prefix(Op<UnaryOp>),
    Operand(Expr),
    Infix(Op<BinaryOp>),
}

fn tokens(groups: Vec<Group>) -> VecDeque<Token> {
    let mut out = VecDeque::new();
    for g in groups {
        out.extend(g.prefixes.into_iter().map(Token::Prefix));
        out.push_back(Token::Operand(g.operand));
        out.extend(g.infix.map(Token::Infix));
    }
    out
}

/// Precedence climbing: an expression whose operators bind at least `min`. Operators of
/// equal strength loop here rather than recurse, which groups them to the left.
fn climb(tokens: &mut VecDeque<Token>, min: u8) -> Expr {
    let mut lhs = prefixed_operand(tokens);
    while let Some(Token::Infix(infix)) = tokens.front() {
        let (op, strength) = (*infix, strength(infix.op));
        if strength < min {
            break;
        }
        tokens.pop_front();
        let rhs = climb(tokens, strength + 1);
        let span = lhs.span.to(rhs.span);
        lhs = Expr::new(
            ExprKind::Binary {
                op: op.op,
                lhs: Box::new(lhs),
                rhs: Box::new(rhs),
            },
            span,
        );
    }
    lhs
}

fn prefixed_operand(tokens: &mut VecDeque<Token>) -> Expr {
    match tokens.pop_front() {
        Some(Token::Prefix(prefix)) => {
            let operand = climb(tokens, operand_strength(prefix.op));
            let span = prefix.span.to(operand.span);
            Expr::new(
                ExprKind::Unary {
                    op: prefix.op,
                    operand: Box::new(operand),
                },
                span,
            )
        }
        Some(Token::Operand(e)) => e,
        _ => unreachable!("the grammar puts an operand after every operator"),
    }
}

#[cfg(test)]
mod tests {
    use crate::syntax::printer::print_expr;
    use crate::syntax::{SyntaxErrorKind, parse_expression};

    /// The tree as fully parenthesised text, to show the grouping.
    fn grouped(text: &str) -> String {
        let e = parse_expression(text, 0).unwrap_or_else(|errs| panic!("{text}: {errs:?}"));
        print_expr(&e)
    }

    fn error_kind(text: &str) -> SyntaxErrorKind {
        parse_expression(text, 0).expect_err(text).remove(0).kind
    }

    #[test]
    fn precedence_and_grouping_follow_the_specification() {
        assert_eq!(grouped("-a*b"), "-a * b");
        assert_eq!(grouped("-(a*b) + c"), "-a * b + c");
        assert_eq!(grouped("-x^2"), "-x ^ 2");
        assert_eq!(grouped("a - b - c"), "a - b - c");
        assert_eq!(grouped("a - (b - c)"), "a - (b - c)");
        assert_eq!(grouped("a or not b and c"), "a or not b and c");
        assert_eq!(grouped("not a < b"), "not a < b");
        assert_eq!(grouped("a < -b"), "a < -b");
        assert_eq!(grouped("not -a < b"), "not -a < b");
        assert_eq!(grouped("(a or b) and c"), "(a or b) and c");
        assert_eq!(grouped("a / b * c"), "a / b * c");
        assert_eq!(grouped("a / (b * c)"), "a / (b * c)");
    }

    #[test]
    fn what_the_productions_forbid_is_an_error_at_the_operator() {
        assert_eq!(error_kind("a^b^c"), SyntaxErrorKind::PowerChain);
        assert_eq!(error_kind("a .^ b ^ c"), SyntaxErrorKind::PowerChain);
        assert_eq!(error_kind("a < b < c"), SyntaxErrorKind::RelationChain);
        assert_eq!(error_kind("a < b + 1 == c"), SyntaxErrorKind::RelationChain);
        assert!(matches!(
            error_kind("2*-3"),
            SyntaxErrorKind::SignAfterOperator { .. }
        ));
        assert!(matches!(
            error_kind("a + -b"),
            SyntaxErrorKind::SignAfterOperator { .. }
        ));
        assert!(matches!(
            error_kind("- -a"),
            SyntaxErrorKind::SignAfterOperator { .. }
        ));
        assert!(matches!(
            error_kind("not not a"),
            SyntaxErrorKind::MisplacedNot { .. }
        ));
        assert!(matches!(
            error_kind("a < not b"),
            SyntaxErrorKind::MisplacedNot { .. }
        ));
        assert!(matches!(
            error_kind("-not a"),
            SyntaxErrorKind::MisplacedNot { .. }
        ));
        assert!(parse_expression("a < b and b < c", 0).is_ok());
        assert!(parse_expression("(a < b) == c", 0).is_ok());
    }
}
