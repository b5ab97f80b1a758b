//! Derivative chains after Pantelides: reads the structural variables of index reduction
//! (each a flat variable and how often it is differentiated) and, where a variable `x` is
//! needed beyond its first derivative (index 3 and higher), adds auxiliary unknowns to the
//! DAE: the variable `der(x)` (so named in results and messages), `der(der(x))` after it if
//! needed, and so on, each with its defining equation `der(x) - [der(x)] = 0`. The
//! expression graph has `der` of a variable only; with these variables the second
//! derivative is `der` of the variable `der(x)`. Changes the DAE's variables (appended after
//! the model's), its equations (appended) and its expressions (`der(x)` rewritten to the
//! variable).

use std::collections::BTreeMap;

use super::dae::{Dae, Residual, Role};
use super::unknowns::Unknown;
use crate::flat::{Attributes, Connection, FlatModel, ScalarType, StateSelect, Variability};
use crate::flat::{VarId, Variable};
use crate::symbolic::{ExprGraph, ExprId, Node};

/// One structural variable of index reduction: `level` times differentiated `var`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Level {
    pub var: VarId,
    pub level: u32,
}

/// The auxiliary derivative variables of every chain longer than one derivative.
pub struct Chains {
    /// Per flat variable needing `der(der(..))`: its auxiliary variables `a_1 .. a_{K-1}`
    /// (`a_j` is the j-th derivative, `der(a_{K-1})` the K-th).
    aux: BTreeMap<VarId, Vec<VarId>>,
    /// `der(v)` equals the variable `next[v]` (from `x` to `a_1`, `a_j` to `a_{j+1}`).
    next: BTreeMap<VarId, VarId>,
    /// The new flat variables, in `VarId` order from the model's last one.
    pub variables: Vec<Variable>,
}

impl Chains {
    /// Adds the auxiliary variables to `dae` for every variable differentiated twice or more.
    pub fn new(levels: &[Level], dae: &mut Dae, model: &FlatModel) -> Chains {
        let mut highest: BTreeMap<VarId, u32> = BTreeMap::new();
        for l in levels {
            let h = highest.entry(l.var).or_insert(0);
            *h = (*h).max(l.level);
        }
        let mut chains = Chains {
            aux: BTreeMap::new(),
            next: BTreeMap::new(),
            variables: Vec::new(),
        };
        for (&x, &k) in highest.iter().filter(|(_, k)| **k >= 2) {
            let mut name = model.variable(x).name.clone();
            let mut below = x;
            let mut list = Vec::new();
            for _ in 1..k {
                name = format!("der({name})");
                let a = chains.add(dae, model, x, &name);
                chains.next.insert(below, a);
                list.push(a);
                below = a;
            }
            chains.aux.insert(x, list);
        }
        chains
    }

    fn add(&mut self, dae: &mut Dae, model: &FlatModel, of: VarId, name: &str) -> VarId {
        let id = VarId(dae.roles.len() as u32);
        dae.roles.push(Role::Unknown);
        dae.values.push(None);
        dae.start.push(None);
        dae.fixed.push(false);
        dae.nominal.push(None);
        dae.min.push(None);
        dae.max.push(None);
        dae.state_select.push(StateSelect::Default);
        let origin = model.variable(of).origin.clone();
        self.variables.push(Variable {
            name: name.to_string(),
            variability: Variability::Continuous,
            ty: ScalarType::Real,
            attributes: Attributes::default(),
            binding: None,
            causality: None,
            connection: Connection::Potential,
            description: "time derivative introduced by index reduction".to_string(),
            origin,
        });
        id
    }

    pub fn is_empty(&self) -> bool {
        self.next.is_empty()
    }

    /// The unknown that stands for `l`: `x`, `der(x)`, or an auxiliary variable (or `der`
    /// of the last one, for the highest derivative).
    pub fn unknown(&self, l: Level) -> Unknown {
        let aux = self.aux.get(&l.var).map_or(&[][..], Vec::as_slice);
        match l.level {
            0 => Unknown::Var(l.var),
            1 if aux.is_empty() => Unknown::Der(l.var),
            j if (j as usize) <= aux.len() => Unknown::Var(aux[j as usize - 1]),
            _ => Unknown::Der(*aux.last().expect("chain of two or more")),
        }
    }

    /// The variable integrated for a state at `l` (a level below the highest).
    pub fn state(&self, l: Level) -> VarId {
        self.unknown(l).var()
    }

    /// `der(v)` replaced by the variable that stands for it, where there is one.
    pub fn rename(&self, g: &mut ExprGraph, n: &Node) -> Option<ExprId> {
        match n {
            Node::Der(v) => self.next.get(v).map(|a| g.var(*a)),
            _ => None,
        }
    }

    /// `d/dt der(v)` when `der(v)` is a variable: `der` of that variable.
    pub fn second(&self, g: &mut ExprGraph, v: VarId) -> Option<ExprId> {
        self.next.get(&v).map(|a| g.der(*a))
    }

    /// Writes every `der(v)` that has a variable as that variable, in all expressions of
    /// the DAE.
    pub fn rename_all(&self, dae: &mut Dae) {
        if self.is_empty() {
            return;
        }
        let roots = dae.expression_roots();
        let renamed = dae.graph.rewrite(&roots, &mut |g, n| self.rename(g, n));
        dae.set_expression_roots(&renamed);
    }

    /// The defining equations `der(v) - a = 0`, and their unknowns `der(v)`.
    pub fn link_equations(&self, dae: &mut Dae, model: &FlatModel) -> Vec<Unknown> {
        let mut unknowns = Vec::new();
        for (&v, &a) in &self.next {
            let (d, x) = (dae.graph.der(v), dae.graph.var(a));
            let expr = dae.graph.sub(d, x);
            let family = self.family(v);
            let origin = model.variable(family).origin.clone();
            dae.equations.push(Residual { expr, origin });
            unknowns.push(Unknown::Der(v));
        }
        unknowns
    }

    /// The model variable an auxiliary variable is a derivative of (itself otherwise).
    fn family(&self, v: VarId) -> VarId {
        self.aux
            .iter()
            .find(|(x, list)| **x == v || list.contains(&v))
            .map_or(v, |(x, _)| *x)
    }
}
