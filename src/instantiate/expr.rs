//! AST expressions -> flat expressions, in the scope of one instance: names become
//! variables, loop indices become numbers, arrays are expanded element by element.
//!
//! Reads the instance tree and the flat variables emitted for it; produces [`Shaped`]
//! expressions (a scalar, or an array of scalars with its dimensions).

use crate::flat::{BuiltinCall, FlatExpr, Literal};
use crate::syntax::ast::{
    BinaryOp, CallTarget, Expr, ExprKind, ForIndex, FunctionArg, FunctionArgs, Span,
};

use super::Instantiator;
use super::array_functions::ARRAY_FUNCTIONS;
use super::error::InstErrorKind;
use super::modifier::Scope;
use crate::library::ClassId;

/// Values of `for` indices in scope, innermost last.
#[derive(Clone, Debug, Default)]
pub struct Locals {
    pub indices: Vec<(String, i64)>,
    /// Variables of a function body being inlined for operator records (spec 14).
    pub values: Vec<(String, super::operator_records::Value)>,
    /// How many inlined calls enclose these locals.
    pub depth: usize,
}

impl Locals {
    pub fn get(&self, name: &str) -> Option<i64> {
        self.indices
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }

    pub fn with(&self, name: &str, value: i64) -> Locals {
        let mut indices = self.indices.clone();
        indices.push((name.to_string(), value));
        Locals {
            indices,
            ..self.clone()
        }
    }
}

/// A scalar (`dims` empty) or an array of scalars, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Shaped {
    pub dims: Vec<usize>,
    pub elements: Vec<FlatExpr>,
}

impl Shaped {
    pub fn scalar(e: FlatExpr) -> Shaped {
        Shaped {
            dims: Vec::new(),
            elements: vec![e],
        }
    }

    pub fn into_scalar(mut self) -> Option<FlatExpr> {
        if self.dims.is_empty() {
            self.elements.pop()
        } else {
            None
        }
    }

    pub(crate) fn shape_text(&self) -> String {
        if self.dims.is_empty() {
            return "a scalar".into();
        }
        let dims: Vec<String> = self.dims.iter().map(usize::to_string).collect();
        format!("an array [{}]", dims.join(", "))
    }
}

impl<'a> Instantiator<'a> {
    /// Translates an expression; errors are recorded and give `None`.
    pub(crate) fn translate(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Shaped> {
        if let Some(lowered) = self.operator_scalar(e, scope, locals) {
            return lowered;
        }
        let scalar = |x: FlatExpr| Some(Shaped::scalar(x));
        match &e.kind {
            ExprKind::Integer(text) => match text.parse::<i64>() {
                Ok(i) => scalar(FlatExpr::Literal(Literal::Integer(i))),
                Err(_) => self.not_here(&format!("the integer literal {text} (too large)"), e.span),
            },
            ExprKind::Real(text) => scalar(FlatExpr::real(text.parse::<f64>().unwrap_or(f64::NAN))),
            ExprKind::String(s) => scalar(FlatExpr::Literal(Literal::String(s.raw.clone()))),
            ExprKind::Bool(b) => scalar(FlatExpr::Literal(Literal::Boolean(*b))),
            ExprKind::Ref(r) => self.reference(r, scope, locals),
            ExprKind::Call { function, .. } if self.is_conversion(function, "String", scope) => {
                self.string_conversion(e, scope, locals)
            }
            ExprKind::Call { function, args } => self.call(function, args, scope, locals, e.span),
            ExprKind::Unary { op, operand } => {
                let inner = self.translate(operand, scope, locals)?;
                Some(map(inner, |x| FlatExpr::Unary(*op, Box::new(x))))
            }
            ExprKind::Binary { op, lhs, rhs } => {
                let l = self.translate(lhs, scope, locals)?;
                let r = self.translate(rhs, scope, locals)?;
                self.binary(*op, l, r, e.span)
            }
            ExprKind::If {
                branches,
                otherwise,
            } => self.if_expression(branches, otherwise, scope, locals),
            ExprKind::Array(items) => self.array(items, scope, locals, e.span),
            ExprKind::Matrix(rows) => self.matrix(rows, scope, locals, e.span),
            ExprKind::Range { .. } => self.range(e, scope, locals),
            // `{e for i in r, j in s}` is `{{e for i in r} for j in s}` (spec 10.4.2.1):
            // the last index outermost.
            ExprKind::ArrayComprehension { body, indices } => {
                let outermost_first: Vec<&'a ForIndex> = indices.iter().rev().collect();
                self.comprehension(body, &outermost_first, scope, locals, e.span)
            }
            ExprKind::Tuple(_) | ExprKind::Index { .. } | ExprKind::End => {
                self.not_here(construct_name(&e.kind), e.span)
            }
        }
    }

    /// A translated expression that must be a scalar.
    pub(crate) fn translate_scalar(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<FlatExpr> {
        let shaped = self.translate(e, scope, locals)?;
        let text = shaped.shape_text();
        match shaped.into_scalar() {
            Some(x) => Some(x),
            None => {
                let kind = InstErrorKind::ShapeMismatch {
                    what: "this expression".into(),
                    left: "a scalar".into(),
                    right: text,
                };
                self.error(kind, e.span);
                None
            }
        }
    }

    pub(crate) fn not_here<T>(&mut self, construct: &str, span: Span) -> Option<T> {
        self.unsupported(construct, span);
        None
    }

    fn binary(&mut self, op: BinaryOp, l: Shaped, r: Shaped, span: Span) -> Option<Shaped> {
        if let Some(folded) = super::conversions::fold_strings(op, &l, &r) {
            return Some(folded);
        }
        let same_shape = l.dims == r.dims;
        let elementwise = is_elementwise(op) || matches!(op, BinaryOp::Add | BinaryOp::Sub);
        if same_shape && (l.dims.is_empty() || elementwise) {
            let elements = l
                .elements
                .into_iter()
                .zip(r.elements)
                .map(|(a, b)| FlatExpr::binary(op, a, b))
                .collect();
            return Some(Shaped {
                dims: l.dims,
                elements,
            });
        }
        if l.dims.is_empty() && is_broadcast(op, true) {
            let x = l.elements[0].clone();
            return Some(map(r, |b| FlatExpr::binary(op, x.clone(), b)));
        }
        if r.dims.is_empty() && is_broadcast(op, false) {
            let y = r.elements[0].clone();
            return Some(map(l, |a| FlatExpr::binary(op, a, y.clone())));
        }
        if op == BinaryOp::Mul && !l.dims.is_empty() && !r.dims.is_empty() {
            return self.product(l, r, span);
        }
        if op == BinaryOp::Pow && l.dims.len() == 2 && r.dims.is_empty() {
            return self.matrix_power(l, &r.elements[0], span);
        }
        let kind = InstErrorKind::ShapeMismatch {
            what: format!("the operands of `{}`", op.symbol()),
            left: l.shape_text(),
            right: r.shape_text(),
        };
        self.error(kind, span);
        None
    }

    fn array(
        &mut self,
        items: &'a [Expr],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let parts: Vec<Shaped> = items
            .iter()
            .map(|i| self.translate(i, scope, locals))
            .collect::<Option<_>>()?;
        let inner = parts.first().map(|p| p.dims.clone()).unwrap_or_default();
        if parts.iter().any(|p| p.dims != inner) {
            let kind = InstErrorKind::ShapeMismatch {
                what: "the elements of this array".into(),
                left: parts[0].shape_text(),
                right: parts.iter().find(|p| p.dims != inner).unwrap().shape_text(),
            };
            self.error(kind, span);
            return None;
        }
        let dims = [vec![parts.len()], inner].concat();
        Some(Shaped {
            dims,
            elements: parts.into_iter().flat_map(|p| p.elements).collect(),
        })
    }

    fn call(
        &mut self,
        target: &'a CallTarget,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        if let Some(indices) = &args.comprehension {
            return self.reduction(target, args, indices, scope, locals, span);
        }
        let name = match target {
            CallTarget::Der => "der".to_string(),
            CallTarget::Initial => "initial".to_string(),
            CallTarget::Pure => return self.pure_call(args, scope, locals, span),
            CallTarget::Ref(r) => r
                .parts
                .iter()
                .map(|p| p.ident.name.as_str())
                .collect::<Vec<_>>()
                .join("."),
        };
        if let CallTarget::Ref(r) = target
            && let Some(op) = super::overconstrained::operator(r)
        {
            return self.connections_query(op, args, scope, locals, span);
        }
        if name == "homotopy" {
            return self.homotopy(args, scope, locals, span);
        }
        if name == "getInstanceName" && args.positional.is_empty() && args.named.is_empty() {
            return Some(Shaped::scalar(self.instance_name(scope.instance)));
        }
        if name == "cardinality" {
            return self.cardinality_call(args, scope, locals, span);
        }
        if name == "inStream" || name == "actualStream" {
            return self.stream_operator(&name, args, scope, locals, span);
        }
        if ARRAY_FUNCTIONS.contains(&name.as_str()) {
            return self.array_function(&name, args, scope, locals, span);
        }
        if BuiltinCall::from_name(&name).is_none()
            && let Some(call) =
                self.record_argument_call(target, &name, args, scope, locals, span, false)
        {
            return call;
        }
        let arguments = self.arguments(args, scope, locals, span)?;
        if BuiltinCall::from_name(&name).is_none() && !matches!(name.as_str(), "sum" | "product") {
            return self.user_call(target, &name, arguments, scope, span, false);
        }
        let positional = self.builtin_arguments(&name, arguments, span)?;
        if self.is_conversion(target, "Integer", scope) {
            return self.integer_conversion(positional, span);
        }
        match name.as_str() {
            "sum" | "product" => return self.reduce(&name, positional, span),
            "min" | "max" if positional.len() == 1 => return self.reduce(&name, positional, span),
            _ => {}
        }
        match BuiltinCall::from_name(&name) {
            Some(builtin) => self.builtin(builtin, positional, span),
            None => None,
        }
    }

    /// `sum(e for i in r)`, also `product`, `min`, `max` (spec 10.3.4.1): the reduction of
    /// the vector of `e` over the indices.
    fn reduction(
        &mut self,
        target: &'a CallTarget,
        args: &'a FunctionArgs,
        indices: &'a [ForIndex],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let name = match target {
            CallTarget::Ref(r) if r.parts.len() == 1 => r.parts[0].ident.name.as_str(),
            _ => "",
        };
        let body = match args.positional.as_slice() {
            [FunctionArg::Expr(body)] if matches!(name, "sum" | "product" | "min" | "max") => body,
            _ => return self.not_here("reductions other than sum, product, min, max", span),
        };
        let indices: Vec<&'a ForIndex> = indices.iter().collect();
        let values = self.comprehension(body, &indices, scope, locals, span)?;
        if values.dims.len() != indices.len() {
            return self.not_here("reductions of array-valued expressions", span);
        }
        let flat = Shaped {
            dims: vec![values.elements.len()],
            elements: values.elements,
        };
        self.reduce(name, vec![flat], span)
    }

    /// The values of `body` for every value of the indices, the first index outermost:
    /// an array of one more dimension per index.
    pub(crate) fn comprehension(
        &mut self,
        body: &'a Expr,
        indices: &[&'a ForIndex],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let Some((first, rest)) = indices.split_first() else {
            return self.translate(body, scope, locals);
        };
        let Some(range) = &first.range else {
            return self.not_here("iterators without `in` (range deduced from use)", span);
        };
        self.range_within_limit(range, scope, locals)?;
        let values = self.integer_values(range, scope, locals)?;
        let mut parts = Vec::new();
        for v in values {
            let inner = locals.with(&first.name.name, v);
            parts.push(self.comprehension(body, rest, scope, &inner, span)?);
        }
        let inner_dims = parts.first().map(|p| p.dims.clone()).unwrap_or_default();
        if parts.iter().any(|p| p.dims != inner_dims) {
            return self.not_here("comprehensions whose elements differ in size", span);
        }
        let dims = [vec![parts.len()], inner_dims].concat();
        self.within_size_limit(&dims, "this array comprehension", span)?;
        Some(Shaped {
            dims,
            elements: parts.into_iter().flat_map(|p| p.elements).collect(),
        })
    }

    pub(crate) fn positional(
        &mut self,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Vec<Shaped>> {
        let _ = span;
        let mut out = Vec::new();
        for a in &args.positional {
            match a {
                FunctionArg::Expr(e) => out.push(self.translate(e, scope, locals)?),
                FunctionArg::Partial { span, .. } => {
                    return self.not_here("function partial application", *span);
                }
            }
        }
        Some(out)
    }

    /// Built-ins apply element-wise to one array argument (`sin(x)`, `der(x)`); otherwise
    /// all arguments must be scalars.
    fn builtin(&mut self, builtin: BuiltinCall, args: Vec<Shaped>, span: Span) -> Option<Shaped> {
        if let [one] = args.as_slice()
            && !one.dims.is_empty()
        {
            return Some(map(one.clone(), |x| FlatExpr::Builtin(builtin, vec![x])));
        }
        let scalars = self.all_scalars(args, builtin.name(), span)?;
        Some(Shaped::scalar(FlatExpr::Builtin(builtin, scalars)))
    }

    /// `sum(x)`, `product(x)`, `min(x)` and `max(x)` of one array (of a scalar: itself).
    fn reduce(&mut self, name: &str, mut args: Vec<Shaped>, span: Span) -> Option<Shaped> {
        if args.len() != 1 {
            return self.not_here(&format!("`{name}` with other than one argument"), span);
        }
        let array = args.pop()?;
        let fold = |a: FlatExpr, b: FlatExpr| match name {
            "sum" => FlatExpr::binary(BinaryOp::Add, a, b),
            "product" => FlatExpr::binary(BinaryOp::Mul, a, b),
            "min" => FlatExpr::Builtin(BuiltinCall::Min, vec![a, b]),
            _ => FlatExpr::Builtin(BuiltinCall::Max, vec![a, b]),
        };
        let folded = array.elements.into_iter().reduce(fold);
        match (folded, name) {
            (Some(x), _) => Some(Shaped::scalar(x)),
            (None, "sum") => Some(Shaped::scalar(FlatExpr::real(0.0))),
            (None, "product") => Some(Shaped::scalar(FlatExpr::real(1.0))),
            (None, _) => {
                let kind = InstErrorKind::ShapeMismatch {
                    what: format!("the argument of `{name}`"),
                    left: "an empty array".into(),
                    right: "at least one element".into(),
                };
                self.error(kind, span);
                None
            }
        }
    }

    pub(crate) fn all_scalars(
        &mut self,
        args: Vec<Shaped>,
        function: &str,
        span: Span,
    ) -> Option<Vec<FlatExpr>> {
        let mut out = Vec::new();
        for a in args {
            let text = a.shape_text();
            match a.into_scalar() {
                Some(x) => out.push(x),
                None => {
                    let what = format!("an argument of `{function}`");
                    self.error(
                        InstErrorKind::ShapeMismatch {
                            what,
                            left: "a scalar".into(),
                            right: text,
                        },
                        span,
                    );
                    return None;
                }
            }
        }
        Some(out)
    }

    fn pure_call(
        &mut self,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        match args.positional.as_slice() {
            [FunctionArg::Expr(e)] => self.translate(e, scope, locals),
            _ => self.not_here("`pure` with other than one argument", span),
        }
    }

    /// `homotopy(actual = a, simplified = s)` is `a` for simulation.
    fn homotopy(
        &mut self,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let named = args
            .named
            .iter()
            .find(|n| n.name.name == "actual")
            .map(|n| &n.value);
        match (args.positional.first(), named) {
            (Some(FunctionArg::Expr(e)), _) | (None, Some(FunctionArg::Expr(e))) => {
                self.translate(e, scope, locals)
            }
            _ => self.not_here("this form of `homotopy`", span),
        }
    }
}

impl<'a> Instantiator<'a> {
    /// A call of a user function: looked up as a class from where the call is written; kept
    /// as a call by full name, with scalar arguments. A function returning a record is
    /// called so only for one of its fields (`record_field`, see `record_values`).
    pub(crate) fn user_call(
        &mut self,
        target: &CallTarget,
        name: &str,
        args: super::named_args::Arguments,
        scope: Scope,
        span: Span,
        record_field: bool,
    ) -> Option<Shaped> {
        let CallTarget::Ref(r) = target else {
            return None;
        };
        let dotted = r.as_name(r.parts.len());
        let class = match self.function_through_component(scope.instance, r) {
            Some(Ok(c)) => c,
            Some(Err(kind)) => {
                self.error(kind, r.span);
                return None;
            }
            None => match self.class_in_scope(scope.instance, scope.class, &dotted) {
                Some(super::lookup::TypeRef::Class(c)) => c,
                _ => {
                    self.unknown_name(name, Some(scope.class), r.span);
                    return None;
                }
            },
        };
        if scope
            .instance
            .is_some_and(|i| self.override_modifier(i, &dotted).is_some())
        {
            let what = format!("calling `{name}`, a function redeclared with a modification");
            self.unsupported(&what, span);
            return None;
        }
        let before = self.enter_call_package(scope, r, class);
        let call = self.call_of_class(class, name, args, span, record_field);
        self.call_package.set(before);
        call
    }

    /// [`Self::user_call`] of the function class it found.
    fn call_of_class(
        &mut self,
        class: ClassId,
        name: &str,
        args: super::named_args::Arguments,
        span: Span,
        record_field: bool,
    ) -> Option<Shaped> {
        let is_function = self
            .library
            .def(class)
            .is_some_and(|d| matches!(d.kind, crate::syntax::ast::ClassKind::Function { .. }));
        if !is_function {
            self.unsupported(&format!("calling `{name}`, which is not a function"), span);
            return None;
        }
        if !record_field && let Some(record) = self.output_record(class) {
            return self.record_as_scalar(record, span);
        }
        if !self.check_callable(class, name, span) {
            return None;
        }
        let definition = self.with_plain_types(class, self.self_contained_function(class)?);
        let (definition, args) = self.positional_arguments(name, definition, args, span)?;
        if let Some(builtin) = super::call_args::builtin_wrapper(&definition) {
            return self.builtin(builtin, args, span);
        }
        let definition = self.with_package_constants(class, definition);
        self.fitted_call(class, name, definition, args, span)
    }
}

fn map(s: Shaped, f: impl Fn(FlatExpr) -> FlatExpr) -> Shaped {
    Shaped {
        dims: s.dims,
        elements: s.elements.into_iter().map(f).collect(),
    }
}

fn is_elementwise(op: BinaryOp) -> bool {
    matches!(
        op,
        BinaryOp::ElemAdd
            | BinaryOp::ElemSub
            | BinaryOp::ElemMul
            | BinaryOp::ElemDiv
            | BinaryOp::ElemPow
    )
}

/// Whether `scalar op array` (scalar on the left) or `array op scalar` is element-wise.
fn is_broadcast(op: BinaryOp, scalar_left: bool) -> bool {
    is_elementwise(op) || op == BinaryOp::Mul || (!scalar_left && op == BinaryOp::Div)
}

fn construct_name(kind: &ExprKind) -> &'static str {
    match kind {
        ExprKind::Tuple(_) => "a tuple outside a multi-output call",
        ExprKind::Index { .. } => "subscripts on a parenthesised expression",
        _ => "`end` outside a subscript",
    }
}
