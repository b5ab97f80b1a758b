//! The synchronous language elements (spec 16): clocks with a known period, the clock
//! operators, clocked when-clauses and clock inference, mapped onto the time events the
//! runtime already has.
//!
//! Reads the flat equations and the bindings of variables once the connection equations
//! are made; replaces the equations of the clocked partitions (and the bindings among them)
//! by one when-clause per base clock, writes `hold(y)` elsewhere as `y`, and adds errors:
//! E0429-E0433 for the rules of chapter 16 and E0405 for the clocks not supported yet
//! (event clocks, solver clocks, varying intervals, inferred factors). A model without
//! clock operators is left as it is.
//!
//! Why this mapping is the spec's meaning: a periodic clock with a parameter interval ticks
//! at `start + k*interval`, exactly the instants of `sample(start, interval)`, which the
//! runtime schedules as time events (never searched for). At a tick the partition's
//! equations are solved like a when-clause's body; their variables keep their value between
//! ticks, which is what `hold` returns, and `pre(x)` at a tick is the value at the previous
//! tick, which is what `previous` returns. Sub-clocks of one base clock tick on a rational
//! grid of it (`ticks`), so coinciding ticks coincide exactly.

mod emit;
mod partition;
mod rewrite;
mod scan;
mod ticks;

use super::Instantiator;
use crate::flat::{EquationKind, FlatExpr, FlatModel, Origin, VarId};
use crate::instantiate::rules::Rule;
use partition::{Item, Partitions};
use scan::{Fault, Scan, Scanner, is_clock, mentions_clocks};

impl<'a> Instantiator<'a> {
    /// Rewrites the clocked partitions of the flat model (see the module's comment).
    pub(super) fn lower_clocks(&mut self) {
        for (fault, origin) in lower(&mut self.flat.model) {
            match fault {
                Fault::Unsupported(what) => self.unsupported(&what, origin.span),
                Fault::Rule(rule, message) => self.broken(rule, message, origin.span),
            }
        }
    }
}

/// Where an item of clock inference came from.
enum Source {
    Equation(usize),
    Binding(VarId),
    /// The body of a clocked when-equation (its index).
    WhenBody(usize),
}

/// The items of clock inference: each with its two sides and its source.
struct Found {
    items: Vec<Item>,
    sides: Vec<(FlatExpr, FlatExpr)>,
    sources: Vec<Source>,
    /// The equations that are not items (if-, when-, flow equations, asserts...).
    others: Vec<usize>,
    faults: Vec<(Fault, Origin)>,
}

fn uses_clocks(model: &FlatModel) -> bool {
    let bindings = model.variables.iter().filter_map(|v| v.binding.as_ref());
    let mut any = bindings.into_iter().any(mentions_clocks);
    for eq in &model.equations {
        super::rules::equation_exprs(&eq.kind, &mut |e| any |= mentions_clocks(e));
    }
    any
}

fn unsupported(what: &str) -> Fault {
    Fault::Unsupported(what.to_string())
}

/// The equations `a = b`, the bindings of variables and the bodies of clocked
/// when-equations, scanned.
fn collect(model: &FlatModel, scanner: &Scanner) -> Found {
    let mut found = Found {
        items: Vec::new(),
        sides: Vec::new(),
        sources: Vec::new(),
        others: Vec::new(),
        faults: Vec::new(),
    };
    let push =
        |found: &mut Found, lhs: &FlatExpr, rhs: &FlatExpr, scan: Scan, origin: &Origin, source| {
            found.items.push(Item {
                scan,
                origin: origin.clone(),
            });
            found.sides.push((lhs.clone(), rhs.clone()));
            found.sources.push(source);
        };
    for (i, var) in model.variables.iter().enumerate() {
        let lhs = FlatExpr::Var(VarId(i as u32));
        match &var.binding {
            Some(binding) if scanner.varying(&lhs) => {
                let mut scan = Scan::default();
                scanner.expr(&lhs, &mut scan);
                scanner.expr(binding, &mut scan);
                push(
                    &mut found,
                    &lhs,
                    binding,
                    scan,
                    &var.origin,
                    Source::Binding(VarId(i as u32)),
                );
            }
            _ => {}
        }
    }
    for (i, eq) in model.equations.iter().enumerate() {
        match &eq.kind {
            EquationKind::Equal(a, b) => {
                let mut scan = Scan::default();
                scanner.expr(a, &mut scan);
                scanner.expr(b, &mut scan);
                push(&mut found, a, b, scan, &eq.origin, Source::Equation(i));
            }
            EquationKind::When { branches } if branches.iter().any(|(c, _)| is_clock(c)) => {
                let [(clock, body)] = branches.as_slice() else {
                    let what = "`elsewhen` in a clocked when-clause `when c then`";
                    found.faults.push((unsupported(what), eq.origin.clone()));
                    continue;
                };
                for e in body {
                    let EquationKind::Equal(a, b) = &e.kind else {
                        let what = "equations other than `a = b` in a clocked when-clause";
                        found.faults.push((unsupported(what), e.origin.clone()));
                        continue;
                    };
                    let mut scan = Scan::default();
                    scanner.named_clock(clock, &mut scan);
                    scanner.expr(a, &mut scan);
                    scanner.expr(b, &mut scan);
                    push(&mut found, a, b, scan, &e.origin, Source::WhenBody(i));
                }
            }
            _ => found.others.push(i),
        }
    }
    found
}

/// Infers the clocks and rewrites the model; gives the faults found.
fn lower(model: &mut FlatModel) -> Vec<(Fault, Origin)> {
    if !uses_clocks(model) {
        return Vec::new();
    }
    let scanner = Scanner { model };
    let found = collect(model, &scanner);
    let mut faults = found.faults;
    // A clock that is not supported yet leaves its partition without a clock: the missing
    // clock and what follows from it would only repeat that error.
    faults.extend(found.items.iter().flat_map(|item| {
        let faults = item.scan.faults.iter().cloned();
        faults.map(|f| (f, item.origin.clone()))
    }));
    if !faults.is_empty() {
        return faults;
    }
    let mut parts = Partitions::new(model.variables.len());
    let mut inf = partition::infer(model, &found.items, &mut parts);
    faults.append(&mut inf.faults);
    let name = |v: u32| model.variables[v as usize].name.clone();
    for (root, part) in &inf.parts {
        if part.clock.is_none() {
            let message = format!(
                "no clock reaches the clocked partition of `{}`: name one with `sample(u, Clock(...))` or `when Clock(...) then`",
                name(*root)
            );
            let origin = part.origin.clone().unwrap_or_default();
            faults.push((Fault::Rule(Rule::ClockMissing, message), origin));
        }
    }
    let mut clocked_items = vec![false; found.items.len()];
    let mut equations = Vec::new();
    for (i, item) in found.items.iter().enumerate() {
        let root = item.scan.direct.first().map(|v| parts.find(*v));
        check_held(&item.scan, &inf, &mut parts, &item.origin, &mut faults);
        let Some(part) = root.and_then(|r| inf.parts.get(&r)) else {
            if item.scan.clocked {
                let message = "a clock operator in an equation that reads no variable, so no partition holds it".to_string();
                faults.push((
                    Fault::Rule(Rule::ClockMissing, message),
                    item.origin.clone(),
                ));
            }
            continue;
        };
        clocked_items[i] = true;
        if item.scan.der {
            let message = format!(
                "the partition of `{}` is clocked and has an equation with `der`: a clocked variable is read where time is continuous without `hold`",
                name(root.unwrap_or_default())
            );
            faults.push((
                Fault::Rule(Rule::ClockedInContinuous, message),
                item.origin.clone(),
            ));
        }
        if let Some(clock) = &part.clock {
            let (lhs, rhs) = found.sides[i].clone();
            equations.push((
                lhs,
                rhs,
                clock.clone(),
                item.origin.clone(),
                item.scan.direct.clone(),
            ));
        }
    }
    check_others(
        model,
        &scanner,
        &found.others,
        &inf,
        &mut parts,
        &mut faults,
    );
    if !faults.is_empty() {
        // Orienting equations of a partition that breaks a rule would only add to it.
        return faults;
    }
    let whens = match emit::orient(equations).and_then(emit::when_clauses) {
        Ok(whens) => whens,
        Err(fault) => {
            faults.push(fault);
            Vec::new()
        }
    };
    if faults.is_empty() {
        apply(model, &found.sources, &clocked_items, whens);
    }
    faults
}

/// The arguments of `hold` and `noClock` are clocked (E0433 otherwise).
fn check_held(
    scan: &Scan,
    inf: &partition::Inference,
    parts: &mut Partitions,
    origin: &Origin,
    faults: &mut Vec<(Fault, Origin)>,
) {
    for vars in &scan.held {
        let clocked = vars
            .first()
            .is_some_and(|v| inf.parts.contains_key(&parts.find(*v)));
        if !clocked {
            let message = "`hold` or `noClock` of an expression that is not clocked".to_string();
            faults.push((Fault::Rule(Rule::ClockMissing, message), origin.clone()));
        }
    }
}

/// The if-, when- and other equations that are not items read clocked variables only
/// through `hold` (E0432) and hold no other clock operator.
fn check_others(
    model: &FlatModel,
    scanner: &Scanner,
    others: &[usize],
    inf: &partition::Inference,
    parts: &mut Partitions,
    faults: &mut Vec<(Fault, Origin)>,
) {
    for &i in others {
        let eq = &model.equations[i];
        let mut scan = Scan::default();
        super::rules::equation_exprs(&eq.kind, &mut |e| scanner.expr(e, &mut scan));
        if let EquationKind::FlowSum(terms) = &eq.kind {
            scan.direct.extend(terms.iter().map(|(_, v)| *v));
        }
        check_held(&scan, inf, parts, &eq.origin, faults);
        if scan.clocked || !scan.derived.is_empty() {
            let what = "clock operators other than `hold` in if-, when- and other equations that are not `a = b`";
            faults.push((unsupported(what), eq.origin.clone()));
        }
        let clocked = scan
            .direct
            .iter()
            .find(|v| inf.parts.contains_key(&parts.find(**v)));
        if let Some(v) = clocked {
            let message = format!(
                "the clocked variable `{}` is read by an if-, when- or connection equation, where time is continuous: read it through `hold`",
                model.variable(*v).name
            );
            faults.push((
                Fault::Rule(Rule::ClockedInContinuous, message),
                eq.origin.clone(),
            ));
        }
    }
}

/// Replaces the clocked items by the when-clauses and writes `hold(y)` as `y` elsewhere.
fn apply(
    model: &mut FlatModel,
    sources: &[Source],
    clocked: &[bool],
    whens: Vec<crate::flat::Equation>,
) {
    let mut dropped = vec![false; model.equations.len()];
    for (source, clocked) in sources.iter().zip(clocked) {
        match source {
            Source::Equation(i) if *clocked => dropped[*i] = true,
            Source::WhenBody(i) => dropped[*i] = true,
            Source::Binding(v) if *clocked => model.variables[v.0 as usize].binding = None,
            _ => {}
        }
    }
    let mut kept: Vec<crate::flat::Equation> = std::mem::take(&mut model.equations)
        .into_iter()
        .zip(dropped)
        .filter_map(|(eq, dropped)| (!dropped).then_some(eq))
        .collect();
    for eq in &mut kept {
        super::stream::for_each_expr(&mut eq.kind, &rewrite::continuous);
    }
    for var in &mut model.variables {
        if let Some(b) = &mut var.binding {
            rewrite::continuous(b);
        }
    }
    kept.extend(whens);
    model.equations = kept;
}
