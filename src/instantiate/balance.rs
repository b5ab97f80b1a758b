//! The balance check (spec 4.7): as many scalar equations as unknowns. When the totals
//! differ, every component of a model or block class is counted on its own, as the locally
//! balanced rule counts a class: its unknowns are the unbound non-parameter variables of its
//! subtree; its equations are those written in its subtree, the connection equations of the
//! `connect`s written in its subtree (sets formed from those alone, unconnected inside flows
//! zeroed), and one for each flow variable of its own connectors and each of its top-level
//! inputs, which the enclosing model provides. The deepest components whose counts differ
//! are named in the error.
//!
//! Reads the flat model, the instance tree and the joins of the connection sets; records
//! at most one error.

use std::collections::BTreeMap;

use crate::flat::{Connection, EquationKind, VarId, Variability};
use crate::syntax::ast::{Causality, ClassKind, Span};

use super::Instantiator;
use super::connection_sets::Element;
use super::error::{InstErrorKind, Unbalanced};
use super::tree::{InstanceId, InstanceKind};

/// Per instance: what its subtree holds, before its connections are counted.
#[derive(Clone, Default)]
struct Local {
    unknowns: usize,
    equations: usize,
    /// Joins of `connect`s written in the subtree, by position in `Instantiator::connections`.
    joins: Vec<usize>,
    /// Flow variables of the subtree outside the instance's own connectors.
    inner_flows: Vec<VarId>,
}

impl<'a> Instantiator<'a> {
    /// Equations against unknowns: every continuous or discrete scalar without a binding is an
    /// unknown; each scalar equation counts one (an if-equation counts its first branch).
    pub(crate) fn check_balance(&mut self, span: Span) {
        let unknown: Vec<bool> = self
            .flat
            .model
            .variables
            .iter()
            .map(|v| {
                matches!(
                    v.variability,
                    Variability::Continuous | Variability::Discrete
                ) && v.binding.is_none()
            })
            .collect();
        // The top-level inputs are given by whoever uses the class (spec 4.7: a block with
        // an input is balanced with the equations for its outputs alone).
        let given = self.top_level_inputs();
        let unknown: Vec<bool> = (0..unknown.len())
            .map(|k| unknown[k] && !given[k])
            .collect();
        let unknowns = unknown.iter().filter(|&&u| u).count();
        let equations: usize = self
            .flat
            .model
            .equations
            .iter()
            .map(|e| count(&e.kind))
            .sum::<usize>()
            + self.rootless_tree_equations();
        if equations == unknowns {
            return;
        }
        let mut used = vec![false; self.flat.model.variables.len()];
        for e in &self.flat.model.equations {
            mark(&e.kind, &mut used);
        }
        let free = (0..unknown.len())
            .filter(|&k| unknown[k] && !used[k])
            .map(|k| self.flat.model.variables[k].name.clone())
            .collect();
        let culprits = self.unbalanced_components(&unknown);
        let kind = InstErrorKind::Unbalanced {
            equations,
            unknowns,
            free,
            culprits,
        };
        self.error(kind, span);
    }

    /// Per flat variable: whether it is a top-level input, an `input` component of the class
    /// itself or an `input` inside one of its own connectors (the same rule as the local
    /// counts at the root).
    fn top_level_inputs(&self) -> Vec<bool> {
        let mut given = vec![false; self.flat.model.variables.len()];
        for (k, var) in self.tree.var_of.iter().enumerate() {
            let Some(v) = *var else { continue };
            let id = InstanceId(k as u32);
            let (mut child, mut input) = (id, false);
            while let Some(parent) = self.instance(child).parent {
                input |= self.instance(child).prefix.causality == Some(Causality::Input);
                if self.instance(parent).parent.is_none() {
                    let own_connector = self.is_connector(child);
                    given[v.0 as usize] = input && (own_connector || child == id);
                }
                child = parent;
            }
        }
        given
    }

    /// The deepest components of model or block classes whose own counts differ.
    fn unbalanced_components(&self, unknown: &[bool]) -> Vec<Unbalanced> {
        let mut local = self.local_counts(unknown);
        let mut wrong = vec![false; self.tree.instances.len()];
        for k in 1..self.tree.instances.len() {
            let id = InstanceId(k as u32);
            if self.counted(id) {
                local[k].equations += self.connection_count(&local[k]);
                wrong[k] = local[k].unknowns != local[k].equations;
            }
        }
        let mut above_wrong = vec![false; self.tree.instances.len()];
        for k in (0..self.tree.instances.len()).filter(|&k| wrong[k]) {
            let mut at = self.instance(InstanceId(k as u32)).parent;
            while let Some(p) = at {
                above_wrong[p.0 as usize] = true;
                at = self.instance(p).parent;
            }
        }
        (0..self.tree.instances.len())
            .filter(|&k| wrong[k] && !above_wrong[k])
            .map(|k| {
                let instance = self.instance(InstanceId(k as u32));
                let class = match instance.kind {
                    InstanceKind::Composite { class, .. } => self.library.full_name(class),
                    InstanceKind::Scalar(_) => String::new(),
                };
                Unbalanced {
                    path: instance.path.clone(),
                    class,
                    unknowns: local[k].unknowns,
                    equations: local[k].equations,
                    span: instance.span,
                }
            })
            .collect()
    }

    /// Whether an instance is counted on its own: a component of a model or block class.
    fn counted(&self, id: InstanceId) -> bool {
        let InstanceKind::Composite { class, connector } = self.instance(id).kind else {
            return false;
        };
        !connector
            && self.library.def(class).is_some_and(|d| {
                matches!(
                    d.kind,
                    ClassKind::Model | ClassKind::Block | ClassKind::Class
                )
            })
    }

    /// Unknowns, written equations, interface equations, joins and inner flows of every
    /// instance's subtree.
    fn local_counts(&self, unknown: &[bool]) -> Vec<Local> {
        let mut local = vec![Local::default(); self.tree.instances.len()];
        let by_path: BTreeMap<&str, InstanceId> = (0..self.tree.instances.len())
            .map(|k| (self.tree.instances[k].path.as_str(), InstanceId(k as u32)))
            .collect();
        for e in &self.flat.model.equations[..self.flat.own_equations] {
            if let Some(&i) = by_path.get(e.origin.component.as_str()) {
                let n = count(&e.kind);
                self.for_self_and_ancestors(i, |a| local[a.0 as usize].equations += n);
            }
        }
        for (k, join) in self.wiring.sets.joins().iter().enumerate() {
            self.for_self_and_ancestors(join.scope, |a| local[a.0 as usize].joins.push(k));
        }
        for (k, var) in self.tree.var_of.iter().enumerate() {
            let Some(v) = *var else { continue };
            let id = InstanceId(k as u32);
            let is_unknown = unknown[v.0 as usize];
            let flow = self.flat.model.variable(v).connection == Connection::Flow;
            let mut input = false;
            let mut child = id;
            let mut at = self.instance(id).parent;
            while let Some(a) = at {
                input |= self.instance(child).prefix.causality == Some(Causality::Input);
                let entry = &mut local[a.0 as usize];
                entry.unknowns += usize::from(is_unknown);
                let own_connector = self.is_connector(child);
                if (own_connector && flow) || ((own_connector || child == id) && input) {
                    entry.equations += usize::from(is_unknown);
                } else if flow {
                    entry.inner_flows.push(v);
                }
                child = a;
                at = self.instance(a).parent;
            }
        }
        local
    }

    fn is_connector(&self, id: InstanceId) -> bool {
        matches!(
            self.instance(id).kind,
            InstanceKind::Composite {
                connector: true,
                ..
            }
        )
    }

    fn for_self_and_ancestors(&self, id: InstanceId, mut f: impl FnMut(InstanceId)) {
        let mut at = Some(id);
        while let Some(a) = at {
            f(a);
            at = self.instance(a).parent;
        }
    }

    /// The connection equations of a subtree on its own: one per potential join that merges
    /// two sets, one sum per set of flows, `f = 0` for inner flows no join reaches from
    /// inside.
    fn connection_count(&self, local: &Local) -> usize {
        let connections = self.wiring.sets.among(&local.joins);
        let set_equations: usize = connections
            .sets()
            .into_iter()
            .map(|set| self.set_count(set.elements))
            .sum();
        let open = local
            .inner_flows
            .iter()
            .filter(|&&v| !connections.contains(&(v, true)))
            .count();
        set_equations + open
    }

    /// One sum for a set of flows, one equation fewer than its variables for potentials,
    /// one for each outside member of a set of streams (spec 15.2).
    fn set_count(&self, set: Vec<Element>) -> usize {
        if set
            .iter()
            .any(|&(v, _)| self.flat.model.variable(v).connection == Connection::Stream)
        {
            return set.iter().filter(|(_, inside)| !inside).count();
        }
        let mut vars: Vec<VarId> = set.into_iter().map(|(v, _)| v).collect();
        if vars
            .iter()
            .any(|&v| self.flat.model.variable(v).connection == Connection::Flow)
        {
            return 1;
        }
        vars.sort();
        vars.dedup();
        vars.len() - 1
    }
}

/// Scalar equations an equation stands for.
fn count(kind: &EquationKind) -> usize {
    match kind {
        EquationKind::Equal(..) | EquationKind::FlowSum(_) => 1,
        EquationKind::If { branches, .. } => branches
            .first()
            .map_or(0, |(_, b)| b.iter().map(|e| count(&e.kind)).sum()),
        EquationKind::When { branches } => branches
            .first()
            .map_or(0, |(_, b)| b.iter().map(|e| count(&e.kind)).sum()),
        EquationKind::Reinit(..) | EquationKind::Assert { .. } | EquationKind::Terminate(_) => 0,
    }
}

fn mark(kind: &EquationKind, used: &mut [bool]) {
    let mut vars = Vec::new();
    match kind {
        EquationKind::Equal(a, b) => {
            a.variables(&mut vars);
            b.variables(&mut vars);
        }
        EquationKind::FlowSum(terms) => vars.extend(terms.iter().map(|(_, v)| *v)),
        EquationKind::If {
            branches,
            otherwise,
        } => {
            branches
                .iter()
                .flat_map(|(_, b)| b)
                .chain(otherwise)
                .for_each(|e| mark(&e.kind, used));
        }
        EquationKind::When { branches } => branches
            .iter()
            .flat_map(|(_, b)| b)
            .for_each(|e| mark(&e.kind, used)),
        EquationKind::Reinit(..) | EquationKind::Assert { .. } | EquationKind::Terminate(_) => {}
    }
    for v in vars {
        used[v.0 as usize] = true;
    }
}
