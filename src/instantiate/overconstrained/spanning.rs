//! The breaking of the virtual connection graph into spanning trees (spec 9.4.2): the roots
//! of each connected subgraph, then a forest grown breadth-first from them. Reaching a node
//! takes in at once every node its branches join to it (required edges are always in the
//! forest); a `connect` edge whose far node is already reached is left out ("broken").
//! Edges are taken in the order the equations are written, so the result is deterministic.
//!
//! Reads [`Edges`]; gives the [`Graph`] and records errors (E0426).

use std::collections::{BTreeMap, BTreeSet, VecDeque};

use petgraph::unionfind::UnionFind;

use super::super::Instantiator;
use super::super::tree::{InstanceId, InstanceKind};
use super::{Edges, Graph};

/// A neighbour of a node: the other node and, for a `connect`, the edge's position.
type Link = (InstanceId, Option<usize>);

/// The forest being grown: each reached node's distance from its root and, per `connect`
/// edge, whether it is in the forest once decided.
struct Forest<'g> {
    adjacent: &'g BTreeMap<InstanceId, Vec<Link>>,
    distance: BTreeMap<InstanceId, usize>,
    in_tree: Vec<Option<bool>>,
    queue: VecDeque<InstanceId>,
}

impl<'a> Instantiator<'a> {
    /// Roots, spanning forest, broken edges and distances of every subgraph.
    pub(super) fn solve(&mut self, edges: Edges) -> Graph {
        let mut graph = Graph::default();
        for (a, b, _) in &edges.branches {
            graph.branches.entry(*a).or_default().push(*b);
            graph.branches.entry(*b).or_default().push(*a);
        }
        let clusters = self.branch_clusters(&edges);
        let adjacent = adjacency(&edges);
        let mut forest = Forest {
            adjacent: &adjacent,
            distance: BTreeMap::new(),
            in_tree: vec![None; edges.edges.len()],
            queue: VecDeque::new(),
        };
        let mut done = BTreeSet::new();
        for &start in &edges.nodes {
            if done.contains(&start) {
                continue;
            }
            let members = component(start, &adjacent);
            done.extend(members.iter().copied());
            let roots = self.pick_roots(&members, &edges, &clusters);
            graph.roots.extend(roots.iter().copied());
            if roots.is_empty() {
                graph.rootless += self.rootless_size(start);
            }
            let starts = if roots.is_empty() { vec![start] } else { roots };
            forest.grow(&starts);
        }
        for ((a, b, span), in_tree) in edges.edges.iter().zip(&forest.in_tree) {
            if *in_tree == Some(false) {
                graph.broken.insert((*a, *b, span.file, span.start));
            }
        }
        graph.distance = forest.distance;
        graph
    }

    /// The nodes joined by branches, numbered by position in `edges.nodes`; a branch that
    /// closes a loop of branches is an error (no spanning tree holds every branch).
    fn branch_clusters(&mut self, edges: &Edges) -> Clusters {
        let index: BTreeMap<InstanceId, usize> = edges
            .nodes
            .iter()
            .enumerate()
            .map(|(k, &n)| (n, k))
            .collect();
        let mut sets = UnionFind::new(edges.nodes.len());
        for (a, b, span) in &edges.branches {
            if !sets.union(index[a], index[b]) {
                let what = format!(
                    "`Connections.branch({}, {})` closes a loop of branches (each branch must be \
                     in the spanning tree)",
                    self.instance(*a).path,
                    self.instance(*b).path
                );
                self.overconstrained_error(what, *span);
            }
        }
        Clusters { index, sets }
    }

    /// The roots of one subgraph: its definite roots, else its potential root of lowest
    /// priority (the first written on a tie); none when there are neither (an error unless
    /// a top-level connector is in the subgraph).
    fn pick_roots(
        &mut self,
        members: &BTreeSet<InstanceId>,
        edges: &Edges,
        clusters: &Clusters,
    ) -> Vec<InstanceId> {
        let mut roots: Vec<InstanceId> = Vec::new();
        for (n, span) in edges.definite.iter().filter(|(n, _)| members.contains(n)) {
            if roots.contains(n) {
                continue;
            }
            if let Some(other) = roots.iter().find(|r| clusters.joined(**r, *n)) {
                let what = format!(
                    "`{}` and `{}` are both definite roots, joined by `Connections.branch` alone",
                    self.instance(*other).path,
                    self.instance(*n).path
                );
                self.overconstrained_error(what, *span);
                continue;
            }
            roots.push(*n);
        }
        if !roots.is_empty() {
            return roots;
        }
        let potential = edges
            .potential
            .iter()
            .filter(|(n, _, _)| members.contains(n))
            .min_by_key(|(_, p, _)| *p);
        if let Some((n, _, _)) = potential {
            return vec![*n];
        }
        if !members.iter().any(|&m| self.in_top_level_connector(m)) {
            let first = *members.iter().next().expect("a subgraph has a node");
            let what = format!(
                "the connected set of `{}` has no root (`Connections.root` or `potentialRoot`)",
                self.instance(first).path
            );
            self.overconstrained_error(what, self.instance(first).span);
        }
        Vec::new()
    }

    /// The scalars of the overdetermined record or type at `node` less its residue's: its
    /// scalars when the residue has size 0, else 0 (a larger residue is not counted yet).
    fn rootless_size(&self, node: InstanceId) -> usize {
        let Some(parent) = self.instance(node).parent else {
            return 0;
        };
        let name = &self.instance(node).name;
        let declared = name.split('[').next().unwrap_or(name);
        let class = self
            .overdetermined_children(parent)
            .into_iter()
            .find(|(n, _)| n == declared);
        match class {
            Some((_, c)) if self.empty_residue(c) => self.leaves(node, "").len(),
            _ => 0,
        }
    }

    /// Whether `id` is inside a connector of the top-level model (which a model using this
    /// one as a component can connect to a root).
    fn in_top_level_connector(&self, id: InstanceId) -> bool {
        let mut at = id;
        while let Some(parent) = self.instance(at).parent {
            if self.instance(parent).parent.is_none() {
                return matches!(
                    self.instance(at).kind,
                    InstanceKind::Composite {
                        connector: true,
                        ..
                    }
                );
            }
            at = parent;
        }
        false
    }
}

/// The nodes joined by branches.
struct Clusters {
    index: BTreeMap<InstanceId, usize>,
    sets: UnionFind<usize>,
}

impl Clusters {
    fn joined(&self, a: InstanceId, b: InstanceId) -> bool {
        self.sets.equiv(self.index[&a], self.index[&b])
    }
}

impl Forest<'_> {
    /// Grows the forest from these roots (all at distance 0).
    fn grow(&mut self, roots: &[InstanceId]) {
        for &root in roots {
            self.reach(root, 0);
        }
        while let Some(n) = self.queue.pop_front() {
            let d = self.distance[&n];
            for &(m, edge) in self.adjacent.get(&n).into_iter().flatten() {
                let Some(k) = edge.filter(|&k| self.in_tree[k].is_none()) else {
                    continue;
                };
                let reached = self.distance.contains_key(&m);
                self.in_tree[k] = Some(!reached);
                if !reached {
                    self.reach(m, d + 1);
                }
            }
        }
    }

    /// Reaches `n` at distance `d`, and with it every node its branches join to it.
    fn reach(&mut self, n: InstanceId, d: usize) {
        if self.distance.contains_key(&n) {
            return;
        }
        self.distance.insert(n, d);
        self.queue.push_back(n);
        for &(m, edge) in self.adjacent.get(&n).into_iter().flatten() {
            if edge.is_none() {
                self.reach(m, d + 1);
            }
        }
    }
}

/// Each node's neighbours, in the order the edges are written.
fn adjacency(edges: &Edges) -> BTreeMap<InstanceId, Vec<Link>> {
    let mut adjacent: BTreeMap<InstanceId, Vec<Link>> = BTreeMap::new();
    for (k, (a, b, _)) in edges.edges.iter().enumerate() {
        adjacent.entry(*a).or_default().push((*b, Some(k)));
        adjacent.entry(*b).or_default().push((*a, Some(k)));
    }
    for (a, b, _) in &edges.branches {
        adjacent.entry(*a).or_default().push((*b, None));
        adjacent.entry(*b).or_default().push((*a, None));
    }
    adjacent
}

/// The nodes reachable from `start`.
fn component(
    start: InstanceId,
    adjacent: &BTreeMap<InstanceId, Vec<Link>>,
) -> BTreeSet<InstanceId> {
    let mut seen = BTreeSet::from([start]);
    let mut stack = vec![start];
    while let Some(n) = stack.pop() {
        for &(m, _) in adjacent.get(&n).into_iter().flatten() {
            if seen.insert(m) {
                stack.push(m);
            }
        }
    }
    seen
}
