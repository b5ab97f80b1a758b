//! Compiling the sorted system into tapes: reads the analysis (DAE, sorted system, aliases,
//! initialization; a copy of its graph takes the derivatives it needs), writes a
//! [`CompiledModel`] — runs of explicit blocks as one tape each, every implicit or torn
//! block as a tape of its inner assignments and residuals (solved by Newton at run time),
//! and one "discrete" tape for when-conditions, their assigned values and asserts.
//!
//! Slots: every flat variable `v` has three: its value `v`, `der(v)` at `n + v`, and
//! `pre(v)` at `2n + v` (n = number of flat variables).

use crate::flat::{FlatModel, VarId};
use crate::structure::{
    Alias, AliasValue, Analysis, Dae, InitSystem, Role, SolvedBlock, SortedSystem, TornSystem,
    Unknown, WhenAction,
};
use crate::symbolic::{ExprGraph, ExprId, Node, Step, Tape, TapeError};

/// One evaluation unit of the continuous system.
#[derive(Clone, Debug)]
pub struct Segment {
    pub tape: Tape,
    /// The steps the tape was compiled from.
    pub steps: Vec<Step>,
    /// Empty for explicit runs; else the slots Newton iterates on (as many as outputs).
    pub tear_slots: Vec<u32>,
    pub linear: bool,
    /// The equations of the block, for error messages.
    pub equations: Vec<usize>,
}

/// What one when-branch does, as outputs of the discrete tape.
#[derive(Clone, Debug)]
pub struct BranchLayout {
    pub condition: u32,
    /// The condition contains `initial()` or `sample()`: it may fire at the start time.
    pub fires_at_start: bool,
    /// The condition contains `terminal()`: the run's end is an event for it.
    pub uses_terminal: bool,
    pub actions: Vec<ActionLayout>,
}

#[derive(Clone, Debug)]
pub enum ActionLayout {
    Assign {
        slot: u32,
        output: u32,
    },
    Reinit {
        state: usize,
        output: u32,
    },
    Assert {
        output: u32,
        message: String,
        warning: bool,
    },
    Terminate {
        message: String,
    },
}

/// The allowed range of a result column, from its variable's `min` and `max`. `slack` is
/// 1e-3 of the larger of the bound's magnitude and the variable's nominal value: rounding
/// and the solver's error stay far inside it, a diverging run does not.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColumnRange {
    pub column: u32,
    pub min: f64,
    pub max: f64,
    pub slack: f64,
}

/// A result column: a slot, a negated slot, or a constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Column {
    Slot(u32),
    NegatedSlot(u32),
    Const(f64),
}

#[derive(Clone, Debug)]
pub struct CompiledModel {
    pub n_vars: usize,
    /// Flat variable of each state, in state vector order.
    pub states: Vec<u32>,
    pub segments: Vec<Segment>,
    pub discrete: Tape,
    pub whens: Vec<Vec<BranchLayout>>,
    /// Asserts outside when-clauses: output of the discrete tape, message, warning.
    pub asserts: Vec<(u32, String, bool)>,
    pub names: Vec<String>,
    pub columns: Vec<Column>,
    /// The `min`/`max` range of each result column that has one (see [`ColumnRange`]).
    pub ranges: Vec<ColumnRange>,
    /// Per flat variable: start value (0 if none), fixed, nominal.
    pub start: Vec<f64>,
    pub fixed: Vec<bool>,
    pub nominal: Vec<f64>,
    /// Values of parameters, written to their slots once.
    pub parameters: Vec<(u32, f64)>,
    /// Flat variables assigned in when-clauses.
    pub discrete_vars: Vec<u32>,
    /// Integer, Boolean and enumeration unknowns defined outside when-clauses (a Boolean
    /// of a friction mode solved with its loop): event iteration watches their values
    /// rounded to integers, as they are discrete-time (spec 3.8.3).
    pub typed_discrete: Vec<u32>,
    /// The initialization's residuals, as outputs.
    pub initial: Tape,
    /// The states, then the discrete variables, the initialization solves for, then the
    /// `pre` slots (`2n + v`) it solves for.
    pub init_unknowns: Vec<u32>,
    /// The discrete unknowns of the initialization (assigned in when-clauses, not on
    /// `initial()`): their when-clauses are not active then, so `v = pre(v)` (spec 8.6) and
    /// the initialization writes each value to its `pre` slot too.
    pub init_discrete: Vec<u32>,
    /// The initialization sorted into blocks solved in order (indices into `initial`'s
    /// outputs and `init_unknowns`).
    pub init_blocks: Vec<crate::structure::InitBlock>,
    /// Per tape (segments, then discrete): for each relation whose crossing function is
    /// `c*time + (parameters and discrete variables)`, `Some(c)`: it switches at a time known
    /// in advance, scheduled as a time event.
    pub time_relations: Vec<Vec<Option<f64>>>,
    /// The smallest delay time, which bounds the step size.
    pub min_delay: Option<f64>,
    /// The delay time of every delay (tapes in order), if it is a parameter expression.
    pub delay_times: Vec<Option<f64>>,
    /// Per tape: (start, interval) of each `sample`.
    pub samples: Vec<Vec<(f64, f64)>>,
    /// The samples whose times the initialization gives (see [`super::timing`]).
    pub sample_times: Option<super::timing::SampleTimes>,
    /// The user functions `Node::Call` indexes.
    pub functions: crate::flat::Functions,
    /// How the tunable parameters (a sweep's) take new values; see [`CompiledModel::retune`].
    pub tuning: super::tuning::Tuning,
}

/// Whether a node satisfying `pred` is reachable from `root`.
fn reaches(dae: &Dae, root: ExprId, pred: impl Fn(&Node) -> bool) -> bool {
    let mut found = false;
    dae.graph.visit(root, &mut |n| found |= pred(n));
    found
}

/// See [`CompiledModel::time_relations`]: the crossing function `lhs - rhs` must be
/// `c*time + (parameters and discrete variables)` with a constant `c != 0`; returns `c`.
/// `scratch` is the copy of the graph the derivative is built in.
/// A slope that reads tunable parameters adds to `untunable`: the compiled one is fixed.
fn time_relation(
    dae: &Dae,
    scratch: &mut Option<ExprGraph>,
    info: &crate::symbolic::RelationInfo,
    untunable: &mut Vec<String>,
) -> Option<f64> {
    let continuous = |dae: &Dae, e: ExprId| {
        reaches(dae, e, |n| match n {
            Node::Var(v) | Node::Der(v) => dae.roles[v.0 as usize] == Role::Unknown,
            Node::Delay(..) | Node::Call(..) => true,
            _ => false,
        })
    };
    let uses_time = |dae: &Dae, e: ExprId| reaches(dae, e, |n| matches!(n, Node::Time));
    if continuous(dae, info.lhs)
        || continuous(dae, info.rhs)
        || !(uses_time(dae, info.lhs) || uses_time(dae, info.rhs))
    {
        return None;
    }
    let graph = scratch.get_or_insert_with(|| dae.graph.clone());
    let g = graph.sub(info.lhs, info.rhs);
    let time = graph.time();
    let slope = crate::symbolic::diff_leaf(graph, g, time).ok()?;
    if graph.is_tunable(slope) {
        untunable.push("the rate of a relation on time reads a swept parameter".into());
    }
    graph.as_const(slope).filter(|c| *c != 0.0 && c.is_finite())
}

pub fn slot_of(n: usize) -> impl Fn(&Node) -> Option<u32> {
    move |node| match node {
        Node::Var(v) | Node::Param(v) => Some(v.0),
        Node::Der(v) => Some(n as u32 + v.0),
        Node::Pre(v) => Some(2 * n as u32 + v.0),
        _ => None,
    }
}

fn unknown_slot(n: usize, u: Unknown) -> u32 {
    match u {
        Unknown::Var(v) => v.0,
        Unknown::Der(v) => n as u32 + v.0,
    }
}

/// The sorted system of `analysis` compiled to tapes, with what the runtime needs besides.
pub fn compile(model: &FlatModel, analysis: &Analysis) -> Result<CompiledModel, TapeError> {
    let (dae, sorted) = (&analysis.dae, &analysis.sorted);
    let n = model.variables.len();
    let segments = segments(dae, sorted, n)?;
    let (discrete, whens, asserts) = discrete_tape(dae, sorted, n)?;
    let (names, columns) = columns(model, dae, &analysis.aliases);
    let initial = initial_tape(dae, &analysis.init, n)?;
    let tapes: Vec<&Tape> = segments
        .iter()
        .map(|s| &s.tape)
        .chain([&discrete])
        .collect();
    let mut untunable = dae.untunable.clone();
    untunable.extend(super::tuning::fixed_uses(&dae.graph, &tapes));
    let time_relations = time_relations(dae, &tapes, &mut untunable);
    let super::timing::Timing {
        min_delay,
        delay_times,
        samples,
        sample_times,
    } = super::timing::timing(dae, &tapes, n, sorted)?;
    Ok(CompiledModel {
        n_vars: n,
        states: sorted.states.iter().map(|v| v.0).collect(),
        segments,
        discrete,
        whens,
        asserts,
        names,
        columns,
        ranges: column_ranges(dae),
        start: dae.start.iter().map(|s| s.unwrap_or(0.0)).collect(),
        fixed: dae.fixed.clone(),
        nominal: nominals(dae),
        parameters: parameter_values(dae, n),
        discrete_vars: discrete_vars(dae, n),
        typed_discrete: typed_discrete(model, dae, n),
        initial,
        init_unknowns: (analysis.init.free_states.iter())
            .chain(&analysis.init.discrete)
            .map(|v| v.0)
            .chain(analysis.init.pre.iter().map(|v| (2 * n) as u32 + v.0))
            .collect(),
        init_discrete: analysis.init.discrete.iter().map(|v| v.0).collect(),
        init_blocks: analysis.init.blocks.clone(),
        time_relations,
        min_delay,
        delay_times,
        samples,
        sample_times,
        functions: crate::flat::Functions::new(model.functions.clone()),
        tuning: super::tuning::tuning(model, dae, untunable)?,
    })
}

/// The tape of the initial equations' residuals, one output each.
fn initial_tape(dae: &Dae, init: &InitSystem, n: usize) -> Result<Tape, TapeError> {
    let steps: Vec<Step> = init
        .equations
        .iter()
        .enumerate()
        .map(|(i, r)| Step::Output {
            index: i as u32,
            expr: r.expr,
        })
        .collect();
    Tape::compile(&dae.graph, &steps, &slot_of(n))
}

/// Per variable, its nominal magnitude (1 without one; never zero).
fn nominals(dae: &Dae) -> Vec<f64> {
    dae.nominal
        .iter()
        .map(|s| s.map_or(1.0, f64::abs).max(1e-300))
        .collect()
}

/// The variables with a value known before the run (parameters), with that value.
fn parameter_values(dae: &Dae, n: usize) -> Vec<(u32, f64)> {
    (0..n)
        .filter_map(|v| dae.values[v].map(|x| (v as u32, x)))
        .collect()
}

fn discrete_vars(dae: &Dae, n: usize) -> Vec<u32> {
    (0..n)
        .filter(|v| dae.roles[*v] == Role::Discrete)
        .map(|v| v as u32)
        .collect()
}

/// The Integer, Boolean or enumeration unknowns outside when-clauses (`mode = if v > 0
/// then 1 else 2`): their `pre` must follow them through event iteration.
fn typed_discrete(model: &FlatModel, dae: &Dae, n: usize) -> Vec<u32> {
    use crate::flat::ScalarType;
    let discrete_type = |v: usize| {
        let ty = &model.variables[v].ty;
        matches!(
            ty,
            ScalarType::Integer | ScalarType::Boolean | ScalarType::Enumeration { .. }
        )
    };
    (0..n)
        .filter(|&v| dae.roles[v] == Role::Unknown && discrete_type(v))
        .map(|v| v as u32)
        .collect()
}

/// Per tape, per relation: its rate along time, if it is a relation on time alone (see
/// [`time_relation`]). Slopes are found by differentiating in a copy of the graph, made
/// when first needed.
fn time_relations(
    dae: &Dae,
    tapes: &[&Tape],
    untunable: &mut Vec<String>,
) -> Vec<Vec<Option<f64>>> {
    let mut scratch = None;
    tapes
        .iter()
        .map(|t| {
            t.relations()
                .iter()
                .map(|r| time_relation(dae, &mut scratch, r, untunable))
                .collect()
        })
        .collect()
}

fn segments(dae: &Dae, sorted: &SortedSystem, n: usize) -> Result<Vec<Segment>, TapeError> {
    let slots = slot_of(n);
    let mut out = Vec::new();
    let mut run: Vec<Step> = Vec::new();
    let mut run_eqs = Vec::new();
    for block in &sorted.blocks {
        match block {
            SolvedBlock::Explicit {
                unknown,
                value,
                equation,
            } => {
                run.push(Step::Assign {
                    slot: unknown_slot(n, *unknown),
                    expr: *value,
                });
                run_eqs.push(*equation);
            }
            SolvedBlock::Implicit {
                unknown,
                residual,
                equation,
            } => {
                flush(dae, &mut run, &mut run_eqs, &mut out, &slots)?;
                let steps = [Step::Output {
                    index: 0,
                    expr: *residual,
                }];
                out.push(Segment {
                    tape: Tape::compile(&dae.graph, &steps, &slots)?,
                    steps: steps.to_vec(),
                    tear_slots: vec![unknown_slot(n, *unknown)],
                    linear: false,
                    equations: vec![*equation],
                });
            }
            SolvedBlock::Torn(torn) => {
                flush(dae, &mut run, &mut run_eqs, &mut out, &slots)?;
                out.push(torn_segment(dae, torn, n, &slots)?);
            }
        }
    }
    flush(dae, &mut run, &mut run_eqs, &mut out, &slots)?;
    Ok(out)
}

fn flush(
    dae: &Dae,
    run: &mut Vec<Step>,
    eqs: &mut Vec<usize>,
    out: &mut Vec<Segment>,
    slots: &dyn Fn(&Node) -> Option<u32>,
) -> Result<(), TapeError> {
    if run.is_empty() {
        return Ok(());
    }
    out.push(Segment {
        tape: Tape::compile(&dae.graph, run, slots)?,
        steps: run.clone(),
        tear_slots: Vec::new(),
        linear: true,
        equations: std::mem::take(eqs),
    });
    run.clear();
    Ok(())
}

fn torn_segment(
    dae: &Dae,
    torn: &TornSystem,
    n: usize,
    slots: &dyn Fn(&Node) -> Option<u32>,
) -> Result<Segment, TapeError> {
    let mut steps: Vec<Step> = torn
        .inner
        .iter()
        .map(|(u, value, _)| Step::Assign {
            slot: unknown_slot(n, *u),
            expr: *value,
        })
        .collect();
    for (i, (residual, _)) in torn.residuals.iter().enumerate() {
        steps.push(Step::Output {
            index: i as u32,
            expr: *residual,
        });
    }
    let equations = torn
        .inner
        .iter()
        .map(|x| x.2)
        .chain(torn.residuals.iter().map(|r| r.1))
        .collect();
    Ok(Segment {
        tape: Tape::compile(&dae.graph, &steps, slots)?,
        steps: steps.clone(),
        tear_slots: torn.tear.iter().map(|u| unknown_slot(n, *u)).collect(),
        linear: torn.linear,
        equations,
    })
}

type DiscreteParts = (Tape, Vec<Vec<BranchLayout>>, Vec<(u32, String, bool)>);

/// The discrete tape: outputs are when-conditions, assigned values, reinit values and
/// assert conditions, in the order of the when-clauses.
fn discrete_tape(dae: &Dae, sorted: &SortedSystem, n: usize) -> Result<DiscreteParts, TapeError> {
    let mut steps = Vec::new();
    let output = |expr: ExprId, steps: &mut Vec<Step>| {
        let index = steps.len() as u32;
        steps.push(Step::Output { index, expr });
        index
    };
    let state_index = |v: VarId| sorted.states.iter().position(|s| *s == v);
    let mut whens = Vec::new();
    for clause in &dae.whens {
        let mut branches = Vec::new();
        for branch in &clause.branches {
            let condition = output(branch.condition, &mut steps);
            let mut actions = Vec::new();
            for action in &branch.actions {
                actions.push(match action {
                    WhenAction::Assign(v, e, _) => ActionLayout::Assign {
                        slot: v.0,
                        output: output(*e, &mut steps),
                    },
                    WhenAction::Reinit(v, e, _) => ActionLayout::Reinit {
                        state: state_index(*v).unwrap_or(usize::MAX),
                        output: output(*e, &mut steps),
                    },
                    WhenAction::Assert(a) => ActionLayout::Assert {
                        output: output(a.condition, &mut steps),
                        message: a.message.clone(),
                        warning: a.warning,
                    },
                    WhenAction::Terminate(m, _) => ActionLayout::Terminate { message: m.clone() },
                });
            }
            let fires_at_start = reaches(dae, branch.condition, |n| {
                matches!(n, Node::Initial | Node::Sample(..))
            });
            let uses_terminal = reaches(dae, branch.condition, |n| matches!(n, Node::Terminal));
            branches.push(BranchLayout {
                condition,
                fires_at_start,
                uses_terminal,
                actions,
            });
        }
        whens.push(branches);
    }
    let asserts = dae
        .asserts
        .iter()
        .map(|a| {
            (
                output(a.condition, &mut steps),
                a.message.clone(),
                a.warning,
            )
        })
        .collect();
    Ok((
        Tape::compile(&dae.graph, &steps, &slot_of(n))?,
        whens,
        asserts,
    ))
}

/// The flat variables that are result columns, in column order: every one that is not a
/// parameter, in flat order.
fn result_variables(dae: &Dae) -> impl Iterator<Item = usize> + '_ {
    (0..dae.roles.len()).filter(|v| dae.roles[*v] != Role::Parameter)
}

/// The ranges of the result columns, in the order of [`columns`].
fn column_ranges(dae: &Dae) -> Vec<ColumnRange> {
    result_variables(dae)
        .enumerate()
        .filter(|(_, v)| dae.min[*v].is_some() || dae.max[*v].is_some())
        .map(|(column, v)| {
            let (min, max) = (dae.min[v], dae.max[v]);
            let scale = [min, max, dae.nominal[v]]
                .into_iter()
                .flatten()
                .map(f64::abs)
                .filter(|b| b.is_finite())
                .fold(0.0, f64::max);
            ColumnRange {
                column: column as u32,
                min: min.unwrap_or(f64::NEG_INFINITY),
                max: max.unwrap_or(f64::INFINITY),
                slack: 1e-3 * if scale > 0.0 { scale } else { 1.0 },
            }
        })
        .collect()
}

/// The result columns ([`result_variables`]) by name; aliases read what they alias.
fn columns(model: &FlatModel, dae: &Dae, aliases: &[Alias]) -> (Vec<String>, Vec<Column>) {
    let mut alias_of = vec![None; model.variables.len()];
    for a in aliases {
        alias_of[a.var.0 as usize] = Some(a.value);
    }
    let mut names = Vec::new();
    let mut columns = Vec::new();
    for v in result_variables(dae) {
        names.push(model.variables[v].name.clone());
        columns.push(match alias_of[v] {
            Some(AliasValue::Const(c)) => Column::Const(c),
            Some(AliasValue::Var { of, negated: false }) => Column::Slot(of.0),
            Some(AliasValue::Var { of, negated: true }) => Column::NegatedSlot(of.0),
            None => Column::Slot(v as u32),
        });
    }
    (names, columns)
}
