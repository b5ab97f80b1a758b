//! What one flat equation says about clocks (spec 16.7.1): the variables it reads in its own
//! partition, the clocks it names (`sample(u, c)`, `when c`), the clock operators that make
//! its partition clocked, and the partitions its sub-clock operators relate it to.
//!
//! Reads the flat model (the bindings of parameters, for the factors of the clock
//! operators); changes nothing.

use super::ticks::{Derive, Rat, Ticks};
use crate::flat::{BuiltinCall as B, FlatExpr, FlatModel, Literal, ScalarType, VarId, Variability};
use crate::instantiate::rules::Rule;
use crate::syntax::ast::{BinaryOp, UnaryOp};

/// A clock with a known period: the ticks of `ticks` in units of `base`, the interval in
/// seconds of its base clock (a parameter expression).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Clock {
    pub base: FlatExpr,
    pub ticks: Ticks,
}

/// Something about the clocks that is an error: a construct not supported yet (E0405) or
/// a broken rule of chapter 16.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Fault {
    Unsupported(String),
    Rule(Rule, String),
}

/// What one equation (or binding, or the body of a clocked when) says about clocks.
#[derive(Default)]
pub(super) struct Scan {
    /// Variables read outside the arguments of `sample`, `hold` and the sub-clock
    /// operators: in the partition of the equation.
    pub direct: Vec<VarId>,
    /// Clocks named explicitly.
    pub clocks: Vec<Clock>,
    /// A clock operator makes the partition clocked (`previous`, `sample(u)`, ...).
    pub clocked: bool,
    /// Sub-clock operators: how the clock of this partition derives from that of the
    /// partition of the argument's variables.
    pub derived: Vec<(Derive, Vec<VarId>)>,
    /// The variables of arguments of `hold` and `noClock`: their partitions are clocked.
    pub held: Vec<Vec<VarId>>,
    /// `der` appears: a continuous-time equation.
    pub der: bool,
    pub faults: Vec<Fault>,
}

fn unsupported(what: &str) -> Fault {
    Fault::Unsupported(what.to_string())
}

/// Whether `e` denotes a clock rather than a value.
pub(super) fn is_clock(e: &FlatExpr) -> bool {
    match e {
        FlatExpr::Builtin(B::Clock, _) => true,
        FlatExpr::Builtin(B::SubSample | B::SuperSample | B::ShiftSample | B::BackSample, a) => {
            a.first().is_some_and(is_clock)
        }
        _ => false,
    }
}

/// Whether `e` is one of the clock operators: a model without any is left as it is.
pub(super) fn mentions_clocks(e: &FlatExpr) -> bool {
    let own = matches!(
        e,
        FlatExpr::Builtin(
            B::Clock
                | B::Previous
                | B::Hold
                | B::Interval
                | B::FirstTick
                | B::SubSample
                | B::SuperSample
                | B::ShiftSample
                | B::BackSample
                | B::NoClock,
            _
        )
    ) || clocked_sample(e).is_some();
    let mut inside = false;
    e.for_each_child(|c| inside |= mentions_clocks(c));
    own || inside
}

/// `sample(u)` or `sample(u, c)` of a clock `c` (spec 16.5.1): the value sampled and the
/// clock, if one is given. `sample(start, interval)` of chapter 3 is not one.
pub(super) fn clocked_sample(e: &FlatExpr) -> Option<(&FlatExpr, Option<&FlatExpr>)> {
    match e {
        FlatExpr::Builtin(B::Sample, args) => match args.as_slice() {
            [u] => Some((u, None)),
            [u, c] if is_clock(c) => Some((u, Some(c))),
            _ => None,
        },
        _ => None,
    }
}

pub(super) struct Scanner<'m> {
    pub model: &'m FlatModel,
}

impl Scanner<'_> {
    pub fn expr(&self, e: &FlatExpr, scan: &mut Scan) {
        if let Some((_, clock)) = clocked_sample(e) {
            scan.clocked = true;
            if let Some(c) = clock {
                self.named_clock(c, scan);
            }
            return;
        }
        match e {
            // Parameters are known at every tick and between: they join no partitions.
            FlatExpr::Var(v) if self.varying(e) => scan.direct.push(*v),
            FlatExpr::Builtin(B::Der, _) => {
                scan.der = true;
                e.for_each_child(|c| self.expr(c, scan));
            }
            FlatExpr::Builtin(B::Previous | B::Interval | B::FirstTick, _) => {
                scan.clocked = true;
                e.for_each_child(|c| self.expr(c, scan));
            }
            FlatExpr::Builtin(B::Hold, args) => scan.held.push(self.unknowns(args)),
            FlatExpr::Builtin(B::NoClock, args) => {
                scan.clocked = true;
                scan.held.push(self.unknowns(args))
            }
            _ if is_clock(e) => scan.faults.push(unsupported(
                "clock values other than the clock of `sample(u, c)` or of `when c then`",
            )),
            FlatExpr::Builtin(
                op @ (B::SubSample | B::SuperSample | B::ShiftSample | B::BackSample),
                args,
            ) => {
                scan.clocked = true;
                match self.derive(*op, &args[1.min(args.len())..]) {
                    Ok(d) => scan
                        .derived
                        .push((d, self.unknowns(&args[..1.min(args.len())]))),
                    Err(f) => scan.faults.push(f),
                }
            }
            _ => e.for_each_child(|c| self.expr(c, scan)),
        }
    }

    /// The variables (not parameters) that `args` read.
    fn unknowns(&self, args: &[FlatExpr]) -> Vec<VarId> {
        let mut all = Vec::new();
        args.iter().for_each(|a| a.variables(&mut all));
        all.retain(|v| self.varying(&FlatExpr::Var(*v)));
        all
    }

    /// Records the clock `c` names, or why it cannot be used.
    pub fn named_clock(&self, c: &FlatExpr, scan: &mut Scan) {
        scan.clocked = true;
        match self.clock(c) {
            Ok(Some(clock)) => scan.clocks.push(clock),
            Ok(None) => {}
            Err(f) => scan.faults.push(f),
        }
    }

    /// The clock `e` denotes; `None` for `Clock()`, whose clock is inferred.
    pub fn clock(&self, e: &FlatExpr) -> Result<Option<Clock>, Fault> {
        let FlatExpr::Builtin(op, args) = e else {
            return Err(unsupported("this clock expression"));
        };
        match (op, args.as_slice()) {
            (B::Clock, []) => Ok(None),
            (B::Clock, [_, FlatExpr::Literal(Literal::String(_))]) => Err(unsupported(
                "solver clocks `Clock(c, solverMethod)` (continuous-time partitions discretised by a solver method)",
            )),
            (B::Clock, [condition, ..]) if self.is_boolean(condition) => {
                Err(unsupported("event clocks `Clock(condition)`"))
            }
            (B::Clock, [interval]) => self.base(interval.clone()),
            (B::Clock, [counter, resolution]) => {
                let seconds = FlatExpr::binary(BinaryOp::Div, counter.clone(), resolution.clone());
                self.base(seconds)
            }
            (B::SubSample | B::SuperSample | B::ShiftSample | B::BackSample, [c, factors @ ..]) => {
                let derive = self.derive(*op, factors)?;
                let Some(source) = self.clock(c)? else {
                    return Err(unsupported("sub-clocks of an inferred clock `Clock()`"));
                };
                let ticks = source.ticks.derived(derive).ok_or_else(overflow)?;
                Ok(Some(Clock {
                    base: source.base,
                    ticks,
                }))
            }
            _ => Err(unsupported("this clock expression")),
        }
    }

    fn base(&self, interval: FlatExpr) -> Result<Option<Clock>, Fault> {
        if self.varying(&interval) {
            return Err(unsupported(
                "clocks whose interval is not a parameter expression (a varying interval)",
            ));
        }
        Ok(Some(Clock {
            base: interval,
            ticks: Ticks::BASE,
        }))
    }

    /// The relation a sub-clock operator with these factors makes.
    fn derive(&self, op: B, factors: &[FlatExpr]) -> Result<Derive, Fault> {
        let int = |e: Option<&FlatExpr>, default: Option<i64>| match e {
            Some(e) => self.integer(e, 0),
            None => default,
        };
        let name = op.name();
        let known = |what: &str| {
            unsupported(&format!(
                "`{name}` whose {what} is not an Integer known when compiling (an inferred factor)"
            ))
        };
        let factor = || {
            int(factors.first(), None)
                .filter(|n| *n >= 1)
                .ok_or_else(|| known("factor"))
        };
        let shift = || {
            let k = int(factors.first(), None)
                .filter(|k| *k >= 0)
                .ok_or_else(|| known("shift"))?;
            let r = int(factors.get(1), Some(1))
                .filter(|r| *r >= 1)
                .ok_or_else(|| known("resolution"))?;
            Rat::new(k, r).ok_or_else(overflow)
        };
        Ok(match op {
            B::SubSample => Derive::Sub(factor()?),
            B::SuperSample => Derive::Super(factor()?),
            B::ShiftSample => Derive::Shift(shift()?),
            _ => Derive::Back(shift()?),
        })
    }

    /// The value of an Integer parameter expression, if it is known when compiling.
    pub fn integer(&self, e: &FlatExpr, depth: usize) -> Option<i64> {
        if depth > 32 {
            return None;
        }
        let int = |e: &FlatExpr| self.integer(e, depth + 1);
        match e {
            FlatExpr::Literal(Literal::Integer(i)) => Some(*i),
            FlatExpr::Literal(Literal::Real(x)) if x.fract() == 0.0 && x.abs() < 1e15 => {
                Some(*x as i64)
            }
            FlatExpr::Var(v) => {
                let var = self.model.variable(*v);
                let fixed = matches!(
                    var.variability,
                    Variability::Parameter | Variability::Constant
                );
                var.binding.as_ref().filter(|_| fixed).and_then(int)
            }
            FlatExpr::Unary(UnaryOp::Minus, a) => int(a)?.checked_neg(),
            FlatExpr::Binary(BinaryOp::Add, a, b) => int(a)?.checked_add(int(b)?),
            FlatExpr::Binary(BinaryOp::Sub, a, b) => int(a)?.checked_sub(int(b)?),
            FlatExpr::Binary(BinaryOp::Mul, a, b) => int(a)?.checked_mul(int(b)?),
            _ => None,
        }
    }

    /// Whether `e` reads a variable that is not a parameter or a constant, or `time`.
    pub fn varying(&self, e: &FlatExpr) -> bool {
        match e {
            FlatExpr::Time => true,
            FlatExpr::Var(v) => matches!(
                self.model.variable(*v).variability,
                Variability::Discrete | Variability::Continuous
            ),
            _ => {
                let mut any = false;
                e.for_each_child(|c| any |= self.varying(c));
                any
            }
        }
    }

    fn is_boolean(&self, e: &FlatExpr) -> bool {
        use BinaryOp::*;
        match e {
            FlatExpr::Literal(Literal::Boolean(_)) => true,
            FlatExpr::Var(v) => self.model.variable(*v).ty == ScalarType::Boolean,
            FlatExpr::Unary(UnaryOp::Not, _) => true,
            FlatExpr::Binary(Lt | Le | Gt | Ge | Eq | Ne | And | Or, ..) => true,
            FlatExpr::Builtin(B::Sample | B::Edge | B::Change | B::Initial | B::Terminal, _) => {
                true
            }
            FlatExpr::Builtin(B::Pre | B::NoEvent, a) => {
                a.first().is_some_and(|a| self.is_boolean(a))
            }
            _ => false,
        }
    }
}

fn overflow() -> Fault {
    unsupported("clock factors whose ticks overflow 64-bit rationals")
}
