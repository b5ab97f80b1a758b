//! The potentially present elements of expandable connectors (spec 9.1.3): an element of
//! a bus whose connection set holds only elements of buses, none of them named in an
//! equation or a binding, is not present, so it is no variable of the flat model (a
//! declared element nothing reaches, or one that bus-to-bus connects alone join). The
//! connection sets are made without them; once the connection equations are made, those
//! variables are dropped and the rest renumbered everywhere they are named (equations,
//! attributes and bindings, the structural parameters, the instance tree's variables, the
//! joins).
//!
//! Reads and rewrites the flat model, `var_of` and the connection sets.

use std::collections::BTreeSet;

use crate::flat::{EquationKind, FlatExpr, VarId};
use crate::syntax::ast::ClassKind;

use super::Instantiator;
use super::connection_sets::{ConnectionSets, Join};
use super::stream::for_each_expr;
use super::tree::{InstanceId, InstanceKind};

impl<'a> Instantiator<'a> {
    pub(crate) fn drop_absent_bus_elements(&mut self, absent: &BTreeSet<usize>) {
        if absent.is_empty() {
            return;
        }
        let mut renumbered = Vec::with_capacity(self.flat.model.variables.len());
        let mut next = 0u32;
        for k in 0..self.flat.model.variables.len() {
            renumbered.push((!absent.contains(&k)).then(|| {
                next += 1;
                VarId(next - 1)
            }));
        }
        let map = |v: VarId| renumbered[v.0 as usize].unwrap_or(v);
        let rewrite = |e: &mut FlatExpr| renumber(e, &map);
        let model = &mut self.flat.model;
        for equation in model
            .equations
            .iter_mut()
            .chain(&mut model.initial_equations)
        {
            renumber_equation(&mut equation.kind, &rewrite, &map);
        }
        for variable in &mut model.variables {
            let a = &mut variable.attributes;
            let values = [&mut variable.binding, &mut a.min, &mut a.max, &mut a.start];
            values
                .into_iter()
                .chain([&mut a.nominal])
                .flatten()
                .for_each(&rewrite);
        }
        let mut k = 0;
        model.variables.retain(|_| {
            k += 1;
            !absent.contains(&(k - 1))
        });
        model.structural = std::mem::take(&mut model.structural)
            .into_iter()
            .filter(|(v, _)| !absent.contains(&(v.0 as usize)))
            .map(|(v, what)| (map(v), what))
            .collect();
        for var in self.tree.var_of.iter_mut() {
            *var = var.and_then(|v| renumbered[v.0 as usize]);
        }
        let joins: Vec<Join> = (self.wiring.sets.joins().iter())
            .map(|j| Join {
                a: (map(j.a.0), j.a.1),
                b: (map(j.b.0), j.b.1),
                ..*j
            })
            .collect();
        self.wiring.sets = ConnectionSets::of(joins);
        self.flat.element_cache.clear();
        self.flat.record_cache.clear();
    }

    /// The flat variables of elements of expandable connectors that no equation or binding
    /// names and that these joins connect to nothing but such elements.
    pub(crate) fn absent_bus_elements(&self, joins: &[Join]) -> BTreeSet<usize> {
        let mut in_bus = BTreeSet::new();
        for (k, var) in self.tree.var_of.iter().enumerate() {
            if let Some(v) = var
                && self.in_expandable(InstanceId(k as u32))
            {
                in_bus.insert(v.0 as usize);
            }
        }
        if in_bus.is_empty() {
            return in_bus;
        }
        let mut used = Vec::new();
        let model = &self.flat.model;
        for equation in model.equations.iter().chain(&model.initial_equations) {
            equation_variables(&equation.kind, &mut used);
        }
        for variable in &model.variables {
            let a = &variable.attributes;
            let values = [&variable.binding, &a.min, &a.max, &a.start, &a.nominal];
            values
                .into_iter()
                .flatten()
                .for_each(|e| e.variables(&mut used));
        }
        let used: BTreeSet<usize> = used.into_iter().map(|v| v.0 as usize).collect();
        let reached = |(v, _): &(VarId, bool)| {
            let k = v.0 as usize;
            !in_bus.contains(&k) || used.contains(&k)
        };
        let mut present = used.clone();
        for set in ConnectionSets::of(joins.to_vec()).sets() {
            if set.elements.iter().any(reached) {
                present.extend(set.elements.iter().map(|(v, _)| v.0 as usize));
            }
        }
        in_bus.retain(|k| !present.contains(k));
        in_bus
    }

    /// Whether an instance is, or lies inside, an expandable connector (also used by the
    /// connection rules: a bus variable takes its causality from what it connects to).
    pub(crate) fn in_expandable(&self, id: InstanceId) -> bool {
        let mut at = Some(id);
        while let Some(p) = at {
            if let InstanceKind::Composite { class, .. } = self.instance(p).kind
                && self
                    .library
                    .def(class)
                    .is_some_and(|d| d.kind == ClassKind::ExpandableConnector)
            {
                return true;
            }
            at = self.instance(p).parent;
        }
        false
    }
}

fn renumber(e: &mut FlatExpr, map: &impl Fn(VarId) -> VarId) {
    match e {
        FlatExpr::Var(v) => *v = map(*v),
        _ => e.for_each_child_mut(|c| renumber(c, map)),
    }
}

/// The expressions of an equation, and the variables it names outside them (the terms of a
/// flow sum, the target of `reinit`), nested equations included.
fn renumber_equation(
    kind: &mut EquationKind,
    rewrite: &impl Fn(&mut FlatExpr),
    map: &impl Fn(VarId) -> VarId,
) {
    for_each_expr(kind, rewrite);
    renumber_equation_vars(kind, map);
}

/// The variables named outside expressions in nested equations (their expressions are
/// rewritten by `for_each_expr` already).
fn renumber_equation_vars(kind: &mut EquationKind, map: &impl Fn(VarId) -> VarId) {
    match kind {
        EquationKind::FlowSum(terms) => terms.iter_mut().for_each(|(_, v)| *v = map(*v)),
        EquationKind::Reinit(v, _) => *v = map(*v),
        EquationKind::If {
            branches,
            otherwise,
        } => {
            let nested = branches.iter_mut().flat_map(|(_, b)| b).chain(otherwise);
            nested.for_each(|e| renumber_equation_vars(&mut e.kind, map));
        }
        EquationKind::When { branches } => {
            let nested = branches.iter_mut().flat_map(|(_, b)| b);
            nested.for_each(|e| renumber_equation_vars(&mut e.kind, map));
        }
        _ => {}
    }
}

/// Every variable an equation names, nested equations included.
fn equation_variables(kind: &EquationKind, out: &mut Vec<VarId>) {
    match kind {
        EquationKind::Equal(a, b) => {
            a.variables(out);
            b.variables(out);
        }
        EquationKind::FlowSum(terms) => out.extend(terms.iter().map(|(_, v)| *v)),
        EquationKind::If {
            branches,
            otherwise,
        } => {
            for (c, b) in branches {
                c.variables(out);
                b.iter().for_each(|e| equation_variables(&e.kind, out));
            }
            otherwise
                .iter()
                .for_each(|e| equation_variables(&e.kind, out));
        }
        EquationKind::When { branches } => {
            for (c, b) in branches {
                c.variables(out);
                b.iter().for_each(|e| equation_variables(&e.kind, out));
            }
        }
        EquationKind::Reinit(v, e) => {
            out.push(*v);
            e.variables(out);
        }
        EquationKind::Assert {
            condition, message, ..
        } => {
            condition.variables(out);
            message.variables(out);
        }
        EquationKind::Terminate(e) => e.variables(out),
    }
}
