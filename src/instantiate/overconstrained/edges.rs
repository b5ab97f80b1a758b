//! The nodes, edges and roots of the virtual connection graph, read from the equations
//! written in the instance tree: `connect` of overdetermined connectors (optional edges),
//! `Connections.branch` (required edges), `Connections.root` and `potentialRoot`.
//! For-equations are unrolled (`Connections.branch(plug.reference, pin[j].reference)` in
//! a loop over the phases); an if-equation whose condition is a parameter expression is
//! read in its taken branch; connects to disabled conditional components are skipped.
//! Such equations in when-equations, or in if-equations decided only at run time, are
//! reported as not supported.
//!
//! Reads the instance tree and the AST; fills [`Edges`] and records errors.

use std::collections::BTreeSet;

use crate::eval::Value;
use crate::library::ClassId;
use crate::syntax::ast::{self, ComponentRef, Equation, EquationKind, FunctionArg, Span};

use super::super::Instantiator;
use super::super::expr::Locals;
use super::super::lookup::{TypeRef, elements};
use super::super::modifier::Scope;
use super::super::tree::{InstanceId, InstanceKind};
use super::Edges;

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
    pub(super) fn graph_equation(
        &mut self,
        e: &'a Equation,
        scope: Scope,
        locals: &Locals,
        edges: &mut Edges,
        nested: bool,
    ) {
        match &e.kind {
            EquationKind::Connect { from, to } => {
                self.graph_connect([from, to], scope, locals, edges, nested, e.span)
            }
            EquationKind::Call { function, args } => {
                let Some(op) = operator(function) else { return };
                if nested {
                    let what = format!(
                        "`Connections.{op}` inside a when-equation or an if-equation decided at run time"
                    );
                    self.unsupported(&what, e.span);
                    return;
                }
                self.graph_call(op, args, scope, locals, edges, e.span);
            }
            EquationKind::For { indices, body } => {
                self.graph_for(indices, body, scope, locals, edges, nested)
            }
            EquationKind::If {
                branches,
                otherwise,
            } => self.graph_if(branches, otherwise.as_deref(), scope, locals, edges, nested),
            EquationKind::When { branches } => {
                for b in branches.iter().flat_map(|(_, body)| body) {
                    self.graph_equation(b, scope, locals, edges, true);
                }
            }
            EquationKind::Simple { .. } => {}
        }
    }

    /// `Connections.branch/root/potentialRoot(...)`: an edge or a root.
    fn graph_call(
        &mut self,
        op: &str,
        args: &'a ast::FunctionArgs,
        scope: Scope,
        locals: &Locals,
        edges: &mut Edges,
        span: Span,
    ) {
        let nodes: Vec<InstanceId> = args
            .positional
            .iter()
            .take(if op == "branch" { 2 } else { 1 })
            .filter_map(|a| match a {
                FunctionArg::Expr(ast::Expr {
                    kind: ast::ExprKind::Ref(r),
                    ..
                }) => self.node_at(r, scope, locals),
                _ => None,
            })
            .collect();
        nodes.iter().for_each(|&n| edges.node(n));
        match (op, nodes.as_slice()) {
            ("branch", [a, b]) => edges.branches.push((*a, *b, span)),
            ("root", [a]) => edges.definite.push((*a, span)),
            ("potentialRoot", [a]) => {
                let priority = self.priority(args, scope, locals);
                edges.potential.push((*a, priority, span))
            }
            _ => {}
        }
    }

    /// The body of a for-equation once per value of each index.
    fn graph_for(
        &mut self,
        indices: &'a [ast::ForIndex],
        body: &'a [Equation],
        scope: Scope,
        locals: &Locals,
        edges: &mut Edges,
        nested: bool,
    ) {
        let Some((first, rest)) = indices.split_first() else {
            for b in body {
                self.graph_equation(b, scope, locals, edges, nested);
            }
            return;
        };
        // A range that cannot be evaluated is reported where the equations are translated.
        let Some(range) = &first.range else { return };
        let Some(values) = self.integer_values(range, scope, locals) else {
            return;
        };
        for v in values {
            let inner = locals.with(&first.name.name, v);
            self.graph_for(rest, body, scope, &inner, edges, nested);
        }
    }

    /// The taken branch of an if-equation whose conditions are known now; every branch,
    /// as nested, when they are not.
    fn graph_if(
        &mut self,
        branches: &'a [(ast::Expr, Vec<Equation>)],
        otherwise: Option<&'a [Equation]>,
        scope: Scope,
        locals: &Locals,
        edges: &mut Edges,
        nested: bool,
    ) {
        let taken = self.known_branch(branches, otherwise, scope, locals);
        let (bodies, nested): (Vec<&'a [Equation]>, bool) = match taken {
            Some(body) => (vec![body], nested),
            None => (
                branches
                    .iter()
                    .map(|(_, b)| b.as_slice())
                    .chain(otherwise)
                    .collect(),
                true,
            ),
        };
        for b in bodies.into_iter().flatten() {
            self.graph_equation(b, scope, locals, edges, nested);
        }
    }

    /// The branch an if-equation takes when its conditions are parameter expressions;
    /// nothing is recorded (the translation decides it again).
    fn known_branch(
        &mut self,
        branches: &'a [(ast::Expr, Vec<Equation>)],
        otherwise: Option<&'a [Equation]>,
        scope: Scope,
        locals: &Locals,
    ) -> Option<&'a [Equation]> {
        let (errors, uses) = (self.errors.len(), self.structural_uses.len());
        let mut taken = Some(otherwise.unwrap_or_default());
        for (c, body) in branches {
            match self.structural(c, scope, locals, "a condition") {
                Some(Value::Boolean(true)) => {
                    taken = Some(body.as_slice());
                    break;
                }
                Some(Value::Boolean(false)) => continue,
                _ => {
                    taken = None;
                    break;
                }
            }
        }
        self.errors.truncate(errors);
        self.structural_uses.truncate(uses);
        taken
    }

    /// The overdetermined components joined by `connect(from, to)`: optional edges.
    fn graph_connect(
        &mut self,
        [from, to]: [&'a ComponentRef; 2],
        scope: Scope,
        locals: &Locals,
        edges: &mut Edges,
        nested: bool,
        span: Span,
    ) {
        let Some(instance) = scope.instance else {
            return;
        };
        if self.disabled_in(instance, from).is_some() || self.disabled_in(instance, to).is_some() {
            return;
        }
        let (Some(a), Some(b)) = (
            self.select(instance, from, scope, locals),
            self.select(instance, to, scope, locals),
        ) else {
            return;
        };
        for (x, y) in a.ids.iter().zip(&b.ids) {
            for (p, q, _) in self.overdetermined_pairs(*x, *y) {
                if nested {
                    let what = "`connect` of overdetermined connectors inside a when-equation \
                                or an if-equation decided at run time";
                    self.unsupported(what, span);
                    return;
                }
                edges.node(p);
                edges.node(q);
                edges.edges.push((p, q, span));
            }
        }
    }

    /// The overdetermined components of connectors `x` and `y` that a `connect` of them
    /// pairs, at any depth (the pins of a plug), with their type or record class.
    pub(crate) fn overdetermined_pairs(
        &self,
        x: InstanceId,
        y: InstanceId,
    ) -> Vec<(InstanceId, InstanceId, ClassId)> {
        let mut out = Vec::new();
        self.collect_pairs(x, y, &mut out);
        out
    }

    fn collect_pairs(
        &self,
        x: InstanceId,
        y: InstanceId,
        out: &mut Vec<(InstanceId, InstanceId, ClassId)>,
    ) {
        let own = self.overdetermined_children(x);
        for &cx in &self.instance(x).children {
            let name = &self.instance(cx).name;
            let Some(&cy) = self
                .instance(y)
                .children
                .iter()
                .find(|&&c| self.instance(c).name == *name)
            else {
                continue;
            };
            let declared = name.split('[').next().unwrap_or(name);
            if let Some((_, class)) = own.iter().find(|(n, _)| n == declared) {
                out.push((cx, cy, *class));
            } else if matches!(self.instance(cx).kind, InstanceKind::Composite { .. }) {
                self.collect_pairs(cx, cy, out);
            }
        }
    }

    /// The names of the components of a connector instance whose type (or record class)
    /// declares `equalityConstraint`, with that type or class.
    pub(crate) fn overdetermined_children(&self, id: InstanceId) -> Vec<(String, ClassId)> {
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
                    out.extend(
                        clause
                            .components
                            .iter()
                            .map(|d| (d.name.name.to_string(), t)),
                    );
                }
            }
            classes.extend(self.lookup.bases(c, def));
        }
        out
    }

    /// The instance an argument of `Connections.*` names (a scalar or a record).
    pub(super) fn node_at(
        &mut self,
        r: &'a ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<InstanceId> {
        let selection = self.select(scope.instance?, r, scope, locals)?;
        match selection.ids.as_slice() {
            [one] => Some(*one),
            _ => None,
        }
    }

    /// The priority of `potentialRoot(a, priority)`, 0 when not given.
    fn priority(&mut self, args: &'a ast::FunctionArgs, scope: Scope, locals: &Locals) -> i64 {
        let given = args.positional.get(1).or_else(|| {
            args.named
                .iter()
                .find(|n| n.name.name == "priority")
                .map(|n| &n.value)
        });
        match given {
            Some(FunctionArg::Expr(e)) => {
                match self.structural(e, scope, locals, "the priority of a root") {
                    Some(Value::Integer(i)) => i,
                    _ => 0,
                }
            }
            _ => 0,
        }
    }
}
