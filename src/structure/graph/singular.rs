//! Structural singularity diagnosis: reads an incidence and a maximum matching of it and
//! returns the over- and under-determined parts of the Dulmage–Mendelsohn decomposition,
//! which name the equations and variables an error message should point at.

use super::incidence::Incidence;
use super::matching::Matching;

/// The non-square parts of a system. All lists ascending; all empty iff the matching is
/// perfect.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Singularity {
    /// Equations reachable by alternating paths from unmatched equations (those included):
    /// more equations than variables to determine.
    pub over_determined_eqs: Vec<u32>,
    /// The variables those equations contain (all matched, one fewer than the equations
    /// per unmatched equation).
    pub over_vars: Vec<u32>,
    /// Variables reachable by alternating paths from unmatched variables (those included):
    /// more variables than equations to determine them.
    pub under_determined_vars: Vec<u32>,
    /// The equations containing those variables (all matched to them).
    pub under_eqs: Vec<u32>,
}

impl Singularity {
    /// True if there is nothing over- or under-determined.
    pub fn is_regular(&self) -> bool {
        self.over_determined_eqs.is_empty() && self.under_determined_vars.is_empty()
    }
}

/// Dulmage–Mendelsohn over/under-determined parts. `m` must be a maximum matching (e.g. from
/// [`super::maximum_matching`]); with a smaller one the parts are still reachable sets but
/// not the canonical decomposition. If the system has both unmatched equations and
/// unmatched variables (only possible with a non-maximum matching) the parts may overlap.
pub fn singular_parts(inc: &Incidence, m: &Matching) -> Singularity {
    let (over_determined_eqs, over_vars) =
        alternating_reach(&inc.rows, &m.eq_to_var, &m.var_to_eq, inc.n_vars);
    let cols = inc.transpose();
    let (under_determined_vars, under_eqs) =
        alternating_reach(&cols, &m.var_to_eq, &m.eq_to_var, inc.n_eqs());
    Singularity {
        over_determined_eqs,
        over_vars,
        under_determined_vars,
        under_eqs,
    }
}

/// From every unmatched node on side A, walks A -> (any neighbour on side B) -> (B's mate on
/// side A). Returns the reached A nodes and B nodes, ascending. Iterative (a plain stack).
fn alternating_reach(
    adj: &[Vec<u32>],
    a_mate: &[Option<u32>],
    b_mate: &[Option<u32>],
    n_b: usize,
) -> (Vec<u32>, Vec<u32>) {
    let mut a_seen = vec![false; adj.len()];
    let mut b_seen = vec![false; n_b];
    let mut stack: Vec<u32> = (0..adj.len() as u32)
        .filter(|&a| a_mate[a as usize].is_none())
        .collect();
    for &a in &stack {
        a_seen[a as usize] = true;
    }
    while let Some(a) = stack.pop() {
        for &b in &adj[a as usize] {
            if std::mem::replace(&mut b_seen[b as usize], true) {
                continue;
            }
            if let Some(next) = b_mate[b as usize]
                && !std::mem::replace(&mut a_seen[next as usize], true)
            {
                stack.push(next);
            }
        }
    }
    (ids_of(&a_seen), ids_of(&b_seen))
}

fn ids_of(seen: &[bool]) -> Vec<u32> {
    (0..seen.len() as u32)
        .filter(|&i| seen[i as usize])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::matching::maximum_matching;
    use super::super::testutil::Named;
    use super::*;

    #[test]
    fn regular_system_has_no_parts() {
        let n = Named::parse(
            "
                  x y
              e0  * *
              e1  . *
            ",
        );
        let s = singular_parts(&n.inc, &maximum_matching(&n.inc));
        assert!(s.is_regular());
        assert_eq!(s, Singularity::default());
    }

    #[test]
    fn over_and_under_determined_parts() {
        // e0, e1, e2 fight over x and y (over-determined); e3, e4 share z, u, w with
        // one variable too many (under-determined). e5 - v is the fine part.
        let n = Named::parse(
            "
                  x y z u w v
              e0  * . . . . .
              e1  * * . . . .
              e2  . * . . . .
              e3  . . * * . .
              e4  . . . * * .
              e5  . . . . . *
            ",
        );
        let m = maximum_matching(&n.inc);
        let s = singular_parts(&n.inc, &m);
        assert_eq!(n.show_eqs(&s.over_determined_eqs), "e0 e1 e2");
        assert_eq!(n.show_vars(&s.over_vars), "x y");
        assert_eq!(n.show_vars(&s.under_determined_vars), "z u w");
        assert_eq!(n.show_eqs(&s.under_eqs), "e3 e4");
    }
}
