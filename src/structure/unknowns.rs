//! The unknowns of the continuous system as integer ids: `der(x)` for every state `x`, the
//! variable itself for every other unknown. Reads the DAE; interns the leaf nodes it needs.

use super::dae::{Dae, Role};
use crate::flat::{FlatModel, VarId};
use crate::symbolic::{ExprGraph, ExprId, Node};

/// What an unknown stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Unknown {
    Var(VarId),
    Der(VarId),
}

impl Unknown {
    pub fn var(self) -> VarId {
        match self {
            Unknown::Var(v) | Unknown::Der(v) => v,
        }
    }

    pub fn name(self, model: &FlatModel) -> String {
        match self {
            Unknown::Var(v) => model.variable(v).name.clone(),
            Unknown::Der(v) => format!("der({})", model.variable(v).name),
        }
    }
}

pub struct Unknowns {
    list: Vec<Unknown>,
    nodes: Vec<ExprId>,
    /// Unknown id of each graph node that is one (by node id).
    by_node: Vec<u32>,
}

impl Unknowns {
    /// `der(x)` for every state, the variable itself for every other unknown.
    pub fn new(dae: &mut Dae, states: &[bool]) -> Unknowns {
        let mut list = Vec::new();
        for (v, role) in dae.roles.iter().enumerate() {
            if *role == Role::Unknown {
                let id = VarId(v as u32);
                list.push(if states[v] {
                    Unknown::Der(id)
                } else {
                    Unknown::Var(id)
                });
            }
        }
        Unknowns::from_list(dae, list)
    }

    /// Exactly these unknowns (after index reduction).
    pub fn from_list(dae: &mut Dae, list: Vec<Unknown>) -> Unknowns {
        let nodes: Vec<ExprId> = list
            .iter()
            .map(|u| match u {
                Unknown::Var(v) => dae.graph.var(*v),
                Unknown::Der(v) => dae.graph.der(*v),
            })
            .collect();
        let mut by_node = vec![u32::MAX; dae.graph.len()];
        for (i, n) in nodes.iter().enumerate() {
            by_node[n.0 as usize] = i as u32;
        }
        Unknowns {
            list,
            nodes,
            by_node,
        }
    }

    pub fn len(&self) -> usize {
        self.list.len()
    }

    pub fn get(&self, u: u32) -> Unknown {
        self.list[u as usize]
    }

    pub fn node(&self, u: u32) -> ExprId {
        self.nodes[u as usize]
    }

    pub fn name(&self, model: &FlatModel, u: u32) -> String {
        self.get(u).name(model)
    }

    /// Tearing prefers variables with a start value: Newton starts from it.
    pub fn tear_priority(&self, dae: &Dae, u: u32) -> i32 {
        i32::from(dae.start[self.get(u).var().0 as usize].is_some())
    }

    /// The unknowns `root` reads at the current time, ascending. The delayed expression of a
    /// `delay` is not read at the current time. `stamp` marks visited nodes with `mark`, so a
    /// pass over many expressions costs their sizes, not the graph's size each time.
    pub fn in_expression(
        &self,
        g: &ExprGraph,
        root: ExprId,
        stamp: &mut Vec<u32>,
        mark: u32,
    ) -> Vec<u32> {
        stamp.resize(g.len(), u32::MAX);
        let mut out = Vec::new();
        let mut stack = vec![root];
        while let Some(id) = stack.pop() {
            let i = id.0 as usize;
            if std::mem::replace(&mut stamp[i], mark) == mark {
                continue;
            }
            match g.node(id) {
                Node::Delay(_, t, max) => stack.extend([*t, *max]),
                Node::Call(f, args) => stack.extend(g.call_reads(*f, args)),
                node if node.operands().is_empty() => {
                    if let Some(&u) = self.by_node.get(i).filter(|u| **u != u32::MAX) {
                        out.push(u);
                    }
                }
                node => stack.extend(node.operands()),
            }
        }
        out.sort_unstable();
        out
    }
}
