//! `connect` equations -> connection sets -> equations (spec 9.2).
//!
//! Each connector variable takes part as an inside element (its connector is a component of
//! a component of the instance where `connect` is written) or an outside one (a connector of
//! that instance itself). Elements joined by `connect` form connection sets
//! ([`ConnectionSets`], shared with the balance check); a set of potentials gives
//! `a = b = ...`, a set of flows gives `sum(inside) - sum(outside) = 0`. A flow that is in
//! no set as an inside element gets `f = 0`: connectors left open, top-level connectors
//! included.
//!
//! Reads the pending connects and the flat variables; adds equations to the flat model and
//! keeps the connection sets in `Instantiator::connections`.

use std::collections::BTreeSet;

use crate::flat::{Connection, Equation, EquationKind, FlatExpr, Origin, VarId, Variability};

use super::Instantiator;
use super::connection_sets::{ConnectionSets, Element, Join};
use super::error::InstErrorKind;
use super::tree::{InstanceId, InstanceKind};
use crate::syntax::ast::ComponentRef;

impl<'a> Instantiator<'a> {
    /// The connection sets of every pending `connect` (kept in `self.wiring.sets`), their
    /// equations, and `f = 0` for the open flows.
    pub(crate) fn connect_equations(&mut self) {
        self.check_stream_connectors();
        self.check_expandable_connectors();
        self.quiet_actual_streams();
        let joins = self.pending_joins();
        let absent = self.absent_bus_elements(&joins);
        let present = |j: &Join| {
            ![j.a.0, j.b.0]
                .iter()
                .any(|v| absent.contains(&(v.0 as usize)))
        };
        let connections = ConnectionSets::of(joins.into_iter().filter(present).collect());
        for set in connections.sets() {
            let origin = Origin {
                component: String::from("connect"),
                span: set.first_join.span,
            };
            self.one_set(&set.elements, origin);
        }
        self.open_flows(&connections, &absent);
        self.in_stream_equations(&connections);
        self.wiring.sets = connections;
        self.drop_absent_bus_elements(&absent);
    }

    /// The pairs of connector variables the pending `connect`s join, in the order written.
    fn pending_joins(&mut self) -> Vec<Join> {
        let mut joins = Vec::new();
        for pending in std::mem::take(&mut self.wiring.pending) {
            if pending.from.ids.len() != pending.to.ids.len() {
                let kind = InstErrorKind::ShapeMismatch {
                    what: "the two sides of `connect`".into(),
                    left: format!("{} connector(s)", pending.from.ids.len()),
                    right: format!("{} connector(s)", pending.to.ids.len()),
                };
                self.error(kind, pending.span);
                continue;
            }
            let side = |k: usize| pending.through_outer[k];
            for (&a, &b) in pending.from.ids.iter().zip(&pending.to.ids) {
                if let Some(name) = [a, b].into_iter().find_map(|i| self.non_connector(i)) {
                    self.error(InstErrorKind::NotAConnector { name }, pending.span);
                    continue;
                }
                // A connect outside the spanning tree does not equate its overdetermined
                // components (spec 9.4.2).
                let broken = self.broken_variables(a, b, pending.span);
                for (va, vb) in self.matching_leaves(a, b, pending.span) {
                    if broken.contains(&va) {
                        continue;
                    }
                    // Two parameters or constants give no connection equation (spec 9.3).
                    let of = |v| self.flat.model.variable(v).variability;
                    if of(va) <= Variability::Parameter && of(va) == of(vb) {
                        continue;
                    }
                    joins.push(Join {
                        scope: pending.scope,
                        a: (
                            va,
                            side(0).unwrap_or_else(|| self.is_inside(a, pending.scope)),
                        ),
                        b: (
                            vb,
                            side(1).unwrap_or_else(|| self.is_inside(b, pending.scope)),
                        ),
                        span: pending.span,
                    });
                }
            }
        }
        joins
    }

    fn one_set(&mut self, set: &[Element], origin: Origin) {
        if set
            .iter()
            .any(|(v, _)| self.flat.model.variable(*v).connection == Connection::Stream)
        {
            return self.stream_set(set, origin);
        }
        let flow = set
            .iter()
            .any(|(v, _)| self.flat.model.variable(*v).connection == Connection::Flow);
        if flow {
            let terms = set
                .iter()
                .map(|(v, inside)| (if *inside { 1.0 } else { -1.0 }, *v))
                .collect();
            self.flat.model.equations.push(Equation {
                kind: EquationKind::FlowSum(terms),
                origin,
            });
            return;
        }
        let mut vars: Vec<VarId> = set.iter().map(|(v, _)| *v).collect();
        vars.dedup();
        for pair in vars.windows(2) {
            let kind = EquationKind::Equal(FlatExpr::Var(pair[0]), FlatExpr::Var(pair[1]));
            self.flat.model.equations.push(Equation {
                kind,
                origin: origin.clone(),
            });
        }
    }

    /// `f = 0` for each flow variable of a connector that no `connect` reaches from outside.
    fn open_flows(&mut self, connections: &ConnectionSets, absent: &BTreeSet<usize>) {
        for k in 0..self.flat.model.variables.len() {
            let v = VarId(k as u32);
            let variable = self.flat.model.variable(v);
            if variable.connection != Connection::Flow
                || connections.contains(&(v, true))
                || absent.contains(&k)
            {
                continue;
            }
            let origin = Origin {
                component: String::from("unconnected"),
                span: variable.origin.span,
            };
            let kind = EquationKind::Equal(FlatExpr::Var(v), FlatExpr::real(0.0));
            self.flat.model.equations.push(Equation { kind, origin });
        }
    }

    /// Whether connector `c`, referenced in a `connect` of instance `scope`, is inside: the
    /// component of `scope` that holds it is not itself a connector.
    fn is_inside(&self, c: InstanceId, scope: InstanceId) -> bool {
        let mut at = c;
        while let Some(parent) = self.instance(at).parent.filter(|&p| p != scope) {
            at = parent;
        }
        !self.is_connector_instance(at)
    }

    /// Whether instance `id` is a connector (a scalar one: `RealInput`, or a composite).
    fn is_connector_instance(&self, id: InstanceId) -> bool {
        matches!(
            self.instance(id).kind,
            InstanceKind::Composite {
                connector: true,
                ..
            } | InstanceKind::Scalar(_)
        )
    }

    /// For a `connect` side `r` of instance `scope` whose first name is an `outer`
    /// component: whether it is inside. The outer counts as a component of `scope` (spec
    /// 9.1.2 tells inside from outside before outers are resolved): inside unless the
    /// outer is itself a connector. `None` for a side written without an outer.
    pub(crate) fn outer_side(&self, scope: InstanceId, r: &ComponentRef) -> Option<bool> {
        let ids = self.resolve_outer(scope, &r.parts.first()?.ident.name)?;
        Some(!self.is_connector_instance(*ids.first()?))
    }

    /// The path of `id` if it is a model, block or record component: `connect` joins
    /// connectors (and their elements) only.
    fn non_connector(&self, id: InstanceId) -> Option<String> {
        let instance = self.instance(id);
        matches!(
            instance.kind,
            InstanceKind::Composite {
                connector: false,
                ..
            }
        )
        .then(|| instance.path.clone())
    }

    /// The scalar variables of two connectors paired by their names inside the connectors.
    fn matching_leaves(
        &mut self,
        a: InstanceId,
        b: InstanceId,
        span: crate::syntax::ast::Span,
    ) -> Vec<(VarId, VarId)> {
        let (mut la, mut lb) = (self.leaves(a, ""), self.leaves(b, ""));
        if self.is_bus(a) || self.is_bus(b) {
            // The elements of joined buses are the same set, each in its own order.
            la.sort_by(|x, y| x.0.cmp(&y.0));
            lb.sort_by(|x, y| x.0.cmp(&y.0));
        }
        let names = |l: &[(String, VarId)]| l.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
        if names(&la) != names(&lb) {
            let kind = InstErrorKind::ShapeMismatch {
                what: "the connectors".into(),
                left: format!(
                    "`{}` with {{{}}}",
                    self.instance(a).path,
                    names(&la).join(", ")
                ),
                right: format!(
                    "`{}` with {{{}}}",
                    self.instance(b).path,
                    names(&lb).join(", ")
                ),
            };
            self.error(kind, span);
            return Vec::new();
        }
        la.into_iter()
            .zip(lb)
            .map(|((_, x), (_, y))| (x, y))
            .collect()
    }

    /// The scalars of an instance with their names relative to it.
    pub(crate) fn leaves(&self, id: InstanceId, prefix: &str) -> Vec<(String, VarId)> {
        match self.instance(id).kind {
            InstanceKind::Scalar(_) => self.tree.var_of[id.0 as usize]
                .map(|v| (prefix.to_string(), v))
                .into_iter()
                .collect(),
            InstanceKind::Composite { .. } => self
                .instance(id)
                .children
                .iter()
                .flat_map(|&c| {
                    let name = if prefix.is_empty() {
                        self.instance(c).name.clone()
                    } else {
                        format!("{prefix}.{}", self.instance(c).name)
                    };
                    self.leaves(c, &name)
                })
                .collect(),
        }
    }
}
