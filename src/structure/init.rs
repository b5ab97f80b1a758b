//! The initialization problem: reads the sorted system, the initial equations, the
//! when-clauses and the `fixed`/`start` attributes; writes the [`InitSystem`] — its
//! equations (the initial equations, then `v = start` for every algebraic unknown with
//! `fixed = true`), the states and discrete variables it solves for, and the free states
//! no equation determines (they keep their start value, as other Modelica tools do).
//! Equations that determine nothing new are an error (E0510) naming them, unless they read
//! unknowns of the initialization: then they may restate what the others determine (spec
//! 8.6), and are kept last for the runtime to check (`InitSystem::redundant`). Structure only:
//! which unknown each equation can determine is found by matching equations to the
//! unknowns they depend on through the sorted blocks; the matched ones are sorted into
//! blocks (`init_blocks`) that the runtime solves in order; a block `u = f(known)` is
//! marked explicit, with its unknowns that take integer values.
//!
//! Discrete variables (spec 8.6): a variable assigned in when-clauses keeps its `pre`
//! value during the initialization (its when-equations are not active then, so they read
//! `v = pre(v)`). With `fixed = true` that value is its start value, a parameter of the
//! initialization; without, `v` and `pre(v)` are one unknown of it that an initial
//! equation (or an initial algorithm) may determine (`pre(y) = y_start` of the library's
//! triggered blocks), else it also starts at its start value. One assigned
//! in a when-clause on `initial()` is computed by that clause instead. A `pre(v)` that an
//! initial equation reads, of a variable the continuous equations (or a clause on
//! `initial()`) compute, is an unknown too (`InitSystem::pre`).

use std::collections::BTreeSet;

use super::causalize::{SolvedBlock, SortedSystem};
use super::dae::{Dae, Residual, Role, WhenAction};
use super::error::{Culprit, StructureError, StructureErrorKind as Kind};
use super::graph::{Incidence, maximum_matching};
use super::init_blocks::{InitBlock, explicit_sign, init_blocks};
use super::unknowns::Unknown;
use crate::flat::{FlatModel, VarId};
use crate::symbolic::{ExprId, Node};

#[derive(Clone, Debug, Default, PartialEq)]
pub struct InitSystem {
    pub equations: Vec<Residual>,
    /// The states the initialization solves for (their start values are guesses).
    pub free_states: Vec<VarId>,
    /// States without `fixed = true` that no initial equation determines: they start at
    /// their start value.
    pub defaulted: Vec<VarId>,
    /// The discrete variables (assigned in when-clauses, not `fixed`) that initial
    /// equations determine, through `v` or `pre(v)`: the two are one unknown (spec 8.6).
    pub discrete: Vec<VarId>,
    /// The variables whose `pre` value an initial equation determines (`pre(y) =
    /// pre_y_start` of the library's hysteresis blocks): a variable computed by the
    /// continuous equations or by a when-clause on `initial()`, not `fixed`, with `pre(v)`
    /// in an initial equation. Its `pre` value is an unknown of the initialization (spec
    /// 8.6), not its start value.
    pub pre: Vec<VarId>,
    /// How many of `equations`, the last ones, restate what the others determine: an
    /// over-determined initialization (spec 8.6 lets a tool accept it when consistent).
    /// Each reads unknowns of the initialization; the runtime checks that it holds at the
    /// solution of the others, and refuses the run when it does not.
    pub redundant: usize,
    /// The equations and unknowns above (not the redundant ones) sorted into blocks, in
    /// the order the runtime solves them (`init_blocks`).
    pub blocks: Vec<InitBlock>,
}

pub fn initialization(
    dae: &mut Dae,
    sorted: &SortedSystem,
    model: &FlatModel,
) -> Result<InitSystem, StructureError> {
    let mut equations = dae.initial.clone();
    let state_set: BTreeSet<VarId> = sorted.states.iter().copied().collect();
    // The `fixed` starts of dummy states (differentiated, not chosen as states by index
    // reduction): the states' starts may already determine them, as for two inertias made
    // rigid by an adaptor; such a start is an extra equation the runtime checks.
    let differentiated = dae.state_flags();
    let mut dummy_starts = BTreeSet::new();
    for (v, role) in dae.roles.iter().enumerate() {
        let id = VarId(v as u32);
        // A discrete unknown (Boolean, Integer, `discrete`) with `fixed = true` fixes its
        // `pre` value (spec 8.6: `pre(v) = v.start`), which is a parameter of the
        // initialization, not an equation for `v`: its own equation determines `v`.
        let var = model.variable(id);
        let discrete = var.variability == crate::flat::Variability::Discrete
            || var.ty != crate::flat::ScalarType::Real;
        if *role == Role::Unknown && dae.fixed[v] && !state_set.contains(&id) && !discrete {
            // A start value that reads tunable parameters stays their expression.
            let start = match dae.tuned(id, super::dae::Attribute::Start) {
                Some(expr) => expr,
                None => dae.graph.constant(dae.start[v].unwrap_or(0.0)),
            };
            let x = dae.graph.var(id);
            let origin = model.variable(id).origin.clone();
            if differentiated[v] {
                dummy_starts.insert(equations.len() as u32);
            }
            equations.push(Residual {
                expr: dae.graph.sub(x, start),
                origin,
            });
        }
    }
    let states: Vec<VarId> = sorted
        .states
        .iter()
        .copied()
        .filter(|s| !dae.fixed[s.0 as usize])
        .collect();
    if equations.is_empty() {
        return Ok(InitSystem {
            equations,
            free_states: Vec::new(),
            defaulted: states,
            discrete: Vec::new(),
            pre: Vec::new(),
            redundant: 0,
            blocks: Vec::new(),
        });
    }
    let mut walk = Walk {
        stamp: vec![0; dae.graph.len()],
        mark: 0,
    };
    let at_initial = assigned_at_initial(dae, &mut walk);
    let discrete = free_discrete(dae, &at_initial);
    let pre = free_pre(dae, &equations, &at_initial, &mut walk);
    let n = dae.roles.len() as u32;
    // A `pre` unknown is keyed `n + v` among the unknowns (`pre_key`).
    let free: Vec<VarId> = (states.iter().chain(&discrete).copied())
        .chain(pre.iter().map(|v| VarId(n + v.0)))
        .collect();
    let deps = dependencies(dae, sorted, &free, &mut walk);
    let mut inc = Incidence::new(free.len());
    let mut reads_unknowns = Vec::with_capacity(equations.len());
    for eq in &equations {
        let states = walk.dependencies(dae, eq.expr, &deps);
        let row: Vec<u32> = (free.iter().enumerate())
            .filter(|(_, s)| states.contains(s))
            .map(|(i, _)| i as u32)
            .collect();
        reads_unknowns.push(!row.is_empty());
        inc.push_row(row);
    }
    let matching = maximum_matching(&inc);
    let unmatched = matching.unmatched_eqs();
    // An extra equation that reads unknowns of the initialization may restate what the
    // others determine (two connected lines each setting the current between them to
    // zero), and so may the start of a dummy state: set aside, last, for the runtime to
    // check. Any other that reads none of them is a second condition on given values:
    // refused here.
    let given_only = |e: &u32| !reads_unknowns[*e as usize] && !dummy_starts.contains(e);
    if unmatched.iter().any(given_only) {
        return Err(over_determined(dae, model, &equations, &unmatched, &free));
    }
    let redundant = unmatched.len();
    let mut blocks = init_blocks(&inc, &matching);
    let equations = redundant_last(equations, &unmatched);
    let matched = |i: usize| matching.var_to_eq[i].is_some();
    let keys: Vec<VarId> = (0..free.len())
        .filter(|i| matched(*i))
        .map(|i| free[i])
        .collect();
    let context = BlockContext {
        dae,
        model,
        equations: &equations,
        keys: &keys,
        deps: &deps,
    };
    context.describe(&mut blocks, &mut walk);
    let (solved, defaulted) = (0..states.len()).partition::<Vec<_>, _>(|i| matched(*i));
    Ok(InitSystem {
        equations,
        free_states: solved.into_iter().map(|i| states[i]).collect(),
        defaulted: defaulted.into_iter().map(|i| states[i]).collect(),
        discrete: (states.len()..states.len() + discrete.len())
            .filter(|i| matched(*i))
            .map(|i| free[i])
            .collect(),
        pre: (states.len() + discrete.len()..free.len())
            .filter(|i| matched(*i))
            .map(|i| VarId(free[i].0 - n))
            .collect(),
        redundant,
        blocks,
    })
}

/// What [`BlockContext::describe`] reads: the initialization's equations (redundant ones
/// last, as the blocks number them), the unknown of each matched position (a `pre` unknown
/// keyed `n + v`) and what every variable depends on among them.
struct BlockContext<'a> {
    dae: &'a Dae,
    model: &'a FlatModel,
    equations: &'a [Residual],
    keys: &'a [VarId],
    deps: &'a [BTreeSet<VarId>],
}

impl BlockContext<'_> {
    /// Marks each block's integral unknowns, and the blocks that are an assignment
    /// `u = f(known)` ([`InitBlock::explicit`]).
    fn describe(&self, blocks: &mut [InitBlock], walk: &mut Walk) {
        for block in blocks {
            block.integral = (block.unknowns.iter())
                .map(|u| self.integral(self.keys[*u as usize]))
                .collect();
            if let ([e], [u]) = (&block.equations[..], &block.unknowns[..]) {
                let key = self.keys[*u as usize];
                let is_u = |node: &Node| self.is_unknown(node, key);
                let free_of = |x: ExprId| !walk.dependencies(self.dae, x, self.deps).contains(&key);
                let residual = self.equations[*e as usize].expr;
                block.explicit = explicit_sign(&self.dae.graph, residual, is_u, free_of);
            }
        }
    }

    /// Whether the unknown `key` (of variable `v`, or of `pre(v)` keyed `n + v`) is an
    /// Integer, Boolean or enumeration.
    fn integral(&self, key: VarId) -> bool {
        let v = VarId(key.0 % self.dae.roles.len() as u32);
        use crate::flat::ScalarType as T;
        let ty = &self.model.variable(v).ty;
        matches!(ty, T::Integer | T::Boolean | T::Enumeration { .. })
    }

    /// Whether `node` is the unknown `key`: `v`, also as `pre(v)` for a discrete `v` (one
    /// unknown, spec 8.6), or `pre(v)` for a `pre` unknown (keyed `n + v`).
    fn is_unknown(&self, node: &Node, key: VarId) -> bool {
        let n = self.dae.roles.len() as u32;
        match *node {
            Node::Var(v) => v == key,
            Node::Pre(v) => {
                key.0 == n + v.0 || (v == key && self.dae.roles[v.0 as usize] == Role::Discrete)
            }
            _ => false,
        }
    }
}

/// `equations` with those numbered in `extra` moved to the end, in their order.
fn redundant_last(equations: Vec<Residual>, extra: &[u32]) -> Vec<Residual> {
    let extra: BTreeSet<usize> = extra.iter().map(|e| *e as usize).collect();
    let (mut kept, last): (Vec<_>, Vec<_>) =
        (equations.into_iter().enumerate()).partition(|(i, _)| !extra.contains(i));
    kept.extend(last);
    kept.into_iter().map(|(_, r)| r).collect()
}

/// The variables whose `pre` value is an unknown of the initialization: read as `pre(v)`
/// by an initial equation, without `fixed = true`, and either computed by the continuous
/// equations or assigned by a when-clause on `initial()` (which computes `v` at the
/// initialization, so `pre(v)` is not `v` then: `pre(t_next) = time - 1` beside `when
/// initial() then t_next := time - 1` of MathBoolean.OnDelay). The `pre` values of other
/// when-assigned variables are `v` itself or their start values.
fn free_pre(
    dae: &Dae,
    equations: &[Residual],
    at_initial: &BTreeSet<VarId>,
    walk: &mut Walk,
) -> Vec<VarId> {
    let mut read = BTreeSet::new();
    for eq in equations {
        walk.pre_reads(dae, eq.expr, &mut read);
    }
    read.into_iter()
        .filter(|v| !dae.fixed[v.0 as usize])
        .filter(|v| match dae.roles[v.0 as usize] {
            Role::Unknown => true,
            Role::Discrete => at_initial.contains(v),
            _ => false,
        })
        .collect()
}

/// The variables assigned by a when-clause on `initial()`, active at the initialization.
fn assigned_at_initial(dae: &Dae, walk: &mut Walk) -> BTreeSet<VarId> {
    let mut at_initial = BTreeSet::new();
    for branch in dae.whens.iter().flat_map(|c| &c.branches) {
        if walk.reads_initial(dae, branch.condition) {
            at_initial.extend(branch.actions.iter().filter_map(|a| match a {
                WhenAction::Assign(v, ..) => Some(*v),
                _ => None,
            }));
        }
    }
    at_initial
}

/// The discrete variables that are unknowns of the initialization: assigned in
/// when-clauses, without `fixed = true`, and not assigned by a clause on `initial()`
/// (which is active at the initialization and computes them).
fn free_discrete(dae: &Dae, at_initial: &BTreeSet<VarId>) -> Vec<VarId> {
    (0..dae.roles.len())
        .map(|v| VarId(v as u32))
        .filter(|v| dae.roles[v.0 as usize] == Role::Discrete && !dae.fixed[v.0 as usize])
        .filter(|v| !at_initial.contains(v))
        .collect()
}

/// For every flat variable computed by the sorted system (and every `der(x)`): the
/// unknowns of the initialization (`free`) it depends on. Index `v` for values, `n + v`
/// for derivatives.
fn dependencies(
    dae: &Dae,
    sorted: &SortedSystem,
    free: &[VarId],
    walk: &mut Walk,
) -> Vec<BTreeSet<VarId>> {
    let n = dae.roles.len();
    let mut deps = vec![BTreeSet::new(); 3 * n];
    for s in free {
        // A `pre` unknown (keyed `n + v`) is what `pre(v)` reads, at index `2n + v`.
        let at = if (s.0 as usize) < n {
            s.0 as usize
        } else {
            n + s.0 as usize
        };
        deps[at].insert(*s);
        // A free discrete variable's when-clauses are not active at the initialization,
        // so `v = pre(v)` (spec 8.6): `pre(v)` reads the same unknown.
        if at < n && dae.roles[at] == Role::Discrete {
            deps[2 * n + at].insert(*s);
        }
    }
    let slot = |u: &Unknown| match u {
        Unknown::Var(v) => v.0 as usize,
        Unknown::Der(v) => n + v.0 as usize,
    };
    for block in &sorted.blocks {
        let (unknowns, exprs): (Vec<Unknown>, Vec<ExprId>) = match block {
            SolvedBlock::Explicit { unknown, value, .. } => (vec![*unknown], vec![*value]),
            SolvedBlock::Implicit {
                unknown, residual, ..
            } => (vec![*unknown], vec![*residual]),
            SolvedBlock::Torn(t) => (
                t.tear
                    .iter()
                    .chain(t.inner.iter().map(|i| &i.0))
                    .copied()
                    .collect(),
                t.inner
                    .iter()
                    .map(|i| i.1)
                    .chain(t.residuals.iter().map(|r| r.0))
                    .collect(),
            ),
        };
        let mut set = BTreeSet::new();
        for e in exprs {
            set.extend(walk.dependencies(dae, e, &deps));
        }
        for u in &unknowns {
            deps[slot(u)] = set.clone();
        }
    }
    deps
}

/// A traversal that marks visited nodes with a fresh number each time, so many walks over
/// a large graph cost the sizes of the expressions walked, not of the graph.
struct Walk {
    stamp: Vec<u32>,
    mark: u32,
}

impl Walk {
    /// The states `e` depends on, through the variables it reads.
    fn dependencies(&mut self, dae: &Dae, e: ExprId, deps: &[BTreeSet<VarId>]) -> BTreeSet<VarId> {
        let n = dae.roles.len();
        self.mark += 1;
        self.stamp.resize(dae.graph.len(), 0);
        let mut out = BTreeSet::new();
        let mut stack = vec![e];
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut self.stamp[id.0 as usize], self.mark) == self.mark {
                continue;
            }
            match dae.graph.node(id) {
                Node::Var(v) => out.extend(deps[v.0 as usize].iter().copied()),
                Node::Der(v) => out.extend(deps[n + v.0 as usize].iter().copied()),
                Node::Pre(v) => out.extend(deps[2 * n + v.0 as usize].iter().copied()),
                node => stack.extend(node.operands()),
            }
        }
        out
    }

    /// Adds the variables `e` reads as `pre(v)` to `out`.
    fn pre_reads(&mut self, dae: &Dae, e: ExprId, out: &mut BTreeSet<VarId>) {
        self.mark += 1;
        self.stamp.resize(dae.graph.len(), 0);
        let mut stack = vec![e];
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut self.stamp[id.0 as usize], self.mark) == self.mark {
                continue;
            }
            match dae.graph.node(id) {
                Node::Pre(v) => {
                    out.insert(*v);
                }
                node => stack.extend(node.operands()),
            }
        }
    }

    /// Whether `e` reads `initial()`.
    fn reads_initial(&mut self, dae: &Dae, e: ExprId) -> bool {
        self.mark += 1;
        self.stamp.resize(dae.graph.len(), 0);
        let mut stack = vec![e];
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut self.stamp[id.0 as usize], self.mark) == self.mark {
                continue;
            }
            match dae.graph.node(id) {
                Node::Initial => return true,
                node => stack.extend(node.operands()),
            }
        }
        false
    }
}

fn over_determined(
    dae: &Dae,
    model: &FlatModel,
    equations: &[Residual],
    unmatched: &[u32],
    free: &[VarId],
) -> StructureError {
    let over: Vec<Culprit> = unmatched
        .iter()
        .map(|e| {
            let eq = &equations[*e as usize];
            Culprit {
                text: super::text::equation_text(dae, model, eq.expr),
                origin: eq.origin.clone(),
            }
        })
        .collect();
    let origin = over[0].origin.clone();
    let kind = Kind::InitializationBalance {
        equations: equations.len(),
        unknowns: free.len(),
        free: Vec::new(),
        over,
    };
    StructureError::new(kind, origin)
}
