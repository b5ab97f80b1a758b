//! Overconstrained connection sets (spec 9.4): the virtual connection graph has a node per
//! overdetermined component (one whose type or record class declares `equalityConstraint`),
//! an optional edge per `connect` of connectors holding such components, a required edge
//! per `Connections.branch(a, b)`, and roots from `Connections.root(a)` (definite) and
//! `Connections.potentialRoot(a, priority)`. These are read from the equations written in
//! the instance tree, for-equations unrolled and if-equations with parameter conditions
//! decided ([`edges`]).
//!
//! In each connected subgraph the roots are its definite ones, else the potential root of
//! lowest priority (the first written on a tie). From the roots a spanning forest is grown
//! breadth-first in the order the equations are written, every branch in it
//! ([`spanning`]); a `connect` left out of the forest gives `0 = equalityConstraint(a, b)`
//! in place of the equalities of its overdetermined components (connect.rs asks
//! [`Graph::is_broken`]). `Connections.isRoot(a)` is whether `a` is a root,
//! `Connections.rooted(a)` whether `a` is nearer its root than the other node of its
//! branch; both are constants of the flat model. `branch`, `root` and `potentialRoot` add
//! no equation. Errors (E0426): two definite roots joined by branches alone, a loop of
//! branches, and a subgraph with no root that no top-level connector reaches (a model
//! with connectors is a component: its root may be outside).
//!
//! Reads the instance tree and the AST of its equations; records the graph and errors.

mod constraint;
mod edges;
mod queries;
mod spanning;

use std::collections::{BTreeMap, BTreeSet};

use crate::syntax::ast::Span;

use super::Instantiator;
use super::error::InstErrorKind;
use super::tree::InstanceId;

pub(crate) use edges::operator;

/// The virtual connection graph, solved: the roots, each node's distance from its root
/// along the spanning forest, and the `connect` edges left out of the forest.
#[derive(Clone, Debug, Default)]
pub(crate) struct Graph {
    roots: BTreeSet<InstanceId>,
    distance: BTreeMap<InstanceId, usize>,
    /// The other node of each node's branches.
    branches: BTreeMap<InstanceId, Vec<InstanceId>>,
    /// `connect` edges not in the spanning forest: both nodes (in written order) and the
    /// start of the `connect`'s span.
    broken: BTreeSet<(InstanceId, InstanceId, u32, u32)>,
    /// Equations the balance counts for the spanning trees without a root (spec 4.8: the
    /// size of the record less that of its `equalityConstraint`'s residue, each), which a
    /// model using this one as a component will root.
    rootless: usize,
}

impl Graph {
    /// Whether the `connect` at `span` joining overdetermined components `a` and `b` is
    /// left out of the spanning forest (its equalities replaced by `equalityConstraint`).
    pub(crate) fn is_broken(&self, a: InstanceId, b: InstanceId, span: Span) -> bool {
        self.broken.contains(&(a, b, span.file, span.start))
    }

    /// Whether any `connect` is left out of the forest.
    pub(crate) fn has_broken(&self) -> bool {
        !self.broken.is_empty()
    }
}

/// What the equations say, before the graph is solved.
#[derive(Default)]
struct Edges {
    nodes: Vec<InstanceId>,
    /// `connect` edges in the order written: both nodes and the `connect`'s span.
    edges: Vec<(InstanceId, InstanceId, Span)>,
    branches: Vec<(InstanceId, InstanceId, Span)>,
    definite: Vec<(InstanceId, Span)>,
    potential: Vec<(InstanceId, i64, Span)>,
}

impl Edges {
    fn node(&mut self, id: InstanceId) {
        if !self.nodes.contains(&id) {
            self.nodes.push(id);
        }
    }
}

impl<'a> Instantiator<'a> {
    /// The solved graph, built on first use (after the instance tree is complete).
    pub(crate) fn connection_graph(&mut self) -> &Graph {
        if self.wiring.graph.is_none() {
            let errors = self.errors.len();
            let mut edges = Edges::default();
            for (scope, e) in self.written_equations() {
                self.graph_equation(e, scope, &super::expr::Locals::default(), &mut edges, false);
            }
            // Names that do not resolve are reported where the equations are translated.
            let found: Vec<_> = self.errors.drain(errors..).collect();
            let graph = self.solve(edges);
            self.errors.extend(
                found
                    .into_iter()
                    .filter(|e| matches!(e.kind, InstErrorKind::Unsupported { .. })),
            );
            self.wiring.graph = Some(graph);
        }
        self.wiring.graph.as_ref().expect("built above")
    }

    /// Whether the `connect` at `span` joins these two overdetermined components outside
    /// the spanning forest (never when no graph was needed: no `Connections.*` in the model).
    pub(crate) fn broken_connect(&self, a: InstanceId, b: InstanceId, span: Span) -> bool {
        self.wiring
            .graph
            .as_ref()
            .is_some_and(|g| g.is_broken(a, b, span))
    }

    /// The equations the balance counts for rootless spanning trees (0 with no graph).
    pub(crate) fn rootless_tree_equations(&self) -> usize {
        self.wiring.graph.as_ref().map_or(0, |g| g.rootless)
    }

    fn overconstrained_error(&mut self, what: String, span: Span) {
        self.error(InstErrorKind::Overconstrained { what }, span);
    }
}
