//! The DAE the structural passes work on: the expression graph, what each flat variable is
//! (parameter with a value, unknown, or discrete variable set in when-clauses), continuous
//! residuals, initial residuals, when-clauses and asserts. Written by `lower`; alias
//! elimination rewrites residuals in place.

use crate::flat::{FlatModel, Origin, StateSelect, VarId};
use crate::symbolic::{ExprGraph, ExprId};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A parameter or constant; its value is in [`Dae::values`].
    Parameter,
    /// Solved for by the continuous equations (a state if `der` of it appears).
    Unknown,
    /// Assigned in a when-clause: constant between events.
    Discrete,
    /// Eliminated by alias elimination: equal to another variable or a constant.
    Alias,
}

/// One scalar equation `expr = 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Residual {
    pub expr: ExprId,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq)]
pub struct AssertCheck {
    pub condition: ExprId,
    pub message: String,
    pub warning: bool,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq)]
pub enum WhenAction {
    Assign(VarId, ExprId, Origin),
    Reinit(VarId, ExprId, Origin),
    Assert(AssertCheck),
    Terminate(String, Origin),
}

#[derive(Clone, Debug, PartialEq)]
pub struct WhenBranch {
    pub condition: ExprId,
    pub actions: Vec<WhenAction>,
}

/// `when c1 then ... elsewhen c2 then ... end when`: the first branch whose condition
/// became true acts.
#[derive(Clone, Debug, PartialEq)]
pub struct WhenClause {
    pub branches: Vec<WhenBranch>,
}

/// Which attribute of a variable a [`TunedAttribute`] computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attribute {
    Start,
    Nominal,
}

/// A `start` or `nominal` value that reads tunable parameters: `expr` (of constants and
/// [`Node::Param`](crate::symbolic::Node::Param) leaves) computes it for each run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TunedAttribute {
    pub var: VarId,
    pub attribute: Attribute,
    pub expr: ExprId,
}

#[derive(Clone, Debug)]
pub struct Dae {
    pub graph: ExprGraph,
    /// Per flat variable, by `VarId`.
    pub roles: Vec<Role>,
    /// Per flat variable: the value of parameters and constants.
    pub values: Vec<Option<f64>>,
    /// Per flat variable: the `start` value (evaluated), `fixed`, `nominal`, `stateSelect`.
    pub start: Vec<Option<f64>>,
    pub fixed: Vec<bool>,
    pub nominal: Vec<Option<f64>>,
    /// Per flat variable: the `min` and `max` attributes where they are parameter
    /// expressions; the run checks every result row against them.
    pub min: Vec<Option<f64>>,
    pub max: Vec<Option<f64>>,
    pub state_select: Vec<StateSelect>,
    pub equations: Vec<Residual>,
    pub initial: Vec<Residual>,
    pub whens: Vec<WhenClause>,
    pub asserts: Vec<AssertCheck>,
    /// Per flat variable: whether it is a tunable parameter, read as a `Param` leaf.
    pub tunable: Vec<bool>,
    /// The tunable parameters computed from others, with their bindings (of constants and
    /// `Param` leaves), in dependency order.
    pub tuned_bindings: Vec<(VarId, ExprId)>,
    /// The start and nominal values that read tunable parameters.
    pub tuned_attributes: Vec<TunedAttribute>,
    /// Why the model cannot be run again with new tunable values (a use of one that is
    /// fixed when the model is compiled), empty if it can.
    pub untunable: Vec<String>,
}

impl Dae {
    pub fn new(model: &FlatModel) -> Dae {
        Dae {
            graph: ExprGraph::new(),
            roles: vec![Role::Unknown; model.variables.len()],
            values: vec![None; model.variables.len()],
            start: vec![None; model.variables.len()],
            fixed: vec![false; model.variables.len()],
            nominal: vec![None; model.variables.len()],
            min: vec![None; model.variables.len()],
            max: vec![None; model.variables.len()],
            state_select: vec![StateSelect::Default; model.variables.len()],
            equations: Vec::new(),
            initial: Vec::new(),
            whens: Vec::new(),
            asserts: Vec::new(),
            tunable: vec![false; model.variables.len()],
            tuned_bindings: Vec::new(),
            tuned_attributes: Vec::new(),
            untunable: Vec::new(),
        }
    }
}

impl Dae {
    /// The expression computing attribute `a` of `v`, if it reads tunable parameters.
    pub fn tuned(&self, v: VarId, a: Attribute) -> Option<ExprId> {
        (self.tuned_attributes.iter())
            .find(|t| t.var == v && t.attribute == a)
            .map(|t| t.expr)
    }

    /// Per flat variable: whether `der` of it appears in a continuous equation.
    pub fn state_flags(&self) -> Vec<bool> {
        let roots: Vec<ExprId> = self.equations.iter().map(|r| r.expr).collect();
        let reachable = self.graph.reachable(&roots);
        let mut states = vec![false; self.roles.len()];
        for (i, seen) in reachable.iter().enumerate() {
            if let (true, crate::symbolic::Node::Der(v)) =
                (*seen, self.graph.node(ExprId(i as u32)))
            {
                states[v.0 as usize] = true;
            }
        }
        states
    }

    /// Every expression of the DAE in a fixed order: equations, initial equations, when
    /// conditions and actions, asserts. [`Dae::set_expression_roots`] takes them back.
    pub fn expression_roots(&self) -> Vec<ExprId> {
        let mut out: Vec<ExprId> = self
            .equations
            .iter()
            .chain(&self.initial)
            .map(|r| r.expr)
            .collect();
        for clause in &self.whens {
            for branch in &clause.branches {
                out.push(branch.condition);
                out.extend(branch.actions.iter().map(action_expr));
            }
        }
        out.extend(self.asserts.iter().map(|a| a.condition));
        out
    }

    pub fn set_expression_roots(&mut self, roots: &[ExprId]) {
        let mut it = roots.iter().copied();
        for r in self.equations.iter_mut().chain(&mut self.initial) {
            r.expr = it.next().unwrap_or(r.expr);
        }
        for clause in &mut self.whens {
            for branch in &mut clause.branches {
                branch.condition = it.next().unwrap_or(branch.condition);
                for action in &mut branch.actions {
                    let e = it.next().unwrap_or(action_expr(action));
                    set_action_expr(action, e);
                }
            }
        }
        for a in &mut self.asserts {
            a.condition = it.next().unwrap_or(a.condition);
        }
    }
}

fn action_expr(a: &WhenAction) -> ExprId {
    match a {
        WhenAction::Assign(_, e, _) | WhenAction::Reinit(_, e, _) => *e,
        WhenAction::Assert(check) => check.condition,
        // A terminate has no expression; its slot carries a dummy that is never read.
        WhenAction::Terminate(..) => ExprId(0),
    }
}

fn set_action_expr(a: &mut WhenAction, e: ExprId) {
    match a {
        WhenAction::Assign(_, x, _) | WhenAction::Reinit(_, x, _) => *x = e,
        WhenAction::Assert(check) => check.condition = e,
        WhenAction::Terminate(..) => {}
    }
}
