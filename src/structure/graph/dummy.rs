//! Dummy-derivative state selection (Mattsson–Söderlind), structural part: reads an
//! [`IndexReduction`] and a state priority per variable and returns which variables stay
//! states and which derivative variables become algebraic "dummy derivatives".

use super::incidence::Incidence;
use super::matching::{Matching, Visited, extend_matching};
use super::pantelides::IndexReduction;

/// The selection. `dummy`: derivative variables that become ordinary algebraic unknowns.
/// `states`: variables `v` with a derivative `der[v]` that is not a dummy; the integrator
/// owns them and `der[v]` is their state derivative. Both ascending.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct StateSelection {
    pub states: Vec<u32>,
    pub dummy: Vec<u32>,
}

/// Mattsson–Söderlind on the structure. Level 1 takes the differentiated equations in their
/// highest form (derivatives not differentiated further) and, as columns, the highest
/// derivatives they contain that are derivatives of something; it selects as many columns
/// as there are rows such that the square submatrix is structurally nonsingular; those
/// columns become dummies. Level k+1 takes the rows' predecessors that are themselves
/// derivatives and, as columns, the antiderivatives of the columns just selected (those that
/// are themselves derivatives); repeat until no rows remain.
///
/// The column choice is the matroid greedy: columns are tried in order of preference for
/// being dummy and kept when the kept set still matches into the rows. The preference is
/// (lowest `priority` of the variable that would stop being a state, i.e. the candidate's
/// antiderivative; then candidates whose antiderivative is itself a derivative, so that
/// declared variables are kept as states; then lowest id). `priority` is higher = keep as
/// state (Modelica stateSelect never..always = -2..2).
///
/// Simplifications: purely structural (the static choice of MS, no numeric pivoting and no
/// dynamic state selection at run time); the choice is made over all differentiated
/// equations at once, which structurally equals doing it per set of coupled equations;
/// priorities are compared per level, not propagated through the equations (so `x` and
/// `vx` with `der(x) = vx` need both their priorities raised to keep both).
pub fn select_states(red: &IndexReduction, priority: &dyn Fn(u32) -> i32) -> StateSelection {
    let anti = antiderivatives(&red.der);
    let n_eqs = red.inc.n_eqs();
    let mut differentiated = vec![false; n_eqs];
    for p in red.eq_derivative_of.iter().flatten() {
        differentiated[*p as usize] = true;
    }
    let mut rows: Vec<u32> = (0..n_eqs as u32)
        .filter(|&e| red.eq_derivative_of[e as usize].is_some() && !differentiated[e as usize])
        .collect();
    let is_candidate = |v: u32| red.der[v as usize].is_none() && anti[v as usize].is_some();
    let mut cols = sorted_unique(
        rows.iter()
            .flat_map(|&e| red.inc.rows[e as usize].iter().copied())
            .filter(|&v| is_candidate(v)),
    );
    let mut dummy = Vec::new();
    while !rows.is_empty() && !cols.is_empty() {
        let chosen = choose_columns(&red.inc, &rows, &cols, &anti, priority);
        rows = sorted_unique(
            rows.iter()
                .filter_map(|&e| red.eq_derivative_of[e as usize])
                .filter(|&p| red.eq_derivative_of[p as usize].is_some()),
        );
        cols = sorted_unique(
            chosen
                .iter()
                .filter_map(|&v| anti[v as usize])
                .filter(|&a| anti[a as usize].is_some()),
        );
        dummy.extend(chosen);
    }
    dummy.sort_unstable();
    let states = (0..red.der.len() as u32)
        .filter(|&v| red.der[v as usize].is_some_and(|d| dummy.binary_search(&d).is_err()))
        .collect();
    StateSelection { states, dummy }
}

/// Inverse of `der`.
fn antiderivatives(der: &[Option<u32>]) -> Vec<Option<u32>> {
    let mut anti = vec![None; der.len()];
    for (v, d) in der.iter().enumerate() {
        if let Some(d) = *d {
            anti[d as usize] = Some(v as u32);
        }
    }
    anti
}

fn sorted_unique(ids: impl Iterator<Item = u32>) -> Vec<u32> {
    let mut v: Vec<u32> = ids.collect();
    v.sort_unstable();
    v.dedup();
    v
}

/// Greedy choice (`cols` ascending) of `rows.len()` columns (fewer if the rows are structurally rank
/// deficient) whose square submatrix with `rows` has a perfect matching.
fn choose_columns(
    inc: &Incidence,
    rows: &[u32],
    cols: &[u32],
    anti: &[Option<u32>],
    priority: &dyn Fn(u32) -> i32,
) -> Vec<u32> {
    let mut order: Vec<u32> = cols.to_vec();
    order.sort_by_key(|&c| {
        let a = anti[c as usize].unwrap();
        (priority(a), anti[a as usize].is_none(), c)
    });
    // rank[i]: position in `order` of cols[i].
    let mut rank = vec![0usize; cols.len()];
    for (k, &c) in order.iter().enumerate() {
        rank[cols.binary_search(&c).unwrap()] = k;
    }
    // Columns as the matching's "equations", local rows as its "variables".
    let mut by_col = Incidence::new(rows.len());
    by_col.rows = vec![Vec::new(); order.len()];
    for (r, &e) in rows.iter().enumerate() {
        for &v in &inc.rows[e as usize] {
            if let Ok(i) = cols.binary_search(&v) {
                by_col.rows[rank[i]].push(r as u32);
            }
        }
    }
    let mut m = Matching::new(order.len(), rows.len());
    let mut visited = Visited::new();
    let mut chosen = Vec::new();
    for k in 0..order.len() as u32 {
        if chosen.len() == rows.len() {
            break;
        }
        if extend_matching(&by_col, &mut m, k, None, &mut visited) {
            chosen.push(order[k as usize]);
        }
    }
    chosen
}
