//! The arguments of `delay` and `sample` that fix a bound when compiling (spec 3.7.4,
//! 3.7.5): `delay(e, delayTime)` needs a parameter
//! expression as its delay time, `delay(e, delayTime, delayMax)` one as its maximum, and
//! `sample(start, interval)` parameter expressions for both. A parameter expression reads
//! literals, parameters and constants only: no variable and no `time`.
//!
//! Reads the flat equations and bindings; adds errors.

use super::Rule;
use super::values::{equation_exprs, visit};
use crate::flat::{BuiltinCall, FlatExpr, Variability};
use crate::instantiate::Instantiator;
use crate::syntax::ast::Span;

impl<'a> Instantiator<'a> {
    pub(super) fn call_bound_rules(&mut self) {
        let mut found = Vec::new();
        let model = &self.flat.model;
        let bindings = (model.variables.iter()).filter_map(|v| {
            let binding = v.binding.as_ref()?;
            Some((binding, v.origin.span))
        });
        let mut exprs: Vec<(&FlatExpr, Span)> = bindings.collect();
        for eq in model.equations.iter().chain(&model.initial_equations) {
            let span = eq.origin.span;
            equation_exprs(&eq.kind, &mut |e| exprs.push((e, span)));
        }
        for (e, span) in exprs {
            visit(e, &mut |e| {
                if let Some(message) = self.bound_fault(e) {
                    found.push((message, span));
                }
            });
        }
        for (message, span) in found {
            self.broken(Rule::CallBoundVariable, message, span);
        }
    }

    /// What is wrong with the bounds of a `delay` or `sample` call, if it is one.
    fn bound_fault(&self, e: &FlatExpr) -> Option<String> {
        let (what, bound) = match e {
            FlatExpr::Builtin(BuiltinCall::Delay, args) if args.len() == 2 => {
                ("the delay time of `delay(expr, delayTime)`", &args[1])
            }
            FlatExpr::Builtin(BuiltinCall::Delay, args) if args.len() == 3 => (
                "the maximum delay of `delay(expr, delayTime, delayMax)`",
                &args[2],
            ),
            // `sample(u, c)` of a clock (spec 16.5.1) samples a value; it has no bounds.
            FlatExpr::Builtin(BuiltinCall::Sample, args)
                if args.len() == 2
                    && !matches!(
                        args[1],
                        FlatExpr::Builtin(BuiltinCall::Clock, _)
                            | FlatExpr::Builtin(
                                BuiltinCall::SubSample
                                    | BuiltinCall::SuperSample
                                    | BuiltinCall::ShiftSample
                                    | BuiltinCall::BackSample,
                                _
                            )
                    ) =>
            {
                let start = self.varying(&args[0]).map(|_| &args[0]);
                let which = if start.is_some() { "start" } else { "interval" };
                let bound = start.unwrap_or(&args[1]);
                return self
                    .varying(bound)
                    .map(|read| format!("the {which} of `sample(start, interval)` reads {read}"));
            }
            _ => return None,
        };
        self.varying(bound)
            .map(|read| format!("{what} reads {read}"))
    }

    /// What `e` reads that is not a parameter or a constant, as words, if anything.
    fn varying(&self, e: &FlatExpr) -> Option<String> {
        let mut read = None;
        visit(e, &mut |e| match e {
            FlatExpr::Time if read.is_none() => read = Some("`time`".to_string()),
            FlatExpr::Var(v) if read.is_none() => {
                let var = self.flat.model.variable(*v);
                if matches!(
                    var.variability,
                    Variability::Discrete | Variability::Continuous
                ) {
                    read = Some(format!("the variable `{}`", var.name));
                }
            }
            _ => {}
        });
        read
    }
}
