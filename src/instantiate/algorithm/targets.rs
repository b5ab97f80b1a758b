//! Assignments to array elements and slices whose subscripts are computed at run time
//! (spec 11.2.1), in model and block algorithms: `buf[i] := u` gives every element `k` of
//! `buf` the value `if i == k then u else <its value so far>` (the buffer of
//! `Modelica.Blocks.Math.RealFFT`); `m[2, i] := e` and `m[i, :] := row` likewise, a `:`
//! or a subscript known when compiling picking as usual. The whole array counts as
//! assigned by the section (spec 11.1.2). A subscript outside the array leaves it as it
//! was (not checked at run time yet).
//!
//! Reads the target's array and the translated value; rebinds the array's elements in the
//! symbolic state of `algorithm`.

use crate::flat::{FlatExpr, Literal};
use crate::syntax::ast::{BinaryOp, ComponentRef, Span, Subscript};

use super::State;
use crate::instantiate::Instantiator;
use crate::instantiate::expr::{Locals, Shaped};
use crate::instantiate::modifier::Scope;

/// One subscript of the target: a `:`, a position known now, or one computed at run time.
enum Pick {
    All,
    At(i64),
    RunTime(FlatExpr),
}

impl<'a> Instantiator<'a> {
    /// `Some(outcome)` when `target` is a variable array with a subscript computed at run
    /// time, assigned `value`; `None` leaves the assignment to the usual path.
    pub(super) fn run_time_target(
        &mut self,
        target: &'a ComponentRef,
        value: &Shaped,
        span: Span,
        (scope, locals): (Scope, &Locals),
        state: &mut State,
    ) -> Option<Option<()>> {
        let [only] = target.parts.as_slice() else {
            return None;
        };
        let at = scope.instance?;
        if only.subscripts.is_empty() || !self.children_named(at, &only.ident.name).exists() {
            return None;
        }
        let known = |s: &Subscript| match s {
            Subscript::All(_) => true,
            Subscript::Expr(e) => self.evaluate_quietly(e, scope, locals).is_ok(),
        };
        if only.subscripts.iter().all(known) {
            return None;
        }
        let whole = self.children_named(at, &only.ident.name);
        let dims = whole.dims.clone();
        if dims.len() < only.subscripts.len() {
            return None;
        }
        let array = self.variables_of(whole, span)?;
        if array.elements.len() != dims.iter().product::<usize>() {
            return None;
        }
        let mut picks = Vec::new();
        for s in &only.subscripts {
            picks.push(self.pick(s, scope, locals, state)?);
        }
        picks.resize_with(dims.len(), || Pick::All);
        Some(self.assign_picked(&array, &dims, &picks, value, span, state))
    }

    /// What one subscript selects: `None` (with an error) for a slice computed at run time.
    fn pick(
        &mut self,
        s: &'a Subscript,
        scope: Scope,
        locals: &Locals,
        state: &State,
    ) -> Option<Pick> {
        let Subscript::Expr(e) = s else {
            return Some(Pick::All);
        };
        if let Ok(crate::eval::Value::Integer(k)) = self.evaluate_quietly(e, scope, locals) {
            return Some(Pick::At(k));
        }
        let shaped = self.translate(e, scope, locals)?;
        if !shaped.dims.is_empty() {
            let what = "an assignment to a slice whose subscripts are computed at run time";
            self.unsupported(what, e.span);
            return None;
        }
        let index = shaped.elements.into_iter().next()?;
        Some(Pick::RunTime(self.current(index, state)))
    }

    /// Each element of `array` the picks can select rebound to its element of `value`
    /// when the run-time subscripts select it.
    fn assign_picked(
        &mut self,
        array: &Shaped,
        dims: &[usize],
        picks: &[Pick],
        value: &Shaped,
        span: Span,
        state: &mut State,
    ) -> Option<()> {
        let free: Vec<usize> = (dims.iter().zip(picks))
            .filter(|(_, p)| matches!(p, Pick::All))
            .map(|(d, _)| *d)
            .collect();
        if free != value.dims {
            let what = "an assignment whose two sides have different sizes";
            self.unsupported(what, span);
            return None;
        }
        let mut rebound = Vec::new();
        for (flat, element) in array.elements.iter().enumerate() {
            let FlatExpr::Var(v) = element else {
                return None;
            };
            let index = multi_index(flat, dims);
            let Some((guard, position)) = selected(&index, picks, &free) else {
                continue;
            };
            let new = value.elements[position].clone();
            let new = FlatExpr::If {
                branches: vec![(guard, self.current(new, state))],
                otherwise: Box::new(self.value_of(*v, state)),
            };
            rebound.push((*v, new));
        }
        for (v, e) in rebound {
            state.assign(v, e);
        }
        Some(())
    }
}

/// The 1-based position in each dimension of the element at row-major offset `flat`.
fn multi_index(mut flat: usize, dims: &[usize]) -> Vec<usize> {
    let mut index = vec![0; dims.len()];
    for (d, size) in dims.iter().enumerate().rev() {
        index[d] = flat % size + 1;
        flat /= size;
    }
    index
}

/// For an element at `index`: the condition under which the picks select it and its
/// offset in the value (row-major over the `:` dimensions), or `None` if a position known
/// now excludes it.
fn selected(index: &[usize], picks: &[Pick], free: &[usize]) -> Option<(FlatExpr, usize)> {
    let mut guard: Option<FlatExpr> = None;
    let mut position = 0;
    let mut free_dims = free.iter();
    for (k, pick) in index.iter().zip(picks) {
        match pick {
            Pick::All => {
                let size = free_dims.next().copied().unwrap_or(1);
                position = position * size + (k - 1);
            }
            Pick::At(at) if *at == *k as i64 => {}
            Pick::At(_) => return None,
            Pick::RunTime(i) => {
                let here = FlatExpr::Literal(Literal::Integer(*k as i64));
                let test = FlatExpr::binary(BinaryOp::Eq, i.clone(), here);
                guard = Some(match guard {
                    Some(g) => FlatExpr::binary(BinaryOp::And, g, test),
                    None => test,
                });
            }
        }
    }
    Some((guard?, position))
}
