//! Flat expressions into the expression graph: parameters and constants become their
//! values (computed here, in dependency order), built-in operators become graph nodes, and
//! relations inside `noEvent` are marked as not generating events. Tunable parameters (a
//! sweep's, see `tunable.rs`) are computed too but stay `Param` leaves, and the bindings of
//! the dependent ones are kept. Reads the flat model; writes only its own graph, value
//! table and kept bindings.

use petgraph::algo::toposort;
use petgraph::graph::DiGraph;

use super::error::{ParameterProblem, StructureError, StructureErrorKind as Kind};
use crate::flat::{
    BuiltinCall, FlatExpr, FlatModel, Literal, Origin, ScalarType, VarId, Variability,
};
use crate::symbolic::{Crossing, ExprGraph, ExprId, Fn1, Fn2, Node, Relation};
use crate::syntax::ast::{BinaryOp, UnaryOp};

pub struct ExprLowering<'m> {
    model: &'m FlatModel,
    graph: ExprGraph,
    values: Vec<Option<f64>>,
    /// Per flat variable: lowered as a `Param` leaf rather than its value.
    tunable: Vec<bool>,
    /// The tunable parameters whose binding reads another one, in dependency order.
    bindings: Vec<(VarId, ExprId)>,
    crossing: Crossing,
    /// The model's functions, made callable when a parameter binding first calls one.
    functions: std::cell::OnceCell<crate::flat::Functions>,
}

type Lowered = Result<ExprId, StructureError>;

impl<'m> ExprLowering<'m> {
    /// Lowering that keeps the parameters flagged in `tunable` as `Param` leaves.
    pub fn with_tunable(model: &'m FlatModel, tunable: Vec<bool>) -> ExprLowering<'m> {
        ExprLowering {
            model,
            graph: ExprGraph::new(),
            values: vec![None; model.variables.len()],
            tunable,
            bindings: Vec::new(),
            crossing: Crossing::Event,
            functions: std::cell::OnceCell::new(),
        }
    }

    pub fn model(&self) -> &'m FlatModel {
        self.model
    }

    pub fn graph(&mut self) -> &mut ExprGraph {
        &mut self.graph
    }

    pub fn into_graph(self) -> ExprGraph {
        self.graph
    }

    pub fn value(&self, v: VarId) -> Option<f64> {
        self.values[v.0 as usize]
    }

    pub fn values(&self) -> Vec<Option<f64>> {
        self.values.clone()
    }

    /// See [`ExprLowering::bindings`] (the field).
    pub fn tuned_bindings(&self) -> Vec<(VarId, ExprId)> {
        self.bindings.clone()
    }

    /// The value of a lowered expression that is fixed during a run: a constant, or one
    /// that calls functions or reads tunable parameters (evaluated at their current values).
    /// `None` if it reads anything time-varying.
    pub fn run_constant(
        &self,
        e: ExprId,
        name: &str,
        origin: &Origin,
    ) -> Result<Option<f64>, StructureError> {
        match self.graph.as_const(e) {
            Some(x) => Ok(Some(x)),
            None => self.constant_with_calls(e, name, origin),
        }
    }

    /// Computes every parameter and constant from its binding (or its start value), in
    /// dependency order.
    pub fn evaluate_parameters(&mut self) -> Result<(), StructureError> {
        for index in self.parameter_order()? {
            let var = &self.model.variables[index];
            if var.binding.is_none() && var.attributes.fixed == Some(false) {
                continue; // an unknown of the initialization (spec 8.6), see `lower`
            }
            if self.reads_initialized_parameter(index) {
                continue; // its binding is an equation of the initialization, see `lower`
            }
            let Some(expr) = var.binding.as_ref().or(var.attributes.start.as_ref()) else {
                continue; // reported by `lower` as a parameter without a value
            };
            let lowered = self.lower(expr, &var.origin)?;
            if self.tunable[index] && self.graph.is_tunable(lowered) {
                self.bindings.push((VarId(index as u32), lowered));
            }
            match self.run_constant(lowered, &var.name, &var.origin)? {
                Some(x) => self.values[index] = Some(x),
                None => {
                    return Err(parameter_error(
                        &var.name,
                        ParameterProblem::NotConstant,
                        &var.origin,
                    ));
                }
            }
        }
        Ok(())
    }

    /// Whether the binding of parameter `index` reads a parameter without a value yet: one
    /// with `fixed = false` or one bound to such (earlier in the dependency order).
    fn reads_initialized_parameter(&self, index: usize) -> bool {
        let vars = &self.model.variables;
        let mut read = Vec::new();
        if let Some(e) = &vars[index].binding {
            e.variables(&mut read);
        }
        read.iter().any(|v| {
            let var = &vars[v.0 as usize];
            var.variability == Variability::Parameter
                && var.ty != ScalarType::String
                && self.values[v.0 as usize].is_none()
        })
    }

    /// A binding that calls user functions with constant arguments (`A = area(d)`, `d` a
    /// parameter) or reads tunable parameters: the functions are run, the tunable
    /// parameters read at their values; `None` if it reads anything time-varying.
    fn constant_with_calls(
        &self,
        e: ExprId,
        name: &str,
        origin: &Origin,
    ) -> Result<Option<f64>, StructureError> {
        let dynamic = crate::symbolic::reachable(&self.graph, &[e])
            .into_iter()
            .any(|id| !self.graph.node(id).is_constant_operation());
        if dynamic {
            return Ok(None);
        }
        let functions = self
            .functions
            .get_or_init(|| crate::flat::Functions::new(self.model.functions.clone()));
        functions.clear_failure();
        let call = |f: u32, args: &[f64]| functions.call(f, args);
        let leaf = |n: &Node| match n {
            Node::Param(v) => self.values[v.0 as usize].unwrap_or(f64::NAN),
            _ => f64::NAN,
        };
        let x = crate::symbolic::eval_reference(&self.graph, e, &leaf, &call);
        match functions.failure() {
            None if x.is_finite() => Ok(Some(x)),
            None => Err(parameter_error(
                name,
                ParameterProblem::NotFinite(x),
                origin,
            )),
            Some(failed) => Err(parameter_error(
                name,
                ParameterProblem::CallFailed(Box::new(failed)),
                origin,
            )),
        }
    }

    /// Numeric parameters and constants, each after the ones its binding reads.
    fn parameter_order(&self) -> Result<Vec<usize>, StructureError> {
        let vars = &self.model.variables;
        let is_param = |i: usize| {
            matches!(
                vars[i].variability,
                Variability::Parameter | Variability::Constant
            ) && vars[i].ty != ScalarType::String
        };
        let mut deps = DiGraph::<usize, ()>::new();
        let nodes: Vec<_> = (0..vars.len()).map(|i| deps.add_node(i)).collect();
        for (i, var) in vars.iter().enumerate().filter(|(i, _)| is_param(*i)) {
            let mut read = Vec::new();
            if let Some(e) = var.binding.as_ref().or(var.attributes.start.as_ref()) {
                e.variables(&mut read);
            }
            for r in read {
                deps.add_edge(nodes[r.0 as usize], nodes[i], ());
            }
        }
        let order = toposort(&deps, None).map_err(|cycle| {
            let var = &vars[deps[cycle.node_id()]];
            parameter_error(&var.name, ParameterProblem::DependsOnItself, &var.origin)
        })?;
        Ok(order
            .into_iter()
            .map(|n| deps[n])
            .filter(|i| is_param(*i))
            .collect())
    }

    /// Lowers one expression. `origin` locates errors.
    pub fn lower(&mut self, e: &FlatExpr, origin: &Origin) -> Lowered {
        stacker::maybe_grow(64 * 1024, 1024 * 1024, || self.lower_inner(e, origin))
    }

    fn lower_inner(&mut self, e: &FlatExpr, origin: &Origin) -> Lowered {
        match e {
            FlatExpr::Literal(l) => self.literal(l, origin),
            FlatExpr::Var(v) => self.variable(*v, origin),
            FlatExpr::Time => Ok(self.graph.time()),
            FlatExpr::Unary(op, a) => {
                let a = self.lower(a, origin)?;
                Ok(match op {
                    UnaryOp::Minus | UnaryOp::ElemMinus => self.graph.neg(a),
                    UnaryOp::Plus | UnaryOp::ElemPlus => a,
                    UnaryOp::Not => self.graph.not(a),
                })
            }
            FlatExpr::Binary(op, a, b) => {
                let (a, b) = (self.lower(a, origin)?, self.lower(b, origin)?);
                Ok(self.binary(*op, a, b))
            }
            FlatExpr::If {
                branches,
                otherwise,
            } => {
                // A branch after a condition known now to hold is never lowered (an
                // external call there, `if useAutomaticSeed then automaticGlobalSeed()`).
                let mut live = Vec::new();
                for (c, v) in branches {
                    let c = self.lower(c, origin)?;
                    match self.graph.as_const(c) {
                        Some(x) if x != 0.0 => return self.lower_if(live, v, origin),
                        Some(_) => {}
                        None => live.push((c, v)),
                    }
                }
                self.lower_if(live, otherwise, origin)
            }
            FlatExpr::Builtin(b, args) => self.builtin(*b, args, origin),
            FlatExpr::Call(name, args) => self.call(name, args, origin),
        }
    }

    /// `if c1 then v1 elseif ... else otherwise` of lowered conditions.
    fn lower_if(
        &mut self,
        live: Vec<(ExprId, &FlatExpr)>,
        otherwise: &FlatExpr,
        origin: &Origin,
    ) -> Lowered {
        let mut result = self.lower(otherwise, origin)?;
        for (c, v) in live.into_iter().rev() {
            let v = self.lower(v, origin)?;
            result = self.graph.if_(c, v, result);
        }
        Ok(result)
    }

    fn literal(&mut self, l: &Literal, origin: &Origin) -> Lowered {
        let value = match l {
            Literal::Real(x) => *x,
            Literal::Integer(i) => *i as f64,
            Literal::Boolean(b) => f64::from(u8::from(*b)),
            Literal::Enum { index, .. } => f64::from(*index),
            Literal::String(_) => {
                return Err(StructureError::new(
                    Kind::StringInEquation {
                        name: "a string literal".into(),
                    },
                    origin.clone(),
                ));
            }
        };
        Ok(self.graph.constant(value))
    }

    fn variable(&mut self, v: VarId, origin: &Origin) -> Lowered {
        if self.tunable[v.0 as usize] && self.values[v.0 as usize].is_some() {
            return Ok(self.graph.param(v));
        }
        if let Some(x) = self.values[v.0 as usize] {
            return Ok(self.graph.constant(x));
        }
        let var = self.model.variable(v);
        if var.ty == ScalarType::String {
            let name = var.name.clone();
            return Err(StructureError::new(
                Kind::StringInEquation { name },
                origin.clone(),
            ));
        }
        let free = var.binding.is_none() && var.attributes.fixed == Some(false);
        // Bound to a `fixed = false` parameter: an unknown of the initialization too.
        let free = free || var.variability == Variability::Parameter && var.binding.is_some();
        if matches!(
            var.variability,
            Variability::Parameter | Variability::Constant
        ) && !free
        {
            return Err(parameter_error(
                &var.name,
                ParameterProblem::NoValue,
                origin,
            ));
        }
        Ok(self.graph.var(v))
    }

    fn binary(&mut self, op: BinaryOp, a: ExprId, b: ExprId) -> ExprId {
        let g = &mut self.graph;
        let c = self.crossing;
        match op {
            BinaryOp::Add | BinaryOp::ElemAdd => g.add(a, b),
            BinaryOp::Sub | BinaryOp::ElemSub => g.sub(a, b),
            BinaryOp::Mul | BinaryOp::ElemMul => g.mul(a, b),
            BinaryOp::Div | BinaryOp::ElemDiv => g.div(a, b),
            BinaryOp::Pow | BinaryOp::ElemPow => g.pow(a, b),
            BinaryOp::Lt => g.compare(Relation::Lt, c, a, b),
            BinaryOp::Le => g.compare(Relation::Le, c, a, b),
            BinaryOp::Gt => g.compare(Relation::Gt, c, a, b),
            BinaryOp::Ge => g.compare(Relation::Ge, c, a, b),
            BinaryOp::Eq => g.compare(Relation::Eq, c, a, b),
            BinaryOp::Ne => g.compare(Relation::Ne, c, a, b),
            BinaryOp::And => g.and(a, b),
            BinaryOp::Or => g.or(a, b),
        }
    }

    fn call(&mut self, name: &str, args: &[FlatExpr], origin: &Origin) -> Lowered {
        let index = self.model.functions.iter().position(|f| f.name == name);
        let Some(index) = index else {
            return Err(unsupported(&format!("a call of `{name}`"), origin));
        };
        if let Some(x) = self.literal_call(index, args) {
            return Ok(self.graph.constant(x));
        }
        if is_external(&self.model.functions[index].definition) {
            let what = format!(
                "a call of the external function `{name}`: hydrosim never runs external code; write the function in Modelica"
            );
            return Err(unsupported(&what, origin));
        }
        let mut lowered = Vec::new();
        for a in args {
            lowered.push(self.lower(a, origin)?);
        }
        let defs = &self.model.functions;
        match crate::symbolic::inline_call(&mut self.graph, defs, index as u32, &lowered) {
            Some(inlined) => Ok(inlined),
            None => Ok(self.graph.intern(Node::Call(index as u32, lowered))),
        }
    }

    /// A call whose arguments are literals, one a String (the run time passes numbers
    /// only): its value now, `automaticLocalSeed("UniformNoise.uniformNoise1")`.
    fn literal_call(&self, index: usize, args: &[FlatExpr]) -> Option<f64> {
        use crate::eval::{ScopeId, Value};
        if !args
            .iter()
            .any(|a| matches!(a, FlatExpr::Literal(Literal::String(_))))
        {
            return None;
        }
        let value = |a: &FlatExpr| match a {
            FlatExpr::Literal(Literal::String(s)) => Some(Value::String(s.clone())),
            FlatExpr::Literal(Literal::Real(x)) => Some(Value::Real(*x)),
            FlatExpr::Literal(Literal::Integer(i)) => Some(Value::Integer(*i)),
            FlatExpr::Literal(Literal::Boolean(b)) => Some(Value::Boolean(*b)),
            _ => None,
        };
        let values = args.iter().map(value).collect::<Option<Vec<_>>>()?;
        let functions = crate::flat::Functions::new(self.model.functions.clone());
        let def = &self.model.functions[index].definition;
        let scope = ScopeId(index as u32);
        let out = crate::eval::call_function(def, scope, values, Vec::new(), &functions).ok()?;
        match out.into_iter().next()? {
            Value::Real(x) => Some(x),
            Value::Integer(i) => Some(i as f64),
            Value::Boolean(b) => Some(f64::from(u8::from(b))),
            _ => None,
        }
    }

    fn builtin(&mut self, b: BuiltinCall, args: &[FlatExpr], origin: &Origin) -> Lowered {
        use BuiltinCall as B;
        match (b, args) {
            (B::Der, [FlatExpr::Var(v)]) => Ok(self.graph.der(*v)),
            (B::Der, [_]) => Err(StructureError::new(
                Kind::Derivative {
                    reason: "der() of an expression: write der() of each variable".into(),
                },
                origin.clone(),
            )),
            (B::Pre, [FlatExpr::Var(v)]) => Ok(self.graph.intern(Node::Pre(*v))),
            (B::Edge, [FlatExpr::Var(v)]) => {
                let (now, before) = (self.graph.var(*v), self.graph.intern(Node::Pre(*v)));
                let not_before = self.graph.not(before);
                Ok(self.graph.and(now, not_before))
            }
            (B::Change, [FlatExpr::Var(v)]) => {
                let (now, before) = (self.graph.var(*v), self.graph.intern(Node::Pre(*v)));
                Ok(self
                    .graph
                    .compare(Relation::Ne, Crossing::NoEvent, now, before))
            }
            (B::Initial, []) => Ok(self.graph.intern(Node::Initial)),
            (B::Terminal, []) => Ok(self.graph.intern(Node::Terminal)),
            (B::NoEvent, [a]) => {
                let saved = std::mem::replace(&mut self.crossing, Crossing::NoEvent);
                let result = self.lower(a, origin);
                self.crossing = saved;
                result
            }
            (B::Smooth, [_, a]) | (B::Homotopy, [a, _]) => self.lower(a, origin),
            // An enumeration value is lowered as its ordinal already.
            (B::Ordinal, [a]) => self.lower(a, origin),
            _ => self.numeric_builtin(b, args, origin),
        }
    }

    fn numeric_builtin(&mut self, b: BuiltinCall, args: &[FlatExpr], origin: &Origin) -> Lowered {
        use BuiltinCall as B;
        let mut lowered = Vec::with_capacity(args.len());
        for a in args {
            lowered.push(self.lower(a, origin)?);
        }
        let g = &mut self.graph;
        Ok(match (b, lowered.as_slice()) {
            (B::Sample, [a, b]) => g.intern(Node::Sample(*a, *b)),
            (B::Delay, [e, t]) => g.intern(Node::Delay(*e, *t, *t)),
            (B::Delay, [e, t, max]) => g.intern(Node::Delay(*e, *t, *max)),
            (B::SemiLinear, [x, kp, km]) => {
                let zero = g.constant(0.0);
                let positive = g.compare(Relation::Ge, self.crossing, *x, zero);
                let (up, down) = (g.mul(*kp, *x), g.mul(*km, *x));
                g.if_(positive, up, down)
            }
            (_, [a]) if Fn1::of_builtin(b).is_some() => {
                g.fn1(Fn1::of_builtin(b).unwrap_or(Fn1::Abs), *a)
            }
            (_, [a, c]) if Fn2::of_builtin(b).is_some() => {
                g.fn2(Fn2::of_builtin(b).unwrap_or(Fn2::Min), *a, *c)
            }
            _ => {
                let what = format!("{}() with {} argument(s)", b.name(), args.len());
                return Err(unsupported(&what, origin));
            }
        })
    }
}

fn parameter_error(name: &str, problem: ParameterProblem, origin: &Origin) -> StructureError {
    StructureError::new(
        Kind::ParameterValue {
            name: name.to_string(),
            problem,
        },
        origin.clone(),
    )
}

fn unsupported(what: &str, origin: &Origin) -> StructureError {
    StructureError::new(
        Kind::Unsupported {
            construct: what.to_string(),
        },
        origin.clone(),
    )
}

/// Whether a function's body is an `external` clause (other than the MSL's table functions,
/// which run natively).
fn is_external(def: &crate::syntax::ast::ClassDef) -> bool {
    use crate::syntax::ast::ClassBody;
    match &def.body {
        ClassBody::Long { composition, .. } | ClassBody::Extends { composition, .. } => {
            let native = |e: &crate::syntax::ast::External| {
                crate::eval::tables::external::runs_natively(e)
                    || crate::eval::random::runs_natively(e)
            };
            composition.external.as_ref().is_some_and(|e| !native(e))
        }
        _ => false,
    }
}
