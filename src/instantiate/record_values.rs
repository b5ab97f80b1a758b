//! Record values other than a record component (spec 12.6, 10.4): a record constructor
//! call, a call of a function whose output is a record, and an if-expression of records,
//! read one scalar field at a time. A function call becomes one run-time call per scalar
//! field, each a flat function that keeps that field of the output (`pkg.f:b:c` for
//! `f(...).b.c`); an if-expression becomes one if-expression per field.
//!
//! Reads the instance tree, the record and function classes and the expressions; adds
//! flat functions; keeps the record values of bindings lowered through inlined functions
//! (`FlatRoom::record_cache`, one lowering for all their fields); records errors.

use crate::flat::{FlatExpr, FlatFunction};
use crate::library::ClassId;
use crate::syntax::ast::{
    CallTarget, Causality, ClassKind, ComponentRef, ElementKind, Expr, ExprKind, FunctionArg,
    FunctionArgs, Span,
};

use super::Instantiator;
use super::expr::Locals;
use super::lookup::{TypeRef, elements};
use super::modifier::{ModValue, Scope};
use super::records::Fields;

impl<'a> Instantiator<'a> {
    /// Field `path` of the record expression `e` (not a plain component reference, which
    /// [`Self::field_value`] reads from the instance tree).
    pub(crate) fn field_of_expression(
        &mut self,
        e: &'a Expr,
        path: &[String],
        scope: Scope,
        locals: &Locals,
    ) -> Option<FlatExpr> {
        if !path.is_empty()
            && let Some(lowered) = self.shared_operator_fields(e, scope, locals)
        {
            return lowered.and_then(|f| self.pick_field(f, path, e.span));
        }
        match &e.kind {
            ExprKind::Ref(_) if path.is_empty() => self.translate_scalar(e, scope, locals),
            ExprKind::Ref(_) => {
                let mut m = ModValue::new(e, scope);
                m.field = path.to_vec();
                self.field_value(&m)
            }
            ExprKind::If {
                branches,
                otherwise,
            } => {
                let mut flat = Vec::new();
                for (c, v) in branches {
                    let c = self.translate_scalar(c, scope, locals)?;
                    flat.push((c, self.field_of_expression(v, path, scope, locals)?));
                }
                let otherwise = self.field_of_expression(otherwise, path, scope, locals)?;
                Some(FlatExpr::If {
                    branches: flat,
                    otherwise: Box::new(otherwise),
                })
            }
            ExprKind::Call {
                function: CallTarget::Ref(r),
                args,
            } if !path.is_empty() => match self.record_class(scope, r) {
                Some(class) => self.constructor_field(class, args, path, scope, locals, e.span),
                None => self.function_field(e, r, path, scope, locals),
            },
            _ if path.is_empty() => self.translate_scalar(e, scope, locals),
            _ => {
                let what = "a record value that is not a record component, a record \
                            constructor call, a function call or an if-expression of records";
                self.unsupported(what, e.span);
                None
            }
        }
    }

    /// [`Self::operator_fields`] of a binding's value, lowered once for all its fields: a
    /// record bound to a call of a big record function (Spice3's `c2 =
    /// mos2CalcCalcTempDependenciesRevised(p, m, c1, m_type)`) was inlined again for each of
    /// its fields. Values under iterators or inside an inlined body are not shared.
    fn shared_operator_fields(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Fields>> {
        let plain = locals.indices.is_empty() && locals.values.is_empty() && locals.depth == 0;
        if !plain {
            return self.operator_fields(e, scope, locals);
        }
        let key = (e as *const Expr as usize, scope.instance, scope.class);
        if let Some(known) = self.flat.record_cache.get(&key) {
            return known.clone();
        }
        let lowered = self.operator_fields(e, scope, locals);
        self.flat.record_cache.insert(key, lowered.clone());
        lowered
    }

    /// Field `path` of `R(...)`: the argument for its first name (or the field's default),
    /// the rest of the path read from it.
    fn constructor_field(
        &mut self,
        class: ClassId,
        args: &'a FunctionArgs,
        path: &[String],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<FlatExpr> {
        let fields = self.record_fields(class);
        let Some(k) = fields.iter().position(|(n, _)| *n == path[0]) else {
            return self.no_such_field(&self.library.full_name(class), &path[0], span);
        };
        let named = args
            .named
            .iter()
            .find(|n| n.name.name == path[0])
            .map(|n| &n.value);
        match (
            args.positional.get(k).or(named),
            super::records::default_of(fields[k].1),
        ) {
            (Some(FunctionArg::Expr(e)), _) => {
                self.field_of_expression(e, &path[1..], scope, locals)
            }
            (None, Some(d)) => {
                let own = Scope {
                    instance: None,
                    class,
                };
                self.field_of_expression(d, &path[1..], own, locals)
            }
            _ => {
                let what = format!(
                    "`{}` with no value for field `{}`",
                    self.library.full_name(class),
                    path[0]
                );
                self.unsupported(&what, span);
                None
            }
        }
    }

    fn no_such_field<T>(&mut self, record: &str, field: &str, span: Span) -> Option<T> {
        let kind = super::InstErrorKind::UnknownName {
            name: format!("{record}.{field}"),
            suggestions: Vec::new(),
        };
        self.error(kind, span);
        None
    }

    /// Field `path` of a function call's record output: the call translated as usual,
    /// then pointed at a flat function that keeps that field.
    fn function_field(
        &mut self,
        call: &'a Expr,
        r: &ComponentRef,
        path: &[String],
        scope: Scope,
        locals: &Locals,
    ) -> Option<FlatExpr> {
        let ExprKind::Call { function, args } = &call.kind else {
            return None;
        };
        let name = r.as_name(r.parts.len()).dotted();
        let shaped = match self
            .record_argument_call(function, &name, args, scope, locals, call.span, true)
        {
            Some(call) => call?,
            None => {
                let arguments = self.arguments(args, scope, locals, call.span)?;
                self.user_call(function, &name, arguments, scope, call.span, true)?
            }
        };
        let Some(FlatExpr::Call(full, args)) = shaped.into_scalar() else {
            let what = "a record value from a call that is not a user function call";
            self.unsupported(what, call.span);
            return None;
        };
        let leaves = self.function_output_leaves(scope, r, &full, call.span)?;
        let joined = path.join(".");
        if !leaves.contains(&joined) {
            return self.no_such_field(&format!("the output of `{full}`"), &joined, call.span);
        }
        let name = format!("{full}:{}", path.join(":"));
        if !self.flat.model.functions.iter().any(|f| f.name == name) {
            let plain = self.flat.model.functions.iter().find(|f| f.name == full)?;
            let variant = FlatFunction {
                name: name.clone(),
                definition: plain.definition.clone(),
                output_field: path.to_vec(),
            };
            self.flat.model.functions.push(variant);
        }
        Some(FlatExpr::Call(name, args))
    }

    /// The scalar field names (`a`, `b.c`) of the record output of flat function `full`.
    pub(crate) fn function_output_leaves(
        &mut self,
        scope: Scope,
        r: &ComponentRef,
        full: &str,
        span: Span,
    ) -> Option<Vec<String>> {
        let name = r.as_name(r.parts.len());
        let record = match self.class_in_scope(scope.instance, scope.class, &name) {
            Some(TypeRef::Class(f)) => self.output_record(f),
            _ => None,
        };
        let Some(record) = record else {
            let what = format!(
                "`{full}`: a function whose first output is not a record, used as a record"
            );
            self.unsupported(&what, span);
            return None;
        };
        self.leaves_of(record, "", 0, true, span)
    }

    /// The record class of a function's first output, if it is one.
    pub(crate) fn output_record(&self, function: ClassId) -> Option<ClassId> {
        let def = self.library.def(function)?;
        let clause = elements(def).into_iter().find_map(|(e, _)| match &e.kind {
            ElementKind::Component { clause, .. }
                if clause.prefix.causality == Some(Causality::Output) =>
            {
                Some(clause)
            }
            _ => None,
        })?;
        match self.lookup.class(Some(function), &clause.type_name)? {
            TypeRef::Class(c) if self.is_record(c) => Some(c),
            _ => None,
        }
    }

    fn is_record(&self, class: ClassId) -> bool {
        self.library
            .def(class)
            .is_some_and(|d| matches!(d.kind, ClassKind::Record | ClassKind::OperatorRecord))
    }

    /// The scalar fields of a record class, nested records spread (`b.c`); a field that is
    /// an array is not supported here yet.
    pub(crate) fn class_leaves(
        &mut self,
        record: ClassId,
        prefix: &str,
        depth: usize,
        span: Span,
    ) -> Option<Vec<String>> {
        self.leaves_of(record, prefix, depth, false, span)
    }

    /// [`Self::class_leaves`]; with `arrays`, an array field of sizes known when compiling
    /// is its elements (`T[1,1]` ... `T[3,3]`, the last index fastest), which a run-time
    /// call's result is read by (`Value::field_path`).
    fn leaves_of(
        &mut self,
        record: ClassId,
        prefix: &str,
        depth: usize,
        arrays: bool,
        span: Span,
    ) -> Option<Vec<String>> {
        let mut out = Vec::new();
        for (name, decl, clause, written_in) in self.record_field_clauses(record) {
            let full = if prefix.is_empty() {
                name
            } else {
                format!("{prefix}.{name}")
            };
            let is_record = matches!(
                self.lookup.class(Some(written_in), &clause.type_name),
                Some(TypeRef::Class(c)) if self.is_record(c)
            );
            let array = !decl.subscripts.is_empty() || !clause.subscripts.is_empty();
            if array
                && arrays
                && !is_record
                && let Some(dims) = self.field_sizes(written_in, decl, clause)
            {
                out.extend(element_names(&full, &dims));
                continue;
            }
            if array {
                let what =
                    format!("the array field `{full}` of a record value from a function call");
                self.unsupported(&what, span);
                return None;
            }
            match self.lookup.class(Some(written_in), &clause.type_name) {
                Some(TypeRef::Class(c)) if self.is_record(c) && depth < super::tree::MAX_DEPTH => {
                    out.extend(self.leaves_of(c, &full, depth + 1, arrays, span)?)
                }
                _ => out.push(full),
            }
        }
        Some(out)
    }

    /// The sizes of an array field, each an Integer known when compiling in its record.
    fn field_sizes(
        &self,
        record: ClassId,
        decl: &crate::syntax::ast::ComponentDecl,
        clause: &crate::syntax::ast::ComponentClause,
    ) -> Option<Vec<usize>> {
        let own = Scope {
            instance: None,
            class: record,
        };
        (decl.subscripts.iter().chain(&clause.subscripts))
            .map(|s| match s {
                crate::syntax::ast::Subscript::Expr(e) => {
                    match self.evaluate_quietly(e, own, &Locals::default()) {
                        Ok(crate::eval::Value::Integer(n)) if n >= 0 => Some(n as usize),
                        _ => None,
                    }
                }
                crate::syntax::ast::Subscript::All(_) => None,
            })
            .collect()
    }

    /// Whether a call names a function whose first output is a record.
    pub(crate) fn calls_record_function(&self, scope: Scope, r: &ComponentRef) -> bool {
        let name = r.as_name(r.parts.len());
        match self.class_in_scope(scope.instance, scope.class, &name) {
            Some(TypeRef::Class(c)) => self.output_record(c).is_some(),
            _ => false,
        }
    }

    /// Whether a record instance's value can be read field by field: a component, a call
    /// of a function returning a record, an if-expression (constructor calls are spread
    /// before).
    pub(crate) fn is_record_value_form(&self, kind: &ExprKind, scope: Scope) -> bool {
        match kind {
            ExprKind::Ref(_)
            | ExprKind::If { .. }
            | ExprKind::Binary { .. }
            | ExprKind::Unary { .. }
            | ExprKind::Array(_)
            | ExprKind::ArrayComprehension { .. } => true,
            ExprKind::Call {
                function: CallTarget::Ref(r),
                ..
            } => {
                self.calls_record_function(scope, r)
                    || self.record_class(scope, r).is_some()
                    || super::record_arrays::is_fill(r)
            }
            _ => false,
        }
    }

    /// A scalar field's binding taken from a record value that is not a component.
    pub(crate) fn field_of_value(&mut self, m: &ModValue<'a>) -> Option<FlatExpr> {
        if !m.pick.is_empty() {
            return self.picked_record_field(m);
        }
        if matches!(m.expr.kind, ExprKind::Ref(_)) {
            let what = "a record component as a record value outside an instance";
            self.unsupported(what, m.expr.span);
            return None;
        }
        self.field_of_expression(m.expr, &m.field, m.scope, &Locals::default())
    }

    /// The scalar fields of a call of a function returning a record, in an equation.
    pub(crate) fn call_fields(
        &mut self,
        e: &'a Expr,
        r: &ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Fields> {
        let name = r.as_name(r.parts.len()).dotted();
        let leaves = self.function_output_leaves(scope, r, &name, e.span)?;
        let mut out = Vec::new();
        for leaf in leaves {
            let path: Vec<String> = leaf.split('.').map(str::to_string).collect();
            let value = self.field_of_expression(e, &path, scope, locals)?;
            out.push((leaf, value));
        }
        Some(out)
    }

    /// The scalar fields of an if-expression of records: one if-expression per field, the
    /// branches' fields paired by name.
    pub(crate) fn if_fields(
        &mut self,
        branches: &'a [(Expr, Expr)],
        otherwise: &'a Expr,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Fields> {
        let last = self.record_fields_of(otherwise, scope, locals)?;
        let mut chosen: Vec<(FlatExpr, Fields)> = Vec::new();
        for (c, v) in branches {
            let c = self.translate_scalar(c, scope, locals)?;
            let fields = self.record_fields_of(v, scope, locals)?;
            let names = |f: &Fields| f.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
            if names(&fields) != names(&last) {
                let kind = super::InstErrorKind::ShapeMismatch {
                    what: "the records of the branches of an if-expression".into(),
                    left: format!("{{{}}}", names(&fields).join(", ")),
                    right: format!("{{{}}}", names(&last).join(", ")),
                };
                self.error(kind, span);
                return None;
            }
            chosen.push((c, fields));
        }
        let out = last
            .into_iter()
            .enumerate()
            .map(|(k, (name, otherwise))| {
                let branches = chosen
                    .iter()
                    .map(|(c, fields)| (c.clone(), fields[k].1.clone()))
                    .collect();
                let value = FlatExpr::If {
                    branches,
                    otherwise: Box::new(otherwise),
                };
                (name, value)
            })
            .collect();
        Some(out)
    }

    /// A function's record output where a scalar is wanted.
    pub(crate) fn record_as_scalar<T>(&mut self, record: ClassId, span: Span) -> Option<T> {
        let kind = super::InstErrorKind::ShapeMismatch {
            what: "this call".into(),
            left: format!("a record `{}`", self.library.full_name(record)),
            right: "a scalar".into(),
        };
        self.error(kind, span);
        None
    }
}

/// `if c1 then a1 elseif ... else b` of scalars or of arrays of one size (spec 3.6.5): an
/// if-expression per element, the conditions shared.
pub(crate) fn if_of_arrays(
    inst: &mut Instantiator<'_>,
    conditions: Vec<FlatExpr>,
    values: Vec<(super::expr::Shaped, Span)>,
    otherwise: super::expr::Shaped,
) -> Option<super::expr::Shaped> {
    // Shapes are compared with their element counts too: a branch whose shape could not be
    // worked out (an error already recorded) may carry fewer elements than its dimensions.
    let misfit = |v: &super::expr::Shaped| {
        v.dims != otherwise.dims || v.elements.len() != otherwise.elements.len()
    };
    if let Some((v, span)) = values.iter().find(|(v, _)| misfit(v)) {
        let kind = super::InstErrorKind::ShapeMismatch {
            what: "the branches of the if-expression".into(),
            left: v.shape_text(),
            right: otherwise.shape_text(),
        };
        inst.error(kind, *span);
        return None;
    }
    let elements = (0..otherwise.elements.len())
        .map(|k| FlatExpr::If {
            branches: conditions
                .iter()
                .zip(&values)
                .map(|(c, (v, _))| (c.clone(), v.elements[k].clone()))
                .collect(),
            otherwise: Box::new(otherwise.elements[k].clone()),
        })
        .collect();
    Some(super::expr::Shaped {
        dims: otherwise.dims,
        elements,
    })
}

/// `name[i,j]` for every index of `dims`, the last index fastest (as instance names are).
fn element_names(name: &str, dims: &[usize]) -> Vec<String> {
    let mut out = vec![String::new()];
    for &d in dims {
        out = (out.iter())
            .flat_map(|p| {
                (1..=d).map(move |i| {
                    if p.is_empty() {
                        i.to_string()
                    } else {
                        format!("{p},{i}")
                    }
                })
            })
            .collect();
    }
    out.into_iter().map(|i| format!("{name}[{i}]")).collect()
}
