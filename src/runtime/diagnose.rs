//! After a run failed: finding the equation that first produced a value that is not finite,
//! and the elementary functions whose argument left their domain. Reads the compiled model
//! and the DAE's expression graph; changes only the evaluation state's slots (it
//! re-evaluates the system at the failing state), so it runs once, for the report.

use super::compile::slot_of;
use super::system::System;
use crate::symbolic::{Ctx, ExprGraph, ExprId, Fn1, Mode, Node, Step, Tape, reachable};

/// Where evaluating the system at a state first produced NaN or infinity.
#[derive(Clone, Debug, PartialEq)]
pub struct NonFiniteSite {
    /// The equations of the block that produced it: one for an explicit assignment, all of
    /// an implicit or torn block's.
    pub equations: Vec<usize>,
    /// The explicit assignment's slot and solved expression (`None` for a block).
    pub assignment: Option<(u32, ExprId)>,
}

/// An elementary function called outside its domain: `sqrt(-1)`, `log(0)`, `asin(2)`,
/// `(-8)^0.5`.
#[derive(Clone, Debug, PartialEq)]
pub struct DomainViolation {
    pub function: &'static str,
    pub argument: ExprId,
    pub value: f64,
}

impl System {
    /// Evaluates the system at `(t, x)` segment by segment and returns the first explicit
    /// assignment whose value is not finite while everything before it was, or the first
    /// implicit block that fails or leaves a value that is not finite.
    pub fn locate_non_finite(&mut self, t: f64, x: &[f64]) -> Option<NonFiniteSite> {
        self.set_states(x);
        for i in 0..self.model.segments.len() {
            let segment = &self.model.segments[i];
            if !segment.tear_slots.is_empty() {
                let failed = self.newton(i, t, Mode::Continuous).is_err();
                let segment = &self.model.segments[i];
                let bad = assigned_slots(&segment.steps)
                    .chain(segment.tear_slots.iter().copied())
                    .any(|s| !self.values[s as usize].is_finite());
                if failed || bad {
                    return Some(NonFiniteSite {
                        equations: segment.equations.clone(),
                        assignment: None,
                    });
                }
                continue;
            }
            let _ = self.run_segment(i, t, Mode::Continuous, None);
            let segment = &self.model.segments[i];
            for (k, step) in segment.steps.iter().enumerate() {
                let Step::Assign { slot, expr } = *step else {
                    continue;
                };
                if !self.values[slot as usize].is_finite() {
                    return Some(NonFiniteSite {
                        equations: segment.equations.get(k).copied().into_iter().collect(),
                        assignment: Some((slot, expr)),
                    });
                }
            }
        }
        None
    }

    /// The current value of every expression in `exprs` (relations computed, delays taken
    /// at their current input), for a report; `None` where the expression cannot be
    /// compiled.
    pub fn values_of(&self, graph: &ExprGraph, exprs: &[ExprId], t: f64) -> Option<Vec<f64>> {
        let steps: Vec<Step> = exprs
            .iter()
            .enumerate()
            .map(|(i, e)| Step::Output {
                index: i as u32,
                expr: *e,
            })
            .collect();
        let tape = Tape::compile(graph, &steps, &slot_of(self.n())).ok()?;
        let mut values = self.values.clone();
        let mut outputs = vec![0.0; exprs.len()];
        let mut relations = vec![false; tape.relations().len()];
        let samples = vec![false; tape.samples().len()];
        let mut delay = |_: u32, input: f64, _: f64| input;
        let mut call = |f: u32, a: &[f64]| self.model.functions.call(f, a);
        let mut ctx = Ctx::new(
            t,
            Mode::Event,
            &mut relations,
            &samples,
            &mut delay,
            &mut call,
        )
        .with_phase(self.initial, self.terminal);
        let mut scratch = tape.scratch();
        tape.eval(&mut scratch, &mut values, &mut outputs, &mut ctx)
            .ok()?;
        Some(outputs)
    }

    /// The calls of `sqrt`, `log`, `log10`, `asin`, `acos` and of `^` inside `roots` whose
    /// argument is outside the function's domain at the current values.
    pub fn domain_violations(
        &self,
        graph: &ExprGraph,
        roots: &[ExprId],
        t: f64,
    ) -> Vec<DomainViolation> {
        let candidates: Vec<(&'static str, ExprId, Option<ExprId>)> = reachable(graph, roots)
            .into_iter()
            .filter_map(|id| domain_candidate(graph.node(id)))
            .collect();
        let exprs: Vec<ExprId> = candidates
            .iter()
            .flat_map(|(_, a, b)| std::iter::once(*a).chain(*b))
            .collect();
        let Some(values) = self.values_of(graph, &exprs, t) else {
            return Vec::new();
        };
        let mut values = values.into_iter();
        let mut out = Vec::new();
        for (function, argument, exponent) in candidates {
            let value = values.next().unwrap_or(f64::NAN);
            let exponent = exponent.map(|_| values.next().unwrap_or(f64::NAN));
            if outside_domain(function, value, exponent) {
                out.push(DomainViolation {
                    function,
                    argument,
                    value,
                });
            }
        }
        out
    }
}

/// The value slots written by a segment's assignments.
fn assigned_slots(steps: &[Step]) -> impl Iterator<Item = u32> + '_ {
    steps.iter().filter_map(|s| match s {
        Step::Assign { slot, .. } => Some(*slot),
        Step::Output { .. } => None,
    })
}

/// A function with a restricted domain: its name, its argument and (for `^`) the exponent.
fn domain_candidate(node: &Node) -> Option<(&'static str, ExprId, Option<ExprId>)> {
    match node {
        Node::Fn1(f, a) => {
            let name = match f {
                Fn1::Sqrt => "sqrt",
                Fn1::Log => "log",
                Fn1::Log10 => "log10",
                Fn1::Asin => "asin",
                Fn1::Acos => "acos",
                _ => return None,
            };
            Some((name, *a, None))
        }
        Node::Pow(base, exponent) => Some(("^", *base, Some(*exponent))),
        _ => None,
    }
}

fn outside_domain(function: &str, x: f64, exponent: Option<f64>) -> bool {
    match function {
        "sqrt" => x < 0.0,
        "log" | "log10" => x <= 0.0,
        "asin" | "acos" => !(-1.0..=1.0).contains(&x),
        // A negative base has a real power only for integer exponents; 0 to a negative
        // power is infinite.
        _ => exponent.is_some_and(|e| (x < 0.0 && e.fract() != 0.0) || (x == 0.0 && e < 0.0)),
    }
}

#[cfg(test)]
mod tests {
    use super::outside_domain;

    #[test]
    fn domains_of_the_elementary_functions() {
        assert!(outside_domain("sqrt", -1e-300, None));
        assert!(!outside_domain("sqrt", 0.0, None));
        assert!(outside_domain("log", 0.0, None));
        assert!(!outside_domain("log10", 1e-300, None));
        assert!(outside_domain("acos", 1.0 + 1e-12, None));
        assert!(!outside_domain("asin", -1.0, None));
        assert!(outside_domain("^", -8.0, Some(0.5)));
        assert!(!outside_domain("^", -8.0, Some(3.0)));
        assert!(outside_domain("^", 0.0, Some(-1.0)));
        assert!(!outside_domain("^", 2.0, Some(-0.5)));
    }
}
