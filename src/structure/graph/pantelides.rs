//! Structural index reduction (Pantelides): reads an incidence over variables some of which
//! are time derivatives of others (`der`) and returns the system extended with the
//! differentiated equations and new derivative variables, with a matching of the highest
//! differentiated equations to the unknowns; or the equation that cannot be matched.

use super::incidence::Incidence;
use super::matching::{Matching, Visited, extend_matching, maximum_matching};
use super::singular::singular_parts;
use std::collections::VecDeque;

/// The result of index reduction.
///
/// Equations `0..n` are the caller's; later ones are structural derivatives, in creation
/// order, with `eq_derivative_of[e]` the equation `e` differentiates. A derivative's row
/// holds, for every variable `x` of the equation it differentiates, `der(x)` and `x`
/// (all derivatives first, in the original row order; duplicates removed). Variables from
/// `inc.n_vars` (input) upward are new derivatives, listed in `new_vars` as
/// `(new variable, variable it is the derivative of)` and recorded in `der`.
///
/// `matching` matches every equation that was not differentiated further (the caller's
/// undifferentiated ones and the highest derivatives) to an unknown: a variable `v` with
/// `der[v] == None`. Equations that were differentiated are unmatched, as are variables
/// that have a derivative (they are states or become dummy-related in state selection).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IndexReduction {
    pub inc: Incidence,
    pub der: Vec<Option<u32>>,
    pub eq_derivative_of: Vec<Option<u32>>,
    pub new_vars: Vec<(u32, u32)>,
    pub matching: Matching,
}

/// The system is structurally singular: even treating each variable together with all its
/// derivatives as one unknown, equation `eq` cannot be matched. `over_determined_eqs` is the
/// over-determined part (ascending) of that merged system, for the error message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StructurallySingular {
    pub eq: u32,
    pub over_determined_eqs: Vec<u32>,
}

/// Pantelides' algorithm. Unknowns are the variables with `der[v] == None`; the others are
/// known (states). Starting from a maximum matching of the unknowns, every unmatched
/// equation is augmented; when that fails, every visited equation is differentiated, every
/// visited variable gets a derivative, the visited pairs are carried over to their
/// derivatives, and the derivative of the failing equation is tried next.
///
/// `der` is extended in place (to `inc.n_vars` entries, then with the new variables) and
/// also returned in the result. Fails without differentiating anything when the system is
/// structurally singular in the merged sense (this is exactly when Pantelides would not
/// terminate), so the loop always terminates.
pub fn pantelides(
    inc: &Incidence,
    der: &mut Vec<Option<u32>>,
) -> Result<IndexReduction, StructurallySingular> {
    der.resize(inc.n_vars, None);
    check_merged(inc, der)?;
    let mut s = Reducer {
        inc: inc.clone(),
        der: std::mem::take(der),
        eq_derivative_of: vec![None; inc.n_eqs()],
        derived_into: vec![None; inc.n_eqs()],
        new_vars: Vec::new(),
        extra: Vec::new(),
    };
    let mut m = s.initial_matching();
    let mut work: VecDeque<u32> = m.unmatched_eqs().into();
    let mut visited = Visited::new();
    while let Some(k) = work.pop_front() {
        let mut i = k;
        loop {
            let der_now = &s.der;
            let unknown = |v: u32| der_now[v as usize].is_none();
            if extend_matching(&s.inc, &mut m, i, Some(&unknown), &mut visited) {
                break;
            }
            i = s.differentiate(&mut m, &visited, i, &mut work);
        }
    }
    *der = s.der.clone();
    Ok(IndexReduction {
        inc: s.inc,
        der: s.der,
        eq_derivative_of: s.eq_derivative_of,
        new_vars: s.new_vars,
        matching: m,
    })
}

/// Matches equations to variable families (a variable merged with all its derivatives).
/// Every equation must be matched, or Pantelides would differentiate forever.
fn check_merged(inc: &Incidence, der: &[Option<u32>]) -> Result<(), StructurallySingular> {
    let root = family_roots(der);
    let merged = Incidence {
        n_vars: inc.n_vars,
        rows: inc
            .rows
            .iter()
            .map(|r| r.iter().map(|&v| root[v as usize]).collect())
            .collect(),
    };
    let m = maximum_matching(&merged);
    match m.unmatched_eqs().first() {
        None => Ok(()),
        Some(&eq) => Err(StructurallySingular {
            eq,
            over_determined_eqs: singular_parts(&merged, &m).over_determined_eqs,
        }),
    }
}

/// Each variable's family root: the variable it is a (repeated) derivative of, or itself.
/// Panics on a malformed `der` (out of range, two variables sharing a derivative, or a
/// cycle), which is a bug in the caller.
fn family_roots(der: &[Option<u32>]) -> Vec<u32> {
    let mut anti: Vec<Option<u32>> = vec![None; der.len()];
    for (v, d) in der.iter().enumerate() {
        if let Some(d) = *d {
            assert!((d as usize) < der.len(), "der[{v}] = {d} out of range");
            assert!(
                anti[d as usize].is_none(),
                "v{d} is the derivative of two variables"
            );
            anti[d as usize] = Some(v as u32);
        }
    }
    (0..der.len() as u32)
        .map(|v| {
            let mut r = v;
            for _ in 0..=der.len() {
                match anti[r as usize] {
                    Some(a) => r = a,
                    None => return r,
                }
            }
            panic!("der has a cycle through v{v}");
        })
        .collect()
}

/// The growing system while Pantelides runs.
struct Reducer {
    inc: Incidence,
    der: Vec<Option<u32>>,
    eq_derivative_of: Vec<Option<u32>>,
    /// Equation -> its derivative, once differentiated.
    derived_into: Vec<Option<u32>>,
    new_vars: Vec<(u32, u32)>,
    /// Derivatives created for variables that were not visited (see `differentiate`).
    extra: Vec<u32>,
}

impl Reducer {
    /// Maximum matching of the equations to the unknowns only.
    fn initial_matching(&self) -> Matching {
        let unknown = |v: &&u32| self.der[**v as usize].is_none();
        let filtered = Incidence {
            n_vars: self.inc.n_vars,
            rows: self
                .inc
                .rows
                .iter()
                .map(|r| r.iter().filter(unknown).copied().collect())
                .collect(),
        };
        maximum_matching(&filtered)
    }

    /// One Pantelides step after a failed augmentation from `i`; returns `i`'s derivative.
    fn differentiate(
        &mut self,
        m: &mut Matching,
        vis: &Visited,
        i: u32,
        work: &mut VecDeque<u32>,
    ) -> u32 {
        for &v in &vis.vars {
            self.derivative_var(v);
        }
        self.extra.clear();
        for &e in &vis.eqs {
            self.differentiate_eq(e);
        }
        m.grow(self.inc.n_eqs(), self.inc.n_vars);
        for &v in &vis.vars {
            let e = m.var_to_eq[v as usize]
                .take()
                .expect("visited variable is matched");
            m.eq_to_var[e as usize] = None;
            let (de, dv) = (self.derived_into[e as usize], self.der[v as usize]);
            m.set(de.unwrap(), dv.unwrap());
        }
        // A failed search visits every unknown of the visited equations, so this should not
        // happen; if it does, the unknown just became known and its equation must rematch.
        for &v in &self.extra {
            if let Some(e) = m.var_to_eq[v as usize].take() {
                m.eq_to_var[e as usize] = None;
                work.push_back(e);
            }
        }
        self.derived_into[i as usize].unwrap()
    }

    /// The derivative of `v`, created (as a new variable) if it does not exist.
    fn derivative_var(&mut self, v: u32) -> u32 {
        if let Some(d) = self.der[v as usize] {
            return d;
        }
        let d = self.inc.push_var();
        self.der[v as usize] = Some(d);
        self.der.push(None);
        self.new_vars.push((d, v));
        d
    }

    /// Appends the structural derivative of equation `e`.
    fn differentiate_eq(&mut self, e: u32) {
        let row = self.inc.rows[e as usize].clone();
        let mut new_row = Vec::with_capacity(2 * row.len());
        for &x in &row {
            if self.der[x as usize].is_none() {
                self.extra.push(x);
            }
            new_row.push(self.derivative_var(x));
        }
        new_row.extend_from_slice(&row);
        let de = self.inc.push_row(dedup_keep_first(new_row));
        self.eq_derivative_of.push(Some(e));
        self.derived_into.push(None);
        self.derived_into[e as usize] = Some(de);
    }
}

/// Removes repeated ids, keeping each one's first position. O(k log k): rows can be long
/// (a sum over many flows), so no quadratic scan.
fn dedup_keep_first(row: Vec<u32>) -> Vec<u32> {
    let mut keyed: Vec<(u32, usize)> = row.into_iter().enumerate().map(|(i, v)| (v, i)).collect();
    keyed.sort_unstable();
    keyed.dedup_by_key(|&mut (v, _)| v);
    keyed.sort_unstable_by_key(|&(_, i)| i);
    keyed.into_iter().map(|(v, _)| v).collect()
}

#[cfg(test)]
#[path = "pantelides_tests.rs"]
mod tests;
