//! For-statements and `break` in the algorithm sections of models and blocks (spec
//! 11.2.2, 11.2.7): a loop over a constant range is unrolled; `break` leaves the innermost
//! loop. Symbolic execution cannot stop at a `break` whose condition is known only at run
//! time, so the state carries the condition under which the loop has been left
//! (`State::broken`): each later statement of the loop runs guarded by it, every variable
//! it assigns keeping its value where the loop was left (`if broken then old else new`),
//! its asserts checked only where it runs. A `break` known to be taken stops the unrolling.
//!
//! Reads the statements through `algorithm`'s symbolic execution; changes its state.

use crate::flat::{FlatExpr, Literal};
use crate::syntax::ast::Statement;

use super::State;
use crate::instantiate::Instantiator;
use crate::instantiate::expr::Locals;
use crate::instantiate::modifier::Scope;

impl<'a> Instantiator<'a> {
    /// A for-statement: its body once per value of its ranges, `i` outermost; a `break`
    /// leaves the whole statement (as in functions, `eval::statements`).
    pub(super) fn loop_statement(
        &mut self,
        indices: &'a [crate::syntax::ast::ForIndex],
        body: &'a [Statement],
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        let outer = state.broken.take();
        state.loops += 1;
        let done = self.for_statement(indices, body, scope, locals, state);
        state.loops -= 1;
        state.broken = outer;
        done
    }

    fn for_statement(
        &mut self,
        indices: &'a [crate::syntax::ast::ForIndex],
        body: &'a [Statement],
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        let Some((first, rest)) = indices.split_first() else {
            return self.statements(body, scope, locals, state);
        };
        let Some(range) = &first.range else {
            let what = "a for-statement whose range is deduced from its body";
            self.unsupported(what, first.name.span);
            return None;
        };
        self.range_within_limit(range, scope, locals)?;
        for v in self.integer_values(range, scope, locals)? {
            if state.broken.as_ref().is_some_and(is_true) {
                break;
            }
            let inner = locals.with(&first.name.name, v);
            self.for_statement(rest, body, scope, &inner, state)?;
        }
        Some(())
    }

    /// `break`: the innermost loop is left wherever this statement runs. Outside a loop it
    /// does nothing here: that is rule E0468 (rules/break_statements.rs), which sees every
    /// algorithm of the instantiated classes.
    pub(super) fn break_statement(&mut self, state: &mut State) -> Option<()> {
        if state.loops == 0 {
            return None;
        }
        state.broken = Some(boolean(true));
        Some(())
    }

    /// Statement `s` of a loop that a `break` has left where `broken` holds: run where it
    /// does not, each variable it assigns keeping its value where it does.
    pub(super) fn unless_broken(
        &mut self,
        s: &'a Statement,
        broken: FlatExpr,
        scope: Scope,
        locals: &Locals,
        state: &mut State,
    ) -> Option<()> {
        let base = state.whens.len();
        let mut inner = state.clone();
        inner.broken = None;
        self.statement(s, scope, locals, &mut inner)?;
        let runs = either(&broken, boolean(false), boolean(true));
        state
            .whens
            .extend(super::guarded(&inner.whens[base..], &runs));
        for v in inner.order.clone() {
            let new = inner.values[&v].clone();
            if state.values.get(&v) != Some(&new) {
                let old = self.value_of(v, state);
                state.assign(v, either(&broken, old, new));
            }
        }
        state.broken = Some(match inner.broken {
            None => broken,
            Some(b) => either(&broken, boolean(true), b),
        })
        .filter(|b| known(b) != Some(false));
        Some(())
    }
}

/// Where the loop stands after an if-statement whose branches (conditions `conditions`,
/// then the else-branch) left it as `outcomes`: `None` if no branch can have left it.
pub(super) fn broken_after_if(
    conditions: &[FlatExpr],
    outcomes: &[Option<FlatExpr>],
) -> Option<FlatExpr> {
    if outcomes.iter().all(Option::is_none) {
        return None;
    }
    let or_false = |b: &Option<FlatExpr>| b.clone().unwrap_or(boolean(false));
    let (last, taken) = outcomes.split_last()?;
    Some(FlatExpr::If {
        branches: conditions
            .iter()
            .cloned()
            .zip(taken.iter().map(or_false))
            .collect(),
        otherwise: Box::new(or_false(last)),
    })
}

/// `if c then a else b`.
fn either(c: &FlatExpr, a: FlatExpr, b: FlatExpr) -> FlatExpr {
    choice(vec![(c.clone(), a)], b)
}

/// The if-expression of `branches` and `otherwise`, without the branches whose condition
/// is known to be false, cut at one known to be true, and without an `if` at all where
/// every value left is the same: unrolled loops and if-statements would otherwise nest
/// each variable's value in copies of itself (`if c then n else n`), doubling it at
/// every statement.
pub(super) fn choice(branches: Vec<(FlatExpr, FlatExpr)>, otherwise: FlatExpr) -> FlatExpr {
    let mut kept = Vec::new();
    let mut last = otherwise;
    for (c, v) in branches {
        match known(&c) {
            Some(false) => {}
            Some(true) => {
                last = v;
                break;
            }
            None => kept.push((boolean_if_known(c), v)),
        }
    }
    if kept.iter().all(|(_, v)| *v == last) {
        return last;
    }
    FlatExpr::If {
        branches: kept,
        otherwise: Box::new(last),
    }
}

fn boolean_if_known(c: FlatExpr) -> FlatExpr {
    known(&c).map_or(c, boolean)
}

/// The value of a Boolean expression of literals (`3 >= 3`, `true and false`), if it is one.
fn known(e: &FlatExpr) -> Option<bool> {
    use crate::syntax::ast::BinaryOp::*;
    let number = |e: &FlatExpr| match e {
        FlatExpr::Literal(Literal::Integer(i)) => Some(*i as f64),
        FlatExpr::Literal(Literal::Real(x)) => Some(*x),
        _ => None,
    };
    match e {
        FlatExpr::Literal(Literal::Boolean(b)) => Some(*b),
        FlatExpr::Binary(And, a, b) => Some(known(a)? && known(b)?),
        FlatExpr::Binary(Or, a, b) => Some(known(a)? || known(b)?),
        FlatExpr::Binary(op, a, b) => {
            let (x, y) = (number(a)?, number(b)?);
            match op {
                Lt => Some(x < y),
                Le => Some(x <= y),
                Gt => Some(x > y),
                Ge => Some(x >= y),
                Eq => Some(x == y),
                Ne => Some(x != y),
                _ => None,
            }
        }
        FlatExpr::If {
            branches,
            otherwise,
        } => {
            for (c, v) in branches {
                if known(c)? {
                    return known(v);
                }
            }
            known(otherwise)
        }
        _ => None,
    }
}

fn boolean(b: bool) -> FlatExpr {
    FlatExpr::Literal(Literal::Boolean(b))
}

pub(super) fn is_true(e: &FlatExpr) -> bool {
    *e == boolean(true)
}
