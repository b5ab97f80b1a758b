//! Alias elimination: reads the DAE's continuous equations and removes those of the form
//! `a = b`, `a = -b` and `a = c` (c constant) between unknowns, replacing each eliminated
//! variable everywhere (equations, initial equations, when-clauses, asserts) by its
//! representative or its constant. The representative of a group takes the group's start,
//! fixed, nominal and stateSelect attributes; two fixed start values that disagree are an
//! error. Returns the eliminated variables so results can show them again.

use super::dae::{Attribute, Dae, Role, TunedAttribute, WhenAction};
use super::error::{StructureError, StructureErrorKind as Kind};
use crate::flat::{FlatModel, ScalarType, StateSelect, VarId, Variability};
use crate::symbolic::{ExprGraph, ExprId, Node};

/// An eliminated variable and what it equals.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AliasValue {
    /// `var = of` or `var = -of`.
    Var {
        of: VarId,
        negated: bool,
    },
    Const(f64),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alias {
    pub var: VarId,
    pub value: AliasValue,
}

/// What one equation says, if it is an alias equation.
enum AliasEq {
    Pair(VarId, VarId, bool),
    Const(VarId, f64),
}

/// Union-find with signs: `value(v) = sign[v] * value(parent[v])`.
struct Groups {
    parent: Vec<u32>,
    negated: Vec<bool>,
    constant: Vec<Option<f64>>,
    /// Per root: whether a state is in the group (such a group never becomes a constant).
    has_state: Vec<bool>,
    /// Per root: the fixed start value a member gave the group (of the root's sign).
    fixed_start: Vec<Option<f64>>,
}

impl Groups {
    fn new(states: &[bool]) -> Groups {
        let n = states.len();
        Groups {
            parent: (0..n as u32).collect(),
            negated: vec![false; n],
            constant: vec![None; n],
            has_state: states.to_vec(),
            fixed_start: vec![None; n],
        }
    }

    /// The root of `v` and whether `v = -root`.
    fn find(&mut self, v: u32) -> (u32, bool) {
        let mut path = Vec::new();
        let mut x = v;
        while self.parent[x as usize] != x {
            path.push(x);
            x = self.parent[x as usize];
        }
        // Compress: walk back from the node nearest the root.
        let mut acc = false;
        for &p in path.iter().rev() {
            acc ^= self.negated[p as usize];
            self.negated[p as usize] = acc;
            self.parent[p as usize] = x;
        }
        (
            x,
            if path.is_empty() {
                false
            } else {
                self.negated[v as usize]
            },
        )
    }
}

pub fn eliminate_aliases(dae: &mut Dae, model: &FlatModel) -> Result<Vec<Alias>, StructureError> {
    let states = dae.state_flags();
    let mut groups = Groups::new(&states);
    let mut kept = Vec::new();
    for eq in std::mem::take(&mut dae.equations) {
        let eligible = |v: VarId| dae.roles[v.0 as usize] == Role::Unknown;
        let merged = match alias_equation(&dae.graph, eq.expr) {
            Some(AliasEq::Pair(a, b, neg))
                if eligible(a)
                    && eligible(b)
                    && !pre_fixed_apart(dae, model, &mut groups, (a, b, neg)) =>
            {
                join(&mut groups, a, b, neg)
            }
            Some(AliasEq::Const(a, c))
                if eligible(a)
                    && !states[a.0 as usize]
                    && !pre_fixed_other(dae, model, &mut groups, a, c) =>
            {
                fix(&mut groups, a, c)
            }
            _ => false,
        };
        if !merged {
            kept.push(eq);
        }
    }
    dae.equations = kept;
    let aliases = choose_representatives(dae, &mut groups, &states, model)?;
    substitute(dae, &aliases);
    Ok(aliases)
}

/// Whether `a = ±b` joins two groups of discrete variables whose fixed start values differ:
/// for a discrete variable `fixed` fixes `pre(v)` at the initialization (spec 8.6), which
/// `a = b` does not relate, so the equation is kept and both `pre` values stay
/// (`Modelica.Electrical.Digital.Examples.WiredX`). Records the group's fixed start when
/// the two are joined. Continuous variables are joined, their conflict reported later.
fn pre_fixed_apart(
    dae: &Dae,
    model: &FlatModel,
    groups: &mut Groups,
    (a, b, negated): (VarId, VarId, bool),
) -> bool {
    let discrete = |v: VarId| is_discrete(model, v);
    let fixed = |v: u32| fixed_start(dae, v);
    let ((ra, na), (rb, nb)) = (groups.find(a.0), groups.find(b.0));
    let sign = |x: f64, flip: bool| if flip { -x } else { x };
    let start_a = groups.fixed_start[ra as usize].or(fixed(ra));
    let start_b = groups.fixed_start[rb as usize].or(fixed(rb));
    // ra = (na ^ negated ^ nb) rb
    let from_a = start_a.map(|x| sign(x, na ^ negated ^ nb));
    if ra != rb && discrete(a) && discrete(b) && from_a.zip(start_b).is_some_and(|(x, y)| x != y) {
        return true;
    }
    if ra != rb {
        groups.fixed_start[rb as usize] = start_b.or(from_a);
    }
    false
}

/// Whether `a = c` fixes a discrete variable whose fixed start is another value: its
/// `pre(a)` at the initialization is that start (spec 8.6), not `c`, so `a` is not replaced
/// by the constant everywhere (`pre(aux)` read after `aux(start = 0, fixed = true) = 5`
/// is 0 at the initialization, then 5); the equation is kept.
fn pre_fixed_other(dae: &Dae, model: &FlatModel, groups: &mut Groups, a: VarId, c: f64) -> bool {
    if !is_discrete(model, a) {
        return false;
    }
    let (r, negated) = groups.find(a.0);
    let start_r = groups.fixed_start[r as usize].or(fixed_start(dae, r));
    let start_a = start_r.map(|x| if negated { -x } else { x });
    start_a.or(fixed_start(dae, a.0)).is_some_and(|x| x != c)
}

/// A discrete-time variable: declared `discrete`, or of a type other than Real.
fn is_discrete(model: &FlatModel, v: VarId) -> bool {
    let var = &model.variables[v.0 as usize];
    var.variability == Variability::Discrete || var.ty != ScalarType::Real
}

/// The start value of variable `v` when it is `fixed`.
fn fixed_start(dae: &Dae, v: u32) -> Option<f64> {
    dae.fixed[v as usize]
        .then_some(dae.start[v as usize])
        .flatten()
}

fn join(groups: &mut Groups, a: VarId, b: VarId, negated: bool) -> bool {
    let ((ra, na), (rb, nb)) = (groups.find(a.0), groups.find(b.0));
    if ra == rb {
        return false; // a cycle of aliases: keep the equation (it is then checked structurally)
    }
    let (ca, cb) = (groups.constant[ra as usize], groups.constant[rb as usize]);
    let (sa, sb) = (groups.has_state[ra as usize], groups.has_state[rb as usize]);
    if (ca.is_some() && cb.is_some()) || (ca.is_some() && sb) || (cb.is_some() && sa) {
        return false;
    }
    groups.has_state[rb as usize] = sa || sb;
    // a = s_a ra, b = s_b rb, a = s b  =>  ra = s_a s s_b rb
    groups.parent[ra as usize] = rb;
    groups.negated[ra as usize] = na ^ negated ^ nb;
    if let Some(c) = ca {
        groups.constant[rb as usize] = Some(if groups.negated[ra as usize] { -c } else { c });
    }
    true
}

fn fix(groups: &mut Groups, a: VarId, c: f64) -> bool {
    let (r, negated) = groups.find(a.0);
    if groups.constant[r as usize].is_some() || groups.has_state[r as usize] {
        return false;
    }
    groups.constant[r as usize] = Some(if negated { -c } else { c });
    true
}

/// Recognises `a - b`, `a + b`, `-a + b`, `a`, `-a`, `a - c`, `c - a`, `a + c`.
fn alias_equation(g: &ExprGraph, r: ExprId) -> Option<AliasEq> {
    let var = |e: ExprId| match g.node(e) {
        Node::Var(v) => Some(*v),
        _ => None,
    };
    let neg_var = |e: ExprId| match g.node(e) {
        Node::Neg(x) => var(*x),
        _ => None,
    };
    match g.node(r) {
        Node::Var(a) => Some(AliasEq::Const(*a, 0.0)),
        Node::Neg(x) => var(*x).map(|a| AliasEq::Const(a, 0.0)),
        Node::Sub(x, y) | Node::Add(x, y) => {
            let minus = matches!(g.node(r), Node::Sub(..));
            match (var(*x), var(*y), g.as_const(*x), g.as_const(*y)) {
                (Some(a), Some(b), ..) => Some(AliasEq::Pair(a, b, !minus)),
                (Some(a), _, _, Some(c)) => Some(AliasEq::Const(a, if minus { c } else { -c })),
                (_, Some(a), Some(c), _) => Some(AliasEq::Const(a, if minus { c } else { -c })),
                _ if !minus => neg_var(*x)
                    .zip(var(*y))
                    .map(|(a, b)| AliasEq::Pair(a, b, false)),
                _ => None,
            }
        }
        _ => None,
    }
}

/// Picks the representative of every group (a state, then the stronger stateSelect, then a
/// fixed start, then any start, then the lowest id), merges the members' attributes into
/// it and lists every other member as an alias.
fn choose_representatives(
    dae: &mut Dae,
    groups: &mut Groups,
    states: &[bool],
    model: &FlatModel,
) -> Result<Vec<Alias>, StructureError> {
    let n = dae.roles.len();
    let mut members: Vec<Vec<(u32, bool)>> = vec![Vec::new(); n];
    for v in 0..n as u32 {
        let (r, negated) = groups.find(v);
        if r != v || groups.constant[r as usize].is_some() {
            members[r as usize].push((v, negated));
        } else {
            members[r as usize].insert(0, (v, false));
        }
    }
    let mut aliases = Vec::new();
    for (root, group) in members.iter().enumerate() {
        if let Some(c) = groups.constant[root] {
            for &(v, negated) in group {
                let value = AliasValue::Const(if negated { -c } else { c });
                aliases.push(Alias {
                    var: VarId(v),
                    value,
                });
            }
        } else if group.len() > 1 {
            aliases.extend(merge_group(dae, group, states, model)?);
        }
    }
    aliases.sort_by_key(|a| a.var);
    Ok(aliases)
}

fn merge_group(
    dae: &mut Dae,
    group: &[(u32, bool)],
    states: &[bool],
    model: &FlatModel,
) -> Result<Vec<Alias>, StructureError> {
    let key = |&(v, _): &(u32, bool)| {
        let i = v as usize;
        (
            states[i],
            select_rank(dae.state_select[i]),
            dae.fixed[i],
            dae.start[i].is_some(),
            std::cmp::Reverse(v),
        )
    };
    let &(rep, rep_negated) = group.iter().max_by_key(|m| key(m)).unwrap_or(&group[0]);
    let mut out = Vec::new();
    for &(v, negated) in group.iter().filter(|(v, _)| *v != rep) {
        let flip = negated ^ rep_negated;
        merge_attributes(dae, rep as usize, v as usize, flip, model)?;
        let value = AliasValue::Var {
            of: VarId(rep),
            negated: flip,
        };
        out.push(Alias {
            var: VarId(v),
            value,
        });
    }
    Ok(out)
}

/// The attribute of `rep` taken from `member` follows it when it reads tunable parameters
/// (negated if `flip`); `rep`'s own expression, which it replaced, is dropped.
fn move_tuned(dae: &mut Dae, (rep, member): (usize, usize), attribute: Attribute, flip: bool) {
    let (rep, member) = (VarId(rep as u32), VarId(member as u32));
    dae.tuned_attributes
        .retain(|t| !(t.var == rep && t.attribute == attribute));
    let Some(expr) = dae.tuned(member, attribute) else {
        return;
    };
    let expr = if flip { dae.graph.neg(expr) } else { expr };
    dae.tuned_attributes.push(TunedAttribute {
        var: rep,
        attribute,
        expr,
    });
}

fn select_rank(s: StateSelect) -> u8 {
    match s {
        StateSelect::Never => 0,
        StateSelect::Avoid => 1,
        StateSelect::Default => 2,
        StateSelect::Prefer => 3,
        StateSelect::Always => 4,
    }
}

/// Moves the attributes of `member` (which equals `±rep`) onto `rep`.
fn merge_attributes(
    dae: &mut Dae,
    rep: usize,
    member: usize,
    flip: bool,
    model: &FlatModel,
) -> Result<(), StructureError> {
    let signed = |x: Option<f64>| x.map(|x| if flip { -x } else { x });
    let start = signed(dae.start[member]);
    if dae.fixed[member] {
        if dae.fixed[rep] && start != dae.start[rep] {
            let names = format!(
                "`{}` and `{}`",
                model.variables[rep].name, model.variables[member].name
            );
            return Err(StructureError::new(
                Kind::Unsupported {
                    construct: format!("{names} are aliases with different fixed start values"),
                },
                model.variables[member].origin.clone(),
            ));
        }
        dae.fixed[rep] = true;
        dae.start[rep] = start;
        move_tuned(dae, (rep, member), Attribute::Start, flip);
    } else if dae.start[rep].is_none() {
        dae.start[rep] = start;
        move_tuned(dae, (rep, member), Attribute::Start, flip);
    }
    if dae.nominal[rep].is_none() {
        dae.nominal[rep] = dae.nominal[member].map(f64::abs);
        move_tuned(dae, (rep, member), Attribute::Nominal, false);
    }
    if select_rank(dae.state_select[member]) > select_rank(dae.state_select[rep]) {
        dae.state_select[rep] = dae.state_select[member];
    }
    Ok(())
}

/// Replaces every eliminated variable in every expression of the DAE.
fn substitute(dae: &mut Dae, aliases: &[Alias]) {
    let mut replacement: Vec<Option<AliasValue>> = vec![None; dae.roles.len()];
    for a in aliases {
        replacement[a.var.0 as usize] = Some(a.value);
        dae.roles[a.var.0 as usize] = Role::Alias;
    }
    let roots = dae.expression_roots();
    let mut map = |g: &mut ExprGraph, node: &Node| {
        let (v, leaf): (VarId, fn(VarId) -> Node) = match node {
            Node::Var(v) => (*v, Node::Var),
            Node::Der(v) => (*v, Node::Der),
            Node::Pre(v) => (*v, Node::Pre),
            _ => return None,
        };
        Some(match replacement[v.0 as usize]? {
            AliasValue::Const(_) if matches!(node, Node::Der(_)) => g.constant(0.0),
            AliasValue::Const(c) => g.constant(c),
            AliasValue::Var { of, negated } => {
                let x = g.intern(leaf(of));
                if negated { g.neg(x) } else { x }
            }
        })
    };
    let new_roots = dae.graph.rewrite(&roots, &mut map);
    dae.set_expression_roots(&new_roots);
    for clause in &mut dae.whens {
        for branch in &mut clause.branches {
            for action in &mut branch.actions {
                if let WhenAction::Reinit(v, value, _) = action
                    && let Some(AliasValue::Var { of, negated }) = replacement[v.0 as usize]
                {
                    *v = of;
                    if negated {
                        *value = dae.graph.neg(*value);
                    }
                }
            }
        }
    }
}
