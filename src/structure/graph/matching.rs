//! Bipartite matching of equations to variables: reads an [`Incidence`] and returns a
//! maximum [`Matching`] (Hopcroft–Karp after a greedy start in row preference order), or
//! extends a matching by one augmenting path from a given equation, as Pantelides needs.
//! All searches use explicit stacks and queues: paths can be as long as the system.

use super::incidence::Incidence;
use std::collections::VecDeque;

/// A matching between equations and variables; the two vectors mirror each other.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Matching {
    pub eq_to_var: Vec<Option<u32>>,
    pub var_to_eq: Vec<Option<u32>>,
}

impl Matching {
    /// The empty matching for `n_eqs` equations and `n_vars` variables.
    pub fn new(n_eqs: usize, n_vars: usize) -> Self {
        Matching {
            eq_to_var: vec![None; n_eqs],
            var_to_eq: vec![None; n_vars],
        }
    }

    /// Number of matched pairs.
    pub fn size(&self) -> usize {
        self.eq_to_var.iter().filter(|m| m.is_some()).count()
    }

    /// True when every equation and every variable is matched.
    pub fn is_perfect(&self) -> bool {
        self.eq_to_var.iter().all(Option::is_some) && self.var_to_eq.iter().all(Option::is_some)
    }

    /// Unmatched equations, ascending.
    pub fn unmatched_eqs(&self) -> Vec<u32> {
        unmatched(&self.eq_to_var)
    }

    /// Unmatched variables, ascending.
    pub fn unmatched_vars(&self) -> Vec<u32> {
        unmatched(&self.var_to_eq)
    }

    /// Matches `eq` with `var`, overwriting both sides (the caller unmatches old partners).
    pub fn set(&mut self, eq: u32, var: u32) {
        self.eq_to_var[eq as usize] = Some(var);
        self.var_to_eq[var as usize] = Some(eq);
    }

    /// Grows the vectors to at least `n_eqs` / `n_vars` (new entries unmatched).
    pub fn grow(&mut self, n_eqs: usize, n_vars: usize) {
        if self.eq_to_var.len() < n_eqs {
            self.eq_to_var.resize(n_eqs, None);
        }
        if self.var_to_eq.len() < n_vars {
            self.var_to_eq.resize(n_vars, None);
        }
    }
}

fn unmatched(side: &[Option<u32>]) -> Vec<u32> {
    (0..side.len() as u32)
        .filter(|&i| side[i as usize].is_none())
        .collect()
}

/// Maximum cardinality matching. A greedy pass gives each equation, in ascending order, the
/// first free variable of its row, so explicit-solve preferences win whenever nothing forces
/// otherwise; Hopcroft–Karp phases then augment, scanning rows in preference order and free
/// equations in ascending order. Deterministic; O(E sqrt(V)).
pub fn maximum_matching(inc: &Incidence) -> Matching {
    let mut m = Matching::new(inc.n_eqs(), inc.n_vars);
    for (e, row) in inc.rows.iter().enumerate() {
        if let Some(&v) = row.iter().find(|&&v| m.var_to_eq[v as usize].is_none()) {
            m.set(e as u32, v);
        }
    }
    // Short searches with look-ahead catch most of what greedy missed, at a fraction of
    // the cost of a Hopcroft-Karp phase; the budget keeps their worst case linear.
    let mut visited = Visited::new();
    for e in 0..inc.n_eqs() as u32 {
        if m.eq_to_var[e as usize].is_none() {
            search(inc, &mut m, e, &|_| true, &mut visited, LOOKAHEAD_BUDGET);
        }
    }
    let csr = Csr::new(inc);
    let mut hk = HopcroftKarp::new(inc.n_eqs());
    while hk.bfs(&csr, &m) {
        let mut augmented = false;
        for e in 0..inc.n_eqs() {
            if m.eq_to_var[e].is_none() {
                augmented |= hk.dfs(&csr, &mut m, e as u32);
            }
        }
        if !augmented {
            break;
        }
    }
    m
}

/// The rows flattened into one array: the phases scan every row many times, and one
/// contiguous array is far kinder to the cache than one allocation per row.
struct Csr {
    start: Vec<usize>,
    adj: Vec<u32>,
}

impl Csr {
    fn new(inc: &Incidence) -> Self {
        let mut start = Vec::with_capacity(inc.n_eqs() + 1);
        let mut adj = Vec::new();
        start.push(0);
        for row in &inc.rows {
            adj.extend_from_slice(row);
            start.push(adj.len());
        }
        Csr { start, adj }
    }

    fn row(&self, e: u32) -> &[u32] {
        &self.adj[self.start[e as usize]..self.start[e as usize + 1]]
    }
}

const INF: u32 = u32::MAX;

/// Equations one look-ahead search may visit before leaving the equation to Hopcroft-Karp.
const LOOKAHEAD_BUDGET: usize = 32;

/// Scratch state of the Hopcroft–Karp phases: BFS layers and per-equation edge cursors.
struct HopcroftKarp {
    dist: Vec<u32>,
    cursor: Vec<u32>,
    /// Layer (distance of the equation) at which the shortest augmenting paths end.
    limit: u32,
    queue: VecDeque<u32>,
    stack: Vec<u32>,
}

impl HopcroftKarp {
    fn new(n_eqs: usize) -> Self {
        HopcroftKarp {
            dist: vec![INF; n_eqs],
            cursor: vec![0; n_eqs],
            limit: INF,
            queue: VecDeque::new(),
            stack: Vec::new(),
        }
    }

    /// Layers equations by alternating distance from the free ones; true if some free
    /// variable is reachable (then `limit` is the shortest path's last layer).
    fn bfs(&mut self, csr: &Csr, m: &Matching) -> bool {
        self.limit = INF;
        self.queue.clear();
        for (e, mate) in m.eq_to_var.iter().enumerate() {
            self.dist[e] = if mate.is_none() { 0 } else { INF };
            self.cursor[e] = 0;
            if mate.is_none() {
                self.queue.push_back(e as u32);
            }
        }
        while let Some(e) = self.queue.pop_front() {
            let d = self.dist[e as usize];
            if d >= self.limit {
                continue;
            }
            for &v in csr.row(e) {
                match m.var_to_eq[v as usize] {
                    None => self.limit = self.limit.min(d),
                    Some(w) if self.dist[w as usize] == INF => {
                        self.dist[w as usize] = d + 1;
                        self.queue.push_back(w);
                    }
                    Some(_) => {}
                }
            }
        }
        self.limit != INF
    }

    /// Iterative layered DFS from free equation `root`; augments and returns true if a
    /// shortest augmenting path is found. Dead equations get `dist = INF` for the phase.
    fn dfs(&mut self, csr: &Csr, m: &mut Matching, root: u32) -> bool {
        self.stack.clear();
        self.stack.push(root);
        while let Some(&e) = self.stack.last() {
            let (eu, d) = (e as usize, self.dist[e as usize]);
            let row = csr.row(e);
            if d > self.limit || self.cursor[eu] as usize >= row.len() {
                self.dist[eu] = INF;
                self.stack.pop();
                continue;
            }
            let v = row[self.cursor[eu] as usize];
            self.cursor[eu] += 1;
            match m.var_to_eq[v as usize] {
                None if d == self.limit => {
                    self.augment_along_stack(csr, m, v);
                    return true;
                }
                Some(w) if d != INF && self.dist[w as usize] == d + 1 => self.stack.push(w),
                _ => {}
            }
        }
        false
    }

    /// The top equation takes free `v`; each lower one takes the variable it used to reach
    /// the equation above it (the entry just before its cursor).
    fn augment_along_stack(&mut self, csr: &Csr, m: &mut Matching, v: u32) {
        let mut var = v;
        while let Some(e) = self.stack.pop() {
            let next = m.eq_to_var[e as usize];
            m.set(e, var);
            self.dist[e as usize] = INF; // used: keep paths of one phase disjoint
            if let Some(below) = self.stack.last() {
                let b = *below as usize;
                var = csr.row(*below)[self.cursor[b] as usize - 1];
                debug_assert_eq!(next, Some(var));
            }
        }
    }
}

/// Visited marks of one [`extend_matching`] search, kept between calls so repeated searches
/// cost only what they touch. After a failed search, `eqs` and `vars` list what was visited
/// (in visiting order): exactly the sets Pantelides differentiates.
#[derive(Clone, Debug, Default)]
pub struct Visited {
    eq_seen: Vec<bool>,
    var_seen: Vec<bool>,
    pub eqs: Vec<u32>,
    pub vars: Vec<u32>,
}

impl Visited {
    pub fn new() -> Self {
        Self::default()
    }

    /// Forgets the previous search, resetting only the marks it set.
    fn reset(&mut self, n_eqs: usize, n_vars: usize) {
        for &e in &self.eqs {
            self.eq_seen[e as usize] = false;
        }
        for &v in &self.vars {
            self.var_seen[v as usize] = false;
        }
        self.eqs.clear();
        self.vars.clear();
        self.eq_seen.resize(n_eqs.max(self.eq_seen.len()), false);
        self.var_seen.resize(n_vars.max(self.var_seen.len()), false);
    }

    fn mark_eq(&mut self, e: u32) {
        self.eq_seen[e as usize] = true;
        self.eqs.push(e);
    }

    fn mark_var(&mut self, v: u32) {
        self.var_seen[v as usize] = true;
        self.vars.push(v);
    }
}

/// Tries to match `eq` (which must be unmatched) by one augmenting path, using only variables
/// for which `allowed` returns true (all variables if `None`). Each equation first looks for
/// a free allowed variable in preference order, then recurses (iteratively) through its
/// allowed, unvisited matched variables. Returns true and updates `m` on success; on failure
/// `m` is unchanged and `visited` holds the visited equations (including `eq`) and variables.
pub fn extend_matching(
    inc: &Incidence,
    m: &mut Matching,
    eq: u32,
    allowed: Option<&dyn Fn(u32) -> bool>,
    visited: &mut Visited,
) -> bool {
    debug_assert!(
        m.eq_to_var[eq as usize].is_none(),
        "equation {eq} already matched"
    );
    let ok = |v: u32| allowed.is_none_or(|f| f(v));
    search(inc, m, eq, &ok, visited, usize::MAX)
}

/// The search of [`extend_matching`], giving up (false) once more than `budget` equations
/// are visited.
fn search(
    inc: &Incidence,
    m: &mut Matching,
    eq: u32,
    ok: &dyn Fn(u32) -> bool,
    visited: &mut Visited,
    budget: usize,
) -> bool {
    visited.reset(inc.n_eqs(), inc.n_vars);
    visited.mark_eq(eq);
    // (equation, cursor into its row); the variable used to go up is row[cursor - 1].
    let mut stack: Vec<(u32, usize)> = vec![(eq, 0)];
    while let Some(&(e, cursor)) = stack.last() {
        let row = &inc.rows[e as usize];
        if cursor == 0 {
            let free = row
                .iter()
                .find(|&&v| ok(v) && m.var_to_eq[v as usize].is_none());
            if let Some(&v) = free {
                augment_path(inc, m, &stack, v);
                return true;
            }
        }
        let next = row[cursor..]
            .iter()
            .position(|&v| ok(v) && !visited.var_seen[v as usize]);
        let Some(offset) = next else {
            stack.pop();
            continue;
        };
        let v = row[cursor + offset];
        stack.last_mut().unwrap().1 = cursor + offset + 1;
        visited.mark_var(v);
        if let Some(w) = m.var_to_eq[v as usize].filter(|&w| !visited.eq_seen[w as usize]) {
            if visited.eqs.len() >= budget {
                return false;
            }
            visited.mark_eq(w);
            stack.push((w, 0));
        }
    }
    false
}

/// Flips the alternating path held in `stack` so that its top equation takes `free`.
fn augment_path(inc: &Incidence, m: &mut Matching, stack: &[(u32, usize)], free: u32) {
    let mut var = free;
    for i in (0..stack.len()).rev() {
        let (e, _) = stack[i];
        m.set(e, var);
        if i > 0 {
            let (below, cursor) = stack[i - 1];
            var = inc.rows[below as usize][cursor - 1];
        }
    }
}

#[cfg(test)]
#[path = "matching_tests.rs"]
mod tests;
