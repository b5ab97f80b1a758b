//! Clock inference (spec 16.7): the partitions of the equations (connected by the variables
//! they read outside sampling and sub-clock operators), which of them are clocked, and the
//! clock of each, propagated both ways through `subSample`, `superSample`, `shiftSample`
//! and `backSample` from the clocks named by `sample(u, c)` and `when c`.
//!
//! Reads the scans of the equations; gives the partitions with their clocks and the faults
//! (E0429 two clocks on one partition, E0432 a clocked partition with continuous-time
//! equations, E0433 a clock operator whose partition no clock reaches).

use super::scan::{Clock, Fault, Scan};
use super::ticks::Derive;
use crate::flat::{FlatModel, Origin, VarId};
use crate::instantiate::rules::Rule;
use std::collections::BTreeMap;

/// The partitions of the variables: a union-find over their indices.
pub(super) struct Partitions {
    parent: Vec<u32>,
}

impl Partitions {
    pub fn new(n: usize) -> Partitions {
        Partitions {
            parent: (0..n as u32).collect(),
        }
    }

    pub fn find(&mut self, v: VarId) -> u32 {
        let mut x = v.0;
        while self.parent[x as usize] != x {
            let up = self.parent[self.parent[x as usize] as usize];
            self.parent[x as usize] = up;
            x = up;
        }
        x
    }

    pub fn join(&mut self, vars: &[VarId]) {
        if let Some((first, rest)) = vars.split_first() {
            for v in rest {
                let root = self.find(*first);
                let other = self.find(*v);
                // The smaller index is the root, so the result does not depend on order.
                let (keep, gone) = (root.min(other), root.max(other));
                self.parent[gone as usize] = keep;
                self.parent[root as usize] = keep;
            }
        }
    }
}

/// One equation, binding or body equation of a clocked when, with what it says of clocks.
pub(super) struct Item {
    pub scan: Scan,
    pub origin: Origin,
}

/// What inference found about one clocked partition.
#[derive(Default)]
pub(super) struct Part {
    pub clock: Option<Clock>,
    /// Where the partition was first seen to be clocked, for its errors.
    pub origin: Option<Origin>,
}

/// The clocked partitions by root, with their clocks where inference found them.
pub(super) struct Inference {
    pub parts: BTreeMap<u32, Part>,
    pub faults: Vec<(Fault, Origin)>,
}

struct Edge {
    target: u32,
    source: u32,
    derive: Derive,
    origin: Origin,
}

fn rule(rule: Rule, message: String) -> Fault {
    Fault::Rule(rule, message)
}

/// Joins the partitions the items make, then infers the clock of every clocked partition.
pub(super) fn infer(model: &FlatModel, items: &[Item], parts: &mut Partitions) -> Inference {
    for item in items {
        parts.join(&item.scan.direct);
        for (_, vars) in &item.scan.derived {
            parts.join(vars);
        }
        for vars in &item.scan.held {
            parts.join(vars);
        }
    }
    let mut inf = Inference {
        parts: BTreeMap::new(),
        faults: Vec::new(),
    };
    let mut edges = Vec::new();
    for item in items {
        let Some(&first) = item.scan.direct.first() else {
            continue;
        };
        let root = parts.find(first);
        if item.scan.clocked {
            let part = inf.parts.entry(root).or_default();
            part.origin.get_or_insert_with(|| item.origin.clone());
        }
        for clock in &item.scan.clocks {
            set_clock(&mut inf, root, clock.clone(), &item.origin, model);
        }
        for (derive, vars) in &item.scan.derived {
            let Some(&arg) = vars.first() else {
                let message =
                    "the argument of a sub-clock operator reads no variable, so it has no clock"
                        .to_string();
                inf.faults
                    .push((rule(Rule::ClockMissing, message), item.origin.clone()));
                continue;
            };
            let source = parts.find(arg);
            let part = inf.parts.entry(source).or_default();
            part.origin.get_or_insert_with(|| item.origin.clone());
            edges.push(Edge {
                target: root,
                source,
                derive: *derive,
                origin: item.origin.clone(),
            });
        }
    }
    propagate(&mut inf, &edges, model);
    inf
}

/// Gives `root` the clock `clock`, or records the conflict with the clock it has.
fn set_clock(inf: &mut Inference, root: u32, clock: Clock, origin: &Origin, model: &FlatModel) {
    let part = inf.parts.entry(root).or_default();
    part.origin.get_or_insert_with(|| origin.clone());
    match &part.clock {
        None => part.clock = Some(clock),
        Some(known) if *known == clock => {}
        Some(known) => {
            let message = format!(
                "the partition of `{}` has two clocks: {} and {}",
                model.variables[root as usize].name,
                describe(model, known),
                describe(model, &clock)
            );
            inf.faults
                .push((rule(Rule::ClockConflict, message), origin.clone()));
        }
    }
}

/// Spreads the clocks along the sub-clock relations until nothing changes; relations
/// between two known clocks must agree.
fn propagate(inf: &mut Inference, edges: &[Edge], model: &FlatModel) {
    for _ in 0..=edges.len() {
        let mut changed = false;
        for e in edges {
            let source = inf.parts.get(&e.source).and_then(|p| p.clock.clone());
            let target = inf.parts.get(&e.target).and_then(|p| p.clock.clone());
            match (source, target) {
                (Some(s), None) => {
                    if let Some(ticks) = s.ticks.derived(e.derive) {
                        let clock = Clock {
                            base: s.base,
                            ticks,
                        };
                        set_clock(inf, e.target, clock, &e.origin, model);
                        changed = true;
                    }
                }
                (None, Some(t)) => {
                    if let Some(ticks) = t.ticks.source(e.derive) {
                        let clock = Clock {
                            base: t.base,
                            ticks,
                        };
                        set_clock(inf, e.source, clock, &e.origin, model);
                        changed = true;
                    }
                }
                _ => {}
            }
        }
        if !changed {
            break;
        }
    }
    for e in edges {
        let source = inf.parts.get(&e.source).and_then(|p| p.clock.clone());
        if let Some(s) = source
            && let Some(ticks) = s.ticks.derived(e.derive)
        {
            let clock = Clock {
                base: s.base,
                ticks,
            };
            set_clock(inf, e.target, clock, &e.origin, model);
        }
    }
}

/// A clock in words: its base interval as written and its ticks.
pub(super) fn describe(model: &FlatModel, clock: &Clock) -> String {
    let base = crate::flat::print_expr(model, &clock.base);
    let t = clock.ticks;
    let scaled = |r: super::ticks::Rat| match (r.num, r.den) {
        (0, _) => "0".to_string(),
        (1, 1) => base.to_string(),
        (n, 1) => format!("{n}*({base})"),
        (n, d) => format!("{n}/{d}*({base})"),
    };
    format!(
        "interval {} starting at {}",
        scaled(t.interval),
        scaled(t.start)
    )
}
