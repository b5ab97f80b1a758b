//! The values of the clock operators once the partitions have clocks: inside a clocked
//! partition `previous(x)` is `pre(x)` (x changes only at ticks, so its left limit at a
//! tick is its value at the previous tick), `sample(u, c)` is `u` at the tick, `hold`,
//! `noClock` and the sub-clock operators are their argument's latest value (a clocked
//! variable keeps it between its ticks), `interval()` the constant interval and
//! `firstTick()` whether this tick is the first. Outside, `hold(y)` is `y`.
//!
//! Reads expressions and clocks; returns rewritten expressions.

use super::scan::{Clock, clocked_sample};
use super::ticks::Rat;
use crate::flat::{BuiltinCall as B, FlatExpr};
use crate::syntax::ast::BinaryOp;

/// `r` intervals of the base clock `base`, in seconds.
pub(super) fn seconds(base: &FlatExpr, r: Rat) -> FlatExpr {
    if r == Rat::ONE {
        return base.clone();
    }
    if r.num == 0 {
        return FlatExpr::real(0.0);
    }
    let scaled = FlatExpr::binary(BinaryOp::Mul, base.clone(), FlatExpr::real(r.num as f64));
    if r.den == 1 {
        return scaled;
    }
    FlatExpr::binary(BinaryOp::Div, scaled, FlatExpr::real(r.den as f64))
}

/// `sample(start, interval)` of chapter 3, true at the ticks of `clock`.
pub(super) fn ticking(clock: &Clock) -> FlatExpr {
    let start = seconds(&clock.base, clock.ticks.start);
    let interval = seconds(&clock.base, clock.ticks.interval);
    FlatExpr::Builtin(B::Sample, vec![start, interval])
}

/// Rewrites `e`, an expression of a partition on `own`, in place.
pub(super) fn clocked(e: &mut FlatExpr, own: &Clock) {
    if let Some((u, _)) = clocked_sample(e) {
        let mut u = u.clone();
        continuous(&mut u);
        *e = u;
        return;
    }
    match e {
        FlatExpr::Builtin(B::Previous, args) if args.len() == 1 => {
            let mut x = args.remove(0);
            clocked(&mut x, own);
            *e = FlatExpr::Builtin(B::Pre, vec![x]);
        }
        FlatExpr::Builtin(
            B::Hold | B::NoClock | B::SubSample | B::SuperSample | B::ShiftSample | B::BackSample,
            args,
        ) if !args.is_empty() => {
            let mut u = args.remove(0);
            clocked(&mut u, own);
            *e = u;
        }
        FlatExpr::Builtin(B::Interval, _) => {
            *e = seconds(&own.base, own.ticks.interval);
        }
        FlatExpr::Builtin(B::FirstTick, _) => {
            // Ticks are scheduled time events, so `time` is exactly the tick's instant:
            // half an interval separates the first from the second.
            let half = Rat::new(1, 2).and_then(|h| own.ticks.interval.mul(h));
            let end = half
                .and_then(|h| own.ticks.start.add(h))
                .unwrap_or(own.ticks.start);
            let before = FlatExpr::binary(BinaryOp::Lt, FlatExpr::Time, seconds(&own.base, end));
            *e = FlatExpr::Builtin(B::NoEvent, vec![before]);
        }
        _ => e.for_each_child_mut(|c| clocked(c, own)),
    }
}

/// Rewrites `e`, an expression where time is continuous, in place: `hold(y)` is `y`.
pub(super) fn continuous(e: &mut FlatExpr) {
    match e {
        FlatExpr::Builtin(B::Hold, args) if args.len() == 1 => {
            let mut y = args.remove(0);
            continuous(&mut y);
            *e = y;
        }
        _ => e.for_each_child_mut(continuous),
    }
}

/// The variables `e` reads at this tick: not those under `pre`.
pub(super) fn reads_now(e: &FlatExpr, out: &mut Vec<crate::flat::VarId>) {
    match e {
        FlatExpr::Builtin(B::Pre, _) => {}
        FlatExpr::Var(v) => out.push(*v),
        _ => e.for_each_child(|c| reads_now(c, out)),
    }
}
