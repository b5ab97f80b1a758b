//! Stream connectors (spec 15): the stream variables of connection sets, `inStream` and
//! `actualStream`.
//!
//! A stream variable is carried by the one flow variable of its connector (checked here:
//! E0464). Inside connectors give no connection equation for a stream variable; each
//! outside one gets its mixing equation (spec 15.2, the end). `inStream(v)` becomes a flat
//! variable of its own, `inStream(v)`, defined once the connection sets are known by the
//! value of the set where `v` is an inside element ([`mixing`]): `v` itself when unconnected,
//! the other member when there is one, otherwise the spec's regularised mixing rule.
//! `actualStream(v)` is `if f > 0 then inStream(v) else v` (spec 15.3); multiplied by its
//! own flow `f` the product is continuous, so that `if` is taken under `noEvent`.
//!
//! Reads the instance tree, the flat variables and the connection sets; adds the
//! `inStream` variables and the stream equations to the flat model.

use std::collections::BTreeMap;

use crate::flat::{BuiltinCall, Connection, EquationKind, FlatExpr, VarId, Variability};
use crate::syntax::ast::{BinaryOp, FunctionArg, FunctionArgs, Span, UnaryOp};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;
use super::tree::{InstanceId, InstanceKind};

/// A rule of stream connectors (spec 15) or expandable connectors (spec 9.1.3) broken,
/// with its code.
#[derive(Clone, Debug, PartialEq)]
pub enum ConnectorFault {
    /// A connector with a stream variable and not exactly one scalar flow variable (E0464).
    FlowCount {
        connector: String,
        stream: String,
        flows: Vec<String>,
    },
    /// `inStream` or `actualStream` of something that is not a stream variable (E0465).
    NotAStream { operator: String, argument: String },
    /// A stream variable joined by `connect` to one that is not a stream variable (E0466).
    MixedSet { stream: String, other: String },
    /// An expandable connector that declares a flow variable itself (E0467).
    FlowInExpandable { connector: String, flow: String },
    /// An element of an expandable connector that it does not declare and that no
    /// `connect` adds (E0427).
    NotInExpandable { name: String },
}

impl ConnectorFault {
    pub fn code(&self) -> &'static str {
        match self {
            ConnectorFault::FlowCount { .. } => "E0464",
            ConnectorFault::NotAStream { .. } => "E0465",
            ConnectorFault::MixedSet { .. } => "E0466",
            ConnectorFault::FlowInExpandable { .. } => "E0467",
            ConnectorFault::NotInExpandable { .. } => "E0427",
        }
    }
}

/// The `inStream` variables made so far, by stream variable, in the order made, and the
/// scalar instance of each flat variable (filled on first use).
#[derive(Default)]
pub(crate) struct InStreams {
    pub(crate) of: BTreeMap<VarId, VarId>,
    pub(crate) made: Vec<(VarId, VarId)>,
    owner: BTreeMap<VarId, InstanceId>,
}

impl<'a> Instantiator<'a> {
    /// `inStream(x)` or `actualStream(x)`, elementwise over an array `x`.
    pub(crate) fn stream_operator(
        &mut self,
        name: &str,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let [FunctionArg::Expr(e)] = args.positional.as_slice() else {
            return self.not_a_stream(name, "arguments other than one variable", span);
        };
        if !args.named.is_empty() {
            return self.not_a_stream(name, "named arguments", span);
        }
        let argument = self.translate(e, scope, locals)?;
        let mut elements = Vec::with_capacity(argument.elements.len());
        for element in argument.elements {
            let v = match element {
                FlatExpr::Var(v)
                    if self.flat.model.variable(v).connection == Connection::Stream =>
                {
                    v
                }
                FlatExpr::Var(v) => {
                    let text = format!("`{}`", self.flat.model.variable(v).name);
                    return self.not_a_stream(name, &text, span);
                }
                _ => return self.not_a_stream(name, "an expression", span),
            };
            elements.push(if name == "inStream" {
                FlatExpr::Var(self.in_stream(v))
            } else {
                self.actual_stream(v)?
            });
        }
        Some(Shaped {
            dims: argument.dims,
            elements,
        })
    }

    fn not_a_stream<T>(&mut self, operator: &str, argument: &str, span: Span) -> Option<T> {
        let fault = ConnectorFault::NotAStream {
            operator: operator.to_string(),
            argument: argument.to_string(),
        };
        self.error(InstErrorKind::Connector { fault }, span);
        None
    }

    /// `if f > 0 then inStream(v) else v`, `f` the flow of `v`'s connector (spec 15.3).
    fn actual_stream(&mut self, v: VarId) -> Option<FlatExpr> {
        let flow = self.flow_of(v)?;
        let positive = FlatExpr::binary(BinaryOp::Gt, FlatExpr::Var(flow), FlatExpr::real(0.0));
        Some(FlatExpr::If {
            branches: vec![(positive, FlatExpr::Var(self.in_stream(v)))],
            otherwise: Box::new(FlatExpr::Var(v)),
        })
    }

    /// The flat variable standing for `inStream(v)`, made on first use.
    pub(crate) fn in_stream(&mut self, v: VarId) -> VarId {
        if let Some(&made) = self.wiring.streams.of.get(&v) {
            return made;
        }
        let mut variable = self.flat.model.variable(v).clone();
        variable.name = format!("inStream({})", variable.name);
        variable.variability = Variability::Continuous;
        variable.connection = Connection::Potential;
        variable.binding = None;
        variable.causality = None;
        variable.attributes.fixed = None;
        variable.attributes.state_select = None;
        variable.description = String::from("inflowing value of the stream (spec 15.2)");
        let made = self.flat.model.add_variable(variable);
        self.wiring.streams.of.insert(v, made);
        self.wiring.streams.made.push((v, made));
        made
    }

    /// The flow variable of the connector that holds stream variable `v`, if it has
    /// exactly one (E0464 is reported for the others by [`Self::check_stream_connectors`]).
    pub(crate) fn flow_of(&mut self, v: VarId) -> Option<VarId> {
        let connector = self.connector_of(v)?;
        match self.flows_of(connector).as_slice() {
            [(_, flow)] => Some(*flow),
            _ => None,
        }
    }

    pub(crate) fn connector_of(&mut self, v: VarId) -> Option<InstanceId> {
        if self.wiring.streams.owner.is_empty() {
            let owner = self.tree.var_of.iter().enumerate();
            let owner = owner.filter_map(|(k, x)| x.map(|x| (x, InstanceId(k as u32))));
            self.wiring.streams.owner = owner.collect();
        }
        let scalar = *self.wiring.streams.owner.get(&v)?;
        let mut at = self.instance(scalar).parent;
        while let Some(id) = at {
            if let InstanceKind::Composite {
                connector: true, ..
            } = self.instance(id).kind
            {
                return Some(id);
            }
            at = self.instance(id).parent;
        }
        None
    }

    pub(crate) fn flows_of(&self, connector: InstanceId) -> Vec<(String, VarId)> {
        self.leaves(connector, "")
            .into_iter()
            .filter(|(_, v)| self.flat.model.variable(*v).connection == Connection::Flow)
            .collect()
    }
}

impl<'a> Instantiator<'a> {
    /// Every `f * actualStream(v)` of the equations, `f` the flow of `v` (a factor of the
    /// product), gets its `if` under `noEvent`: the product is continuous where the flow
    /// changes sign, as spec 15.3 notes, so no event is needed there. A bare
    /// `actualStream(v)` keeps its event.
    pub(crate) fn quiet_actual_streams(&mut self) {
        let mut flow_of_made = BTreeMap::new();
        for (v, made) in self.wiring.streams.made.clone() {
            if let Some(flow) = self.flow_of(v) {
                flow_of_made.insert(made, (v, flow));
            }
        }
        if flow_of_made.is_empty() {
            return;
        }
        let rewrite = |e: &mut FlatExpr| quiet(e, &flow_of_made);
        for equation in &mut self.flat.model.equations {
            for_each_expr(&mut equation.kind, &rewrite);
        }
        for equation in &mut self.flat.model.initial_equations {
            for_each_expr(&mut equation.kind, &rewrite);
        }
    }
}

/// Applies `f` to every expression of an equation, nested equations included.
pub(crate) fn for_each_expr(kind: &mut EquationKind, f: &impl Fn(&mut FlatExpr)) {
    match kind {
        EquationKind::Equal(a, b) => {
            f(a);
            f(b);
        }
        EquationKind::If {
            branches,
            otherwise,
        } => {
            for (condition, equations) in branches {
                f(condition);
                equations
                    .iter_mut()
                    .for_each(|e| for_each_expr(&mut e.kind, f));
            }
            otherwise
                .iter_mut()
                .for_each(|e| for_each_expr(&mut e.kind, f));
        }
        EquationKind::When { branches } => {
            for (condition, equations) in branches {
                f(condition);
                equations
                    .iter_mut()
                    .for_each(|e| for_each_expr(&mut e.kind, f));
            }
        }
        EquationKind::Reinit(_, e) | EquationKind::Terminate(e) => f(e),
        EquationKind::Assert {
            condition, message, ..
        } => {
            f(condition);
            f(message);
        }
        EquationKind::FlowSum(_) => {}
    }
}

/// Rewrites `e` bottom-up: a product with a flow factor and the `actualStream` of that
/// flow's stream puts the latter under `noEvent`.
fn quiet(e: &mut FlatExpr, made: &BTreeMap<VarId, (VarId, VarId)>) {
    e.for_each_child_mut(|c| quiet(c, made));
    if let FlatExpr::Binary(BinaryOp::Mul | BinaryOp::ElemMul, a, b) = e {
        quiet_factor(a, b, made);
        quiet_factor(b, a, made);
    }
}

/// `stream` under `noEvent` when it is `actualStream(v)` and `factor` has `v`'s flow as a
/// factor.
fn quiet_factor(stream: &mut FlatExpr, factor: &FlatExpr, made: &BTreeMap<VarId, (VarId, VarId)>) {
    let Some(flow) = actual_stream_flow(stream, made) else {
        return;
    };
    if has_factor(factor, flow) {
        let inner = std::mem::replace(stream, FlatExpr::real(0.0));
        *stream = FlatExpr::Builtin(BuiltinCall::NoEvent, vec![inner]);
    }
}

/// The flow of `if f > 0 then inStream(v) else v` as `actualStream` writes it.
fn actual_stream_flow(e: &FlatExpr, made: &BTreeMap<VarId, (VarId, VarId)>) -> Option<VarId> {
    let FlatExpr::If {
        branches,
        otherwise,
    } = e
    else {
        return None;
    };
    let [(FlatExpr::Binary(BinaryOp::Gt, f, zero), FlatExpr::Var(aux))] = branches.as_slice()
    else {
        return None;
    };
    let (v, flow) = *made.get(aux)?;
    let matches = **f == FlatExpr::Var(flow)
        && **zero == FlatExpr::real(0.0)
        && **otherwise == FlatExpr::Var(v);
    matches.then_some(flow)
}

fn has_factor(e: &FlatExpr, flow: VarId) -> bool {
    match e {
        FlatExpr::Var(v) => *v == flow,
        FlatExpr::Unary(UnaryOp::Minus, a) => has_factor(a, flow),
        FlatExpr::Binary(BinaryOp::Mul | BinaryOp::ElemMul, a, b) => {
            has_factor(a, flow) || has_factor(b, flow)
        }
        _ => false,
    }
}
