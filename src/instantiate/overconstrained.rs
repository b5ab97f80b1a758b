//! Overconstrained connection sets (spec 9.4) for tree-shaped graphs: the virtual connection
//! graph has a node per overdetermined component (one whose type or record class declares
//! `equalityConstraint`), an optional edge per `connect` of connectors holding such
//! components, a required edge per `Connections.branch(a, b)`, and roots from
//! `Connections.root(a)` (definite) and `Connections.potentialRoot(a, priority)`. In each
//! connected subgraph the root is the definite one, else the potential root of lowest
//! priority (the first written on a tie). `Connections.isRoot(a)` is whether `a` is the
//! root of its subgraph, `Connections.rooted(a)` whether `a` is nearer the root than the
//! other node of its branch; both are constants of the flat model. `branch`, `root` and
//! `potentialRoot` add no equation; the connected overdetermined components are equated
//! like other potentials, which is what spec 9.4 gives when every edge is in the spanning
//! tree. A loop (an edge more than a tree has) would need `equalityConstraint` in place of
//! the equalities: it is reported as not supported, as are these calls and such connects
//! inside for-, if- and when-equations. Several definite roots, or none and no potential
//! root, in one subgraph are errors (E0426).
//!
//! Reads the instance tree and the AST of its equations; records the graph and errors.

use std::collections::{BTreeMap, BTreeSet, VecDeque};

use crate::eval::Value;
use crate::syntax::ast::{self, ComponentRef, Equation, EquationKind, FunctionArg, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::lookup::{TypeRef, elements};
use super::modifier::Scope;
use super::tree::{InstanceId, InstanceKind};

/// The virtual connection graph, solved: each node's subgraph root and distance from it.
#[derive(Clone, Debug, Default)]
pub(crate) struct Graph {
    roots: BTreeSet<InstanceId>,
    distance: BTreeMap<InstanceId, usize>,
    /// The other node of each node's branches.
    branches: BTreeMap<InstanceId, Vec<InstanceId>>,
}

/// What the equations say, before the graph is solved.
#[derive(Default)]
struct Edges {
    nodes: Vec<InstanceId>,
    edges: Vec<(InstanceId, InstanceId, Span)>,
    branches: Vec<(InstanceId, InstanceId)>,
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

/// The `Connections.*` operator a call names, if it is one.
pub(crate) fn operator(r: &ComponentRef) -> Option<&str> {
    match r.parts.as_slice() {
        [package, op] if package.ident.name == "Connections" && !r.global => {
            Some(op.ident.name.as_str())
        }
        _ => None,
    }
}

impl<'a> Instantiator<'a> {
    /// The solved graph, built on first use (after the instance tree is complete).
    pub(crate) fn connection_graph(&mut self) -> &Graph {
        if self.wiring.graph.is_none() {
            let errors = self.errors.len();
            let mut edges = Edges::default();
            for (scope, e) in self.written_equations() {
                self.graph_equation(e, scope, &mut edges, false);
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

    fn graph_equation(&mut self, e: &'a Equation, scope: Scope, edges: &mut Edges, nested: bool) {
        match &e.kind {
            EquationKind::Connect { from, to } => {
                self.graph_connect(from, to, scope, edges, nested, e.span)
            }
            EquationKind::Call { function, args } => {
                let Some(op) = operator(function) else { return };
                if nested {
                    let what = format!("`Connections.{op}` inside a for-, if- or when-equation");
                    self.unsupported(&what, e.span);
                    return;
                }
                let nodes: Vec<InstanceId> = args
                    .positional
                    .iter()
                    .take(if op == "branch" { 2 } else { 1 })
                    .filter_map(|a| match a {
                        FunctionArg::Expr(ast::Expr {
                            kind: ast::ExprKind::Ref(r),
                            ..
                        }) => self.node_of(r, scope),
                        _ => None,
                    })
                    .collect();
                nodes.iter().for_each(|&n| edges.node(n));
                match (op, nodes.as_slice()) {
                    ("branch", [a, b]) => edges.branches.push((*a, *b)),
                    ("root", [a]) => edges.definite.push((*a, e.span)),
                    ("potentialRoot", [a]) => {
                        let priority = self.priority(args, scope);
                        edges.potential.push((*a, priority, e.span))
                    }
                    _ => {}
                }
            }
            EquationKind::For { body, .. } => body
                .iter()
                .for_each(|b| self.graph_equation(b, scope, edges, true)),
            EquationKind::If {
                branches,
                otherwise,
            } => {
                for b in branches
                    .iter()
                    .flat_map(|(_, body)| body)
                    .chain(otherwise.iter().flatten())
                {
                    self.graph_equation(b, scope, edges, true);
                }
            }
            EquationKind::When { branches } => {
                for b in branches.iter().flat_map(|(_, body)| body) {
                    self.graph_equation(b, scope, edges, true);
                }
            }
            EquationKind::Simple { .. } => {}
        }
    }

    /// The overdetermined components joined by `connect(from, to)`: optional edges.
    fn graph_connect(
        &mut self,
        from: &'a ComponentRef,
        to: &'a ComponentRef,
        scope: Scope,
        edges: &mut Edges,
        nested: bool,
        span: Span,
    ) {
        let Some(instance) = scope.instance else {
            return;
        };
        let locals = Locals::default();
        let (Some(a), Some(b)) = (
            self.select(instance, from, scope, &locals),
            self.select(instance, to, scope, &locals),
        ) else {
            return;
        };
        for (x, y) in a.ids.iter().zip(&b.ids) {
            for name in self.overdetermined_children(*x) {
                let (Some(p), Some(q)) = (self.child(*x, &name), self.child(*y, &name)) else {
                    continue;
                };
                if nested {
                    let what = "`connect` of overdetermined connectors inside a for-, if- or \
                                when-equation";
                    self.unsupported(what, span);
                    return;
                }
                edges.node(p);
                edges.node(q);
                edges.edges.push((p, q, span));
            }
        }
    }

    fn child(&self, id: InstanceId, name: &str) -> Option<InstanceId> {
        self.instance(id).by_name.get(name)?.first().copied()
    }

    /// The names of the components of a connector instance whose type (or record class)
    /// declares `equalityConstraint`.
    fn overdetermined_children(&self, id: InstanceId) -> Vec<String> {
        let InstanceKind::Composite { class, .. } = self.instance(id).kind else {
            return Vec::new();
        };
        let mut out = Vec::new();
        let mut classes = vec![class];
        let mut seen = BTreeSet::new();
        while let Some(c) = classes.pop() {
            let Some(def) = self.library.def(c).filter(|_| seen.insert(c)) else {
                continue;
            };
            for (element, _) in elements(def) {
                let ast::ElementKind::Component { clause, .. } = &element.kind else {
                    continue;
                };
                let Some(TypeRef::Class(t)) = self.lookup.class(Some(c), &clause.type_name) else {
                    continue;
                };
                if self.lookup.member(t, "equalityConstraint").is_some() {
                    out.extend(clause.components.iter().map(|d| d.name.name.to_string()));
                }
            }
            classes.extend(self.lookup.bases(c, def));
        }
        out
    }

    /// The instance an argument of `Connections.*` names (a scalar or a record).
    fn node_of(&mut self, r: &'a ComponentRef, scope: Scope) -> Option<InstanceId> {
        let selection = self.select(scope.instance?, r, scope, &Locals::default())?;
        match selection.ids.as_slice() {
            [one] => Some(*one),
            _ => None,
        }
    }

    /// The priority of `potentialRoot(a, priority)`, 0 when not given.
    fn priority(&mut self, args: &'a ast::FunctionArgs, scope: Scope) -> i64 {
        let given = args.positional.get(1).or_else(|| {
            args.named
                .iter()
                .find(|n| n.name.name == "priority")
                .map(|n| &n.value)
        });
        match given {
            Some(FunctionArg::Expr(e)) => {
                match self.structural(e, scope, &Locals::default(), "the priority of a root") {
                    Some(Value::Integer(i)) => i,
                    _ => 0,
                }
            }
            _ => 0,
        }
    }
}

impl<'a> Instantiator<'a> {
    /// Roots, loops and distances of each subgraph.
    fn solve(&mut self, edges: Edges) -> Graph {
        let mut graph = Graph::default();
        let mut adjacent: BTreeMap<InstanceId, Vec<InstanceId>> = BTreeMap::new();
        let all = edges
            .edges
            .iter()
            .map(|(a, b, _)| (*a, *b))
            .chain(edges.branches.iter().copied());
        for (a, b) in all {
            adjacent.entry(a).or_default().push(b);
            adjacent.entry(b).or_default().push(a);
        }
        for (a, b) in &edges.branches {
            graph.branches.entry(*a).or_default().push(*b);
            graph.branches.entry(*b).or_default().push(*a);
        }
        let mut done = BTreeSet::new();
        for &start in &edges.nodes {
            if done.contains(&start) {
                continue;
            }
            let members = component(start, &adjacent);
            done.extend(members.iter().copied());
            let Some(root) = self.pick_root(&members, &edges) else {
                continue;
            };
            graph.roots.insert(root);
            let links: usize = members
                .iter()
                .map(|m| adjacent.get(m).map_or(0, Vec::len))
                .sum();
            if links / 2 >= members.len() {
                let span = edges
                    .edges
                    .iter()
                    .find(|(a, _, _)| members.contains(a))
                    .map(|e| e.2);
                let what = "a loop of overdetermined connectors (it needs `equalityConstraint` \
                            in place of the potential equations)";
                self.unsupported(what, span.unwrap_or_default());
            }
            distances(root, &adjacent, &mut graph.distance);
        }
        graph
    }

    /// The root of one subgraph: its definite root, else its potential root of lowest
    /// priority; `None` (and the error recorded) when there are several or none.
    fn pick_root(&mut self, members: &BTreeSet<InstanceId>, edges: &Edges) -> Option<InstanceId> {
        let definite: Vec<_> = edges
            .definite
            .iter()
            .filter(|(n, _)| members.contains(n))
            .collect();
        let path = |s: &Self, id: InstanceId| s.instance(id).path.clone();
        match definite.as_slice() {
            [(one, _)] => return Some(*one),
            [(a, _), (b, span), ..] => {
                let what = format!(
                    "`{}` and `{}` are both definite roots of one connected set",
                    path(self, *a),
                    path(self, *b)
                );
                self.error(InstErrorKind::Overconstrained { what }, *span);
                return None;
            }
            [] => {}
        }
        let potential = edges
            .potential
            .iter()
            .filter(|(n, _, _)| members.contains(n))
            .min_by_key(|(_, p, _)| *p);
        if let Some((n, _, _)) = potential {
            return Some(*n);
        }
        let first = *members.iter().next()?;
        let span = self.instance(first).span;
        let what = format!(
            "the connected set of `{}` has no root (`Connections.root` or `potentialRoot`)",
            path(self, first)
        );
        self.error(InstErrorKind::Overconstrained { what }, span);
        None
    }

    /// `Connections.isRoot(a)` or `Connections.rooted(a)`, for the instance `a` names.
    pub(crate) fn graph_query(&mut self, op: &str, node: InstanceId, span: Span) -> Option<bool> {
        let graph = self.connection_graph().clone();
        if op == "isRoot" {
            return Some(graph.roots.contains(&node));
        }
        let here = graph.distance.get(&node).copied();
        let other = graph.branches.get(&node).and_then(|b| b.first().copied());
        match (here, other.and_then(|o| graph.distance.get(&o).copied())) {
            (Some(d), Some(e)) => Some(d < e),
            _ => {
                let what = format!(
                    "`Connections.rooted({})`: it is not a node of a `Connections.branch` in a rooted set",
                    self.instance(node).path
                );
                self.error(InstErrorKind::Overconstrained { what }, span);
                None
            }
        }
    }
}

/// The nodes reachable from `start`.
fn component(
    start: InstanceId,
    adjacent: &BTreeMap<InstanceId, Vec<InstanceId>>,
) -> BTreeSet<InstanceId> {
    let mut seen = BTreeSet::from([start]);
    let mut stack = vec![start];
    while let Some(n) = stack.pop() {
        for &m in adjacent.get(&n).into_iter().flatten() {
            if seen.insert(m) {
                stack.push(m);
            }
        }
    }
    seen
}

/// Breadth-first distances from `root` over every edge.
fn distances(
    root: InstanceId,
    adjacent: &BTreeMap<InstanceId, Vec<InstanceId>>,
    out: &mut BTreeMap<InstanceId, usize>,
) {
    let mut queue = VecDeque::from([(root, 0)]);
    out.insert(root, 0);
    while let Some((n, d)) = queue.pop_front() {
        for &m in adjacent.get(&n).into_iter().flatten() {
            if let std::collections::btree_map::Entry::Vacant(slot) = out.entry(m) {
                slot.insert(d + 1);
                queue.push_back((m, d + 1));
            }
        }
    }
}

impl<'a> Instantiator<'a> {
    /// `Connections.isRoot(a)` or `Connections.rooted(a)` in an expression: a Boolean
    /// constant of the flat model.
    pub(crate) fn connections_query(
        &mut self,
        op: &str,
        args: &'a ast::FunctionArgs,
        scope: Scope,
        span: Span,
    ) -> Option<super::expr::Shaped> {
        use crate::flat::{FlatExpr, Literal};
        let node = match (op, args.positional.as_slice()) {
            (
                "isRoot" | "rooted",
                [
                    FunctionArg::Expr(ast::Expr {
                        kind: ast::ExprKind::Ref(r),
                        ..
                    }),
                ],
            ) => self.node_of(r, scope)?,
            ("isRoot" | "rooted", _) => {
                self.error(wrong_argument(op, "one component"), span);
                return None;
            }
            _ => {
                let name = format!("Connections.{op}");
                let kind = InstErrorKind::UnknownName {
                    name,
                    suggestions: super::error::suggestions(op, ["isRoot", "rooted"]),
                };
                self.error(kind, span);
                return None;
            }
        };
        let value = self.graph_query(op, node, span)?;
        Some(super::expr::Shaped::scalar(FlatExpr::Literal(
            Literal::Boolean(value),
        )))
    }

    /// `Connections.branch/root/potentialRoot(...)` as an equation: no equation; the
    /// arguments must name components, and the graph is built (its errors reported).
    pub(crate) fn connections_equation(
        &mut self,
        function: &ComponentRef,
        args: &'a ast::FunctionArgs,
        scope: Scope,
        span: Span,
    ) {
        let wanted = if operator(function) == Some("branch") {
            2
        } else {
            1
        };
        let refs: Vec<&'a ComponentRef> = args
            .positional
            .iter()
            .filter_map(|a| match a {
                FunctionArg::Expr(ast::Expr {
                    kind: ast::ExprKind::Ref(r),
                    ..
                }) => Some(r),
                _ => None,
            })
            .take(wanted)
            .collect();
        if refs.len() < wanted {
            let op = operator(function).unwrap_or_default();
            let expected = if wanted == 2 {
                "two components"
            } else {
                "a component"
            };
            self.error(wrong_argument(op, expected), span);
            return;
        }
        for r in refs {
            self.node_of(r, scope);
        }
        self.connection_graph();
    }

    /// The value of an if-equation's condition made of `Connections.isRoot/rooted` (and
    /// `not`), known once the graph is solved.
    pub(crate) fn graph_condition(
        &mut self,
        c: &'a ast::Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Value> {
        let (negated, call) = match &c.kind {
            ast::ExprKind::Unary {
                op: ast::UnaryOp::Not,
                operand,
            } => (true, &**operand),
            _ => (false, c),
        };
        let ast::ExprKind::Call {
            function: ast::CallTarget::Ref(r),
            ..
        } = &call.kind
        else {
            return None;
        };
        operator(r)?;
        let value = self.translate_scalar(call, scope, locals)?;
        match value {
            crate::flat::FlatExpr::Literal(crate::flat::Literal::Boolean(b)) => {
                Some(Value::Boolean(b != negated))
            }
            _ => None,
        }
    }
}

fn wrong_argument(op: &str, expected: &str) -> InstErrorKind {
    InstErrorKind::WrongArgument {
        function: format!("Connections.{op}"),
        expected: expected.to_string(),
        found: "other arguments".into(),
    }
}
