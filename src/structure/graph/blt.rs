//! Block lower triangular (BLT) sorting: reads an incidence and a matching and returns the
//! strongly connected components of the equation dependency graph as [`Block`]s in
//! evaluation order (every block after the blocks it needs).

use super::incidence::Incidence;
use super::matching::Matching;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// One block: `eqs[i]` is solved for `vars[i]`. Equations ascending by id. A block with more
/// than one equation is an algebraic loop.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Block {
    pub eqs: Vec<u32>,
    pub vars: Vec<u32>,
}

/// BLT decomposition. Equation `e` depends on `e'` when `e` contains the variable matched
/// to `e'`. Only matched equations take part: an unmatched equation appears in no block,
/// and an unmatched variable creates no dependency (it is treated as known). So for the
/// usual use the matching should be perfect.
///
/// Order rule: a topological order of the blocks in which, whenever several blocks have all
/// their dependencies placed, the one whose lowest equation id is smallest comes next.
/// So independent blocks keep the order of their lowest equations, and the result depends
/// only on the incidence structure and the matching (not on row order within a row).
pub fn blt(inc: &Incidence, m: &Matching) -> Vec<Block> {
    let deps = |e: u32| {
        inc.rows[e as usize]
            .iter()
            .filter_map(|&v| m.var_to_eq[v as usize])
            .filter(move |&d| d != e)
    };
    let nodes: Vec<u32> = (0..inc.n_eqs() as u32)
        .filter(|&e| m.eq_to_var[e as usize].is_some())
        .collect();
    let (comp, n_comp) = tarjan(inc.n_eqs(), &nodes, &deps);
    let mut members: Vec<Vec<u32>> = vec![Vec::new(); n_comp];
    for &e in &nodes {
        members[comp[e as usize] as usize].push(e);
    }
    let order = topological_order(&nodes, &comp, &members, &deps);
    order
        .into_iter()
        .map(|c| {
            let eqs = std::mem::take(&mut members[c as usize]);
            let vars = eqs
                .iter()
                .map(|&e| m.eq_to_var[e as usize].unwrap())
                .collect();
            Block { eqs, vars }
        })
        .collect()
}

const NONE: u32 = u32::MAX;

/// Iterative Tarjan over `nodes` (roots tried in the given order). Returns each node's
/// component id (NONE for non-nodes) and the number of components.
fn tarjan<I: Iterator<Item = u32>>(
    n: usize,
    nodes: &[u32],
    deps: &dyn Fn(u32) -> I,
) -> (Vec<u32>, usize) {
    let mut t = Tarjan {
        index: vec![NONE; n],
        low: vec![0; n],
        comp: vec![NONE; n],
        on_stack: vec![false; n],
        next_index: 0,
        n_comp: 0,
        scc_stack: Vec::new(),
    };
    // DFS frames: a node and its not yet explored successors.
    let mut frames: Vec<(u32, I)> = Vec::new();
    for &root in nodes {
        if t.index[root as usize] != NONE {
            continue;
        }
        t.enter(root);
        frames.push((root, deps(root)));
        while let Some((v, succ)) = frames.last_mut() {
            let v = *v;
            if let Some(w) = succ.next() {
                if t.index[w as usize] == NONE {
                    t.enter(w);
                    frames.push((w, deps(w)));
                } else if t.on_stack[w as usize] {
                    t.low[v as usize] = t.low[v as usize].min(t.index[w as usize]);
                }
                continue;
            }
            frames.pop();
            if let Some((parent, _)) = frames.last() {
                let p = *parent as usize;
                t.low[p] = t.low[p].min(t.low[v as usize]);
            }
            t.leave(v);
        }
    }
    (t.comp, t.n_comp as usize)
}

struct Tarjan {
    index: Vec<u32>,
    low: Vec<u32>,
    comp: Vec<u32>,
    on_stack: Vec<bool>,
    next_index: u32,
    n_comp: u32,
    scc_stack: Vec<u32>,
}

impl Tarjan {
    fn enter(&mut self, v: u32) {
        self.index[v as usize] = self.next_index;
        self.low[v as usize] = self.next_index;
        self.next_index += 1;
        self.scc_stack.push(v);
        self.on_stack[v as usize] = true;
    }

    /// After all of `v`'s successors: if `v` is a component root, pops its component.
    fn leave(&mut self, v: u32) {
        if self.low[v as usize] != self.index[v as usize] {
            return;
        }
        loop {
            let w = self.scc_stack.pop().unwrap();
            self.on_stack[w as usize] = false;
            self.comp[w as usize] = self.n_comp;
            if w == v {
                break;
            }
        }
        self.n_comp += 1;
    }
}

/// Kahn's algorithm on the condensation, with a min-heap keyed by each block's lowest
/// equation (its first member, members being ascending). Returns component ids in order.
fn topological_order<I: Iterator<Item = u32>>(
    nodes: &[u32],
    comp: &[u32],
    members: &[Vec<u32>],
    deps: &dyn Fn(u32) -> I,
) -> Vec<u32> {
    let n_comp = members.len();
    let mut needs = vec![0u32; n_comp];
    let mut dependents: Vec<Vec<u32>> = vec![Vec::new(); n_comp];
    for &e in nodes {
        let ce = comp[e as usize];
        for d in deps(e) {
            let cd = comp[d as usize];
            if cd != ce {
                needs[ce as usize] += 1;
                dependents[cd as usize].push(ce);
            }
        }
    }
    let mut ready: BinaryHeap<Reverse<(u32, u32)>> = (0..n_comp as u32)
        .filter(|&c| needs[c as usize] == 0)
        .map(|c| Reverse((members[c as usize][0], c)))
        .collect();
    let mut order = Vec::with_capacity(n_comp);
    while let Some(Reverse((_, c))) = ready.pop() {
        order.push(c);
        for &dep in &dependents[c as usize] {
            needs[dep as usize] -= 1;
            if needs[dep as usize] == 0 {
                ready.push(Reverse((members[dep as usize][0], dep)));
            }
        }
    }
    order
}

#[cfg(test)]
#[path = "blt_tests.rs"]
mod tests;
