//! The equations of stream connection sets (spec 15.2): one mixing equation for each
//! stream variable of an outside connector in a set, and the definition of every
//! `inStream` variable made while the equations were read. Both take the value
//! [`mixing`](Instantiator::mixing) gives; the regularisation is the spec's recommended
//! `positiveMax` with its smooth blend (15.2):
//!
//! ```text
//! s      = sum(max(w_j, 0))                    w_j: the flow into the set through member j
//! alpha  = smooth(1, if s > eps then 1 else if s > 0 then (s/eps)^2*(3 - 2*s/eps) else 0)
//! pm_j   = alpha*max(w_j, 0) + (1 - alpha)*eps
//! value  = sum(pm_j*h_j) / sum(pm_j)
//! ```
//!
//! with `eps` = [`MIXING_EPS`] times the smallest `nominal` of the set's flows (1 where
//! none is given). Above a total inflow of `eps` this is the exact mass-weighted mean; at
//! zero flow it is the plain mean of the members that may flow in. `alpha` is written
//! without its `if` (the same values, see [`blend`]), so it makes no event. Members whose flow cannot enter
//! the set by their `min`/`max` attributes are left out, and a single member left gives
//! its value alone (the spec's cases N = 2 and N = 1, M = 1).
//!
//! Reads the connection sets and the flat variables; adds equations to the flat model.

use std::collections::{BTreeMap, BTreeSet};

use crate::flat::{
    BuiltinCall, Connection, Equation, EquationKind, FlatExpr, Literal, Origin, VarId,
};
use crate::syntax::ast::{BinaryOp, Span, UnaryOp};

use super::Instantiator;
use super::connection_sets::{ConnectionSets, Element};
use super::error::InstErrorKind;
use super::stream::ConnectorFault;
use super::tree::InstanceKind;

/// The relative size of the smallest flow below which the mixing weights blend into equal
/// ones: `eps` of the spec's `positiveMax` is this times the smallest nominal flow.
pub(crate) const MIXING_EPS: f64 = 1e-5;

/// One other member of a set as the mixing rule reads it: the flow into the set through
/// it, and the value it brings.
struct Inflow {
    flow: FlatExpr,
    value: FlatExpr,
    nominal: f64,
}

impl<'a> Instantiator<'a> {
    /// E0464 once per connector class holding a stream variable and not exactly one scalar
    /// flow variable (spec 15.1).
    pub(crate) fn check_stream_connectors(&mut self) {
        let mut seen = BTreeSet::new();
        for k in 0..self.flat.model.variables.len() {
            let v = VarId(k as u32);
            if self.flat.model.variable(v).connection != Connection::Stream {
                continue;
            }
            let Some(connector) = self.connector_of(v) else {
                continue;
            };
            let InstanceKind::Composite { class, .. } = self.instance(connector).kind else {
                continue;
            };
            let flows = self.flows_of(connector);
            if flows.len() == 1 || !seen.insert(class) {
                continue;
            }
            let path = &self.instance(connector).path;
            let name = &self.flat.model.variable(v).name;
            let stream = name.strip_prefix(&format!("{path}.")).unwrap_or(name);
            let fault = ConnectorFault::FlowCount {
                connector: self.library.full_name(class),
                stream: stream.to_string(),
                flows: flows.into_iter().map(|(n, _)| n).collect(),
            };
            let span = self.flat.model.variable(v).origin.span;
            self.error(InstErrorKind::Connector { fault }, span);
        }
    }

    /// A set of stream variables: no equation for its inside members; for each outside
    /// one, `c.h = ` the mixing of the others (spec 15.2).
    pub(crate) fn stream_set(&mut self, set: &[Element], origin: Origin) {
        let is_stream =
            |s: &Self, v: VarId| s.flat.model.variable(v).connection == Connection::Stream;
        if let Some(&(other, _)) = set.iter().find(|(v, _)| !is_stream(self, *v)) {
            let stream = set.iter().find(|(v, _)| is_stream(self, *v)).map(|e| e.0);
            let name = |v: VarId| self.flat.model.variable(v).name.clone();
            let fault = ConnectorFault::MixedSet {
                stream: stream.map(name).unwrap_or_default(),
                other: name(other),
            };
            self.error(InstErrorKind::Connector { fault }, origin.span);
            return;
        }
        for &(q, inside) in set {
            if !inside {
                let value = self.mixing((q, false), set);
                let kind = EquationKind::Equal(FlatExpr::Var(q), value);
                let origin = origin.clone();
                self.flat.model.equations.push(Equation { kind, origin });
            }
        }
    }

    /// `inStream(v) = ` the mixing of the set where `v` is an inside member, or `v` itself
    /// when no `connect` reaches it from outside (unconnected: spec 15.2, N = 1), for every
    /// `inStream` variable, those this makes included.
    pub(crate) fn in_stream_equations(&mut self, connections: &ConnectionSets) {
        let sets = connections.sets();
        let mut set_of = BTreeMap::new();
        for (k, set) in sets.iter().enumerate() {
            set_of.extend(set.elements.iter().map(|&e| (e, k)));
        }
        let spans: Vec<Span> = sets.iter().map(|s| s.first_join.span).collect();
        let members: Vec<Vec<Element>> = sets.into_iter().map(|s| s.elements).collect();
        let mut k = 0;
        while k < self.wiring.streams.made.len() {
            let (v, made) = self.wiring.streams.made[k];
            let (value, span) = match set_of.get(&(v, true)) {
                Some(&s) => (self.mixing((v, true), &members[s]), spans[s]),
                None => (FlatExpr::Var(v), self.flat.model.variable(v).origin.span),
            };
            let origin = Origin {
                component: String::from("connect"),
                span,
            };
            let kind = EquationKind::Equal(FlatExpr::Var(made), value);
            self.flat.model.equations.push(Equation { kind, origin });
            k += 1;
        }
    }

    /// The value flowing into the set through member `own`: the regularised mean of what
    /// the other members bring, weighted by their inflows.
    fn mixing(&mut self, own: Element, set: &[Element]) -> FlatExpr {
        let mut inflows = Vec::new();
        for &(w, inside) in set.iter().filter(|&&e| e != own) {
            let Some(flow) = self.flow_of(w) else {
                continue;
            };
            if !self.may_flow_in(flow, inside) {
                continue;
            }
            let (flow_in, value) = if inside {
                let minus = FlatExpr::Unary(UnaryOp::Minus, Box::new(FlatExpr::Var(flow)));
                (minus, FlatExpr::Var(w))
            } else {
                (FlatExpr::Var(flow), FlatExpr::Var(self.in_stream(w)))
            };
            let nominal = self.flat.model.variable(flow).attributes.nominal.as_ref();
            let nominal = nominal
                .and_then(literal)
                .filter(|n| *n > 0.0)
                .unwrap_or(1.0);
            inflows.push(Inflow {
                flow: flow_in,
                value,
                nominal,
            });
        }
        match inflows.len() {
            0 if own.1 => FlatExpr::Var(own.0),
            0 => FlatExpr::real(0.0),
            1 => inflows
                .pop()
                .map(|i| i.value)
                .unwrap_or(FlatExpr::real(0.0)),
            _ => regularised_mean(inflows),
        }
    }

    /// Whether the flow can enter the set through this member by its `min`/`max`: an
    /// inside member's flow `f` enters as `-f`, an outside one's as `f`.
    fn may_flow_in(&self, flow: VarId, inside: bool) -> bool {
        let a = &self.flat.model.variable(flow).attributes;
        if inside {
            !a.min
                .as_ref()
                .and_then(literal)
                .is_some_and(|min| min >= 0.0)
        } else {
            !a.max
                .as_ref()
                .and_then(literal)
                .is_some_and(|max| max <= 0.0)
        }
    }
}

/// The spec's regularised mixing of two or more inflows, its sums gathered:
/// `(alpha*sum(max(w_j, 0)*h_j) + (1 - alpha)*eps*sum(h_j)) / (alpha*s + (1 - alpha)*eps*n)`.
fn regularised_mean(inflows: Vec<Inflow>) -> FlatExpr {
    let eps = MIXING_EPS
        * inflows
            .iter()
            .map(|i| i.nominal)
            .fold(f64::INFINITY, f64::min);
    let count = inflows.len() as f64;
    let positive = |f: &FlatExpr| call(BuiltinCall::Max, f.clone(), real(0.0));
    let s = sum(inflows.iter().map(|i| positive(&i.flow)));
    let alpha = blend(&s, eps);
    let rest = mul(binary(BinaryOp::Sub, real(1.0), alpha.clone()), real(eps));
    let carried = sum(inflows
        .iter()
        .map(|i| mul(positive(&i.flow), i.value.clone())));
    let values = sum(inflows.into_iter().map(|i| i.value));
    let numerator = binary(
        BinaryOp::Add,
        mul(alpha.clone(), carried),
        mul(rest.clone(), values),
    );
    let denominator = binary(BinaryOp::Add, mul(alpha, s), mul(rest, real(count)));
    binary(BinaryOp::Div, numerator, denominator)
}

/// The spec's `alpha = smooth(1, if s > eps then 1 else if s > 0 then (s/eps)^2*(3 -
/// 2*s/eps) else 0)` without its `if`: `y^2*(3 - 2*y)` with `y = min(max(s/eps, 0), 1)`,
/// the same values and continuously differentiable, with no relation to make events.
fn blend(s: &FlatExpr, eps: f64) -> FlatExpr {
    let ratio = binary(BinaryOp::Div, s.clone(), real(eps));
    let y = call(
        BuiltinCall::Min,
        call(BuiltinCall::Max, ratio, real(0.0)),
        real(1.0),
    );
    let square = binary(
        BinaryOp::Pow,
        y.clone(),
        FlatExpr::Literal(Literal::Integer(2)),
    );
    let slope = binary(BinaryOp::Sub, real(3.0), mul(real(2.0), y));
    mul(square, slope)
}

fn binary(op: BinaryOp, a: FlatExpr, b: FlatExpr) -> FlatExpr {
    FlatExpr::binary(op, a, b)
}

fn mul(a: FlatExpr, b: FlatExpr) -> FlatExpr {
    FlatExpr::binary(BinaryOp::Mul, a, b)
}

fn call(f: BuiltinCall, a: FlatExpr, b: FlatExpr) -> FlatExpr {
    FlatExpr::Builtin(f, vec![a, b])
}

fn sum(terms: impl Iterator<Item = FlatExpr>) -> FlatExpr {
    terms
        .reduce(|a, b| FlatExpr::binary(BinaryOp::Add, a, b))
        .unwrap_or(real(0.0))
}

fn real(x: f64) -> FlatExpr {
    FlatExpr::real(x)
}

/// The number a literal attribute holds (`-x` of a literal too).
fn literal(e: &FlatExpr) -> Option<f64> {
    match e {
        FlatExpr::Literal(Literal::Real(x)) => Some(*x),
        FlatExpr::Literal(Literal::Integer(i)) => Some(*i as f64),
        FlatExpr::Unary(UnaryOp::Minus, inner) => literal(inner).map(|x| -x),
        _ => None,
    }
}
