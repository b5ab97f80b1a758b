//! Whole records (spec 12.6): a record component's value — a record constructor call
//! `R(1, b = 2)` or another record component — is spread over its fields, and an equation
//! between records (`r1 = r2`, `r = R(...)`, arrays of records too) becomes one equation per
//! scalar field, paired by name.
//!
//! Reads the instance tree, the record classes and the modifiers; changes the modifiers of
//! record instances and adds flat equations; records errors.

use crate::flat::FlatExpr;
use crate::library::ClassId;
use crate::syntax::ast::{
    CallTarget, ClassKind, ComponentClause, ComponentDecl, ComponentRef, ElementKind, Expr,
    ExprKind, FunctionArg, FunctionArgs, ModificationValue, Span,
};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::lookup::{TypeRef, elements};
use super::modifier::{ModValue, Modifier, Scope};
use super::tree::{InstanceId, InstanceKind, MAX_DEPTH};

/// A field of a record class: its name, declaration, clause and the class it is written in.
pub(crate) type FieldClause<'a> = (String, &'a ComponentDecl, &'a ComponentClause, ClassId);

/// Scalar fields of a record expression, by their names relative to it.
pub(crate) type Fields = Vec<(String, FlatExpr)>;

impl<'a> Instantiator<'a> {
    /// Spreads the value of a record instance of `class` over its fields' modifiers.
    pub(crate) fn spread_record_value(&mut self, class: ClassId, modifier: &mut Modifier<'a>) {
        let Some(value) = modifier.value.take() else {
            return;
        };
        if let ExprKind::Call {
            function: CallTarget::Ref(r),
            args,
        } = &value.expr.kind
            && value.pick.is_empty()
            && value.field.is_empty()
            && let Some(c) = self.record_class(value.scope, r)
            && self.operator_functions(c, "'constructor'").is_empty()
        {
            self.spread_constructor(class, args, &value, modifier);
            return;
        }
        if !self.is_record_value_form(&value.expr.kind, value.scope) {
            let what = "a record value that is not a record component, a record constructor \
                        call, a call of a function returning a record or an if-expression";
            self.unsupported(what, value.expr.span);
            return;
        }
        for (field, _) in self.record_fields(class) {
            let mut v = value.clone();
            v.field.push(field.clone());
            let child = Modifier {
                value: Some(v),
                ..Modifier::default()
            };
            modifier.insert(&field, child, value.expr.span);
        }
    }

    /// `R(1, b = 2)`: positional arguments in field order, named ones by name.
    fn spread_constructor(
        &mut self,
        class: ClassId,
        args: &'a FunctionArgs,
        value: &ModValue<'a>,
        modifier: &mut Modifier<'a>,
    ) {
        let fields = self.record_fields(class);
        let mut given: Vec<(String, &'a Expr, Span)> = Vec::new();
        for (k, a) in args.positional.iter().enumerate() {
            let FunctionArg::Expr(e) = a else {
                self.unsupported("function partial application", value.expr.span);
                return;
            };
            let Some((name, _)) = fields.get(k) else {
                self.too_many_fields(class, args.positional.len(), e.span);
                return;
            };
            given.push((name.clone(), e, e.span));
        }
        for n in &args.named {
            let FunctionArg::Expr(e) = &n.value else {
                self.unsupported("function partial application", n.name.span);
                return;
            };
            given.push((n.name.name.to_string(), e, n.name.span));
        }
        for (name, e, span) in given {
            let child = Modifier {
                value: Some(ModValue::new(e, value.scope)),
                ..Modifier::default()
            };
            // Unknown field names are reported with the modifiers the class does not take.
            modifier.insert(&name, child, span);
        }
    }

    fn too_many_fields(&mut self, class: ClassId, given: usize, span: Span) {
        let fields = self.record_fields(class).len();
        let kind = InstErrorKind::ShapeMismatch {
            what: format!(
                "the arguments of the record constructor `{}`",
                self.library.full_name(class)
            ),
            left: format!("{given} argument(s)"),
            right: format!("{fields} field(s)"),
        };
        self.error(kind, span);
    }

    /// The record class a call names, if it names one.
    pub(crate) fn record_class(&self, scope: Scope, r: &ComponentRef) -> Option<ClassId> {
        let name = r.as_name(r.parts.len());
        match self.class_in_scope(scope.instance, scope.class, &name)? {
            TypeRef::Class(c) => self
                .library
                .def(c)
                .filter(|d| matches!(d.kind, ClassKind::Record | ClassKind::OperatorRecord))
                .map(|_| c),
            TypeRef::Builtin(_) => None,
        }
    }

    /// The components of a record class in declaration order, inherited ones first where
    /// the `extends` stands, with their declarations.
    pub(crate) fn record_fields(&self, class: ClassId) -> Vec<(String, &'a ComponentDecl)> {
        let mut out = Vec::new();
        self.collect_fields(class, 0, &mut out);
        out.into_iter().map(|(n, d, _, _)| (n, d)).collect()
    }

    /// [`Self::record_fields`] with each field's clause and the class it is written in.
    pub(crate) fn record_field_clauses(&self, class: ClassId) -> Vec<FieldClause<'a>> {
        let mut out = Vec::new();
        self.collect_fields(class, 0, &mut out);
        out
    }

    fn collect_fields(&self, class: ClassId, depth: usize, out: &mut Vec<FieldClause<'a>>) {
        let Some(def) = self.library.def(class) else {
            return;
        };
        if depth > MAX_DEPTH {
            return;
        }
        if let crate::syntax::ast::ClassBody::Short { .. } = def.body {
            for base in self.lookup.bases(class, def) {
                self.collect_fields(base, depth + 1, out);
            }
            return;
        }
        for (element, protected) in elements(def) {
            match &element.kind {
                ElementKind::Component { clause, .. } if !protected => out.extend(
                    clause
                        .components
                        .iter()
                        .map(|d| (d.name.name.to_string(), d, clause, class)),
                ),
                ElementKind::Extends(e) => {
                    if let Some(TypeRef::Class(b)) = self.lookup.base_class(class, &e.base) {
                        self.collect_fields(b, depth + 1, out);
                    }
                }
                _ => {}
            }
        }
    }

    /// The variable a value with a field path names: field `a.b` of the record component
    /// the expression refers to, the element picked over the dimensions of the component
    /// and its fields when the value is picked from an array.
    pub(crate) fn field_value(&mut self, m: &ModValue<'a>) -> Option<FlatExpr> {
        let (ExprKind::Ref(r), Some(start)) = (&m.expr.kind, m.scope.instance) else {
            return self.field_of_value(m);
        };
        let mut selection = self.select(start, r, m.scope, &Locals::default())?;
        for f in &m.field {
            selection = self.fields_named(selection, f, m.expr.span)?;
        }
        let at = m
            .pick
            .iter()
            .zip(&m.dims)
            .fold(0, |acc, (i, d)| acc * d + (i - 1));
        if selection.dims != m.dims {
            let kind = InstErrorKind::ShapeMismatch {
                what: "the record value and the declared size".into(),
                left: format!("an array {}", crate::eval::dims_text(&selection.dims)),
                right: format!("an array {}", crate::eval::dims_text(&m.dims)),
            };
            self.error(kind, m.expr.span);
            return None;
        }
        let id = *selection.ids.get(at)?;
        match self.tree.var_of.get(id.0 as usize).copied().flatten() {
            Some(v) => Some(FlatExpr::Var(v)),
            None => {
                let what = format!(
                    "`{}` (a record) as the value of a scalar",
                    self.instance(id).path
                );
                self.unsupported(&what, m.expr.span);
                None
            }
        }
    }

    /// Field `field` of every record in a selection, the field's dimensions appended.
    fn fields_named(
        &mut self,
        selection: super::resolve::Selection,
        field: &str,
        span: Span,
    ) -> Option<super::resolve::Selection> {
        let mut out = super::resolve::Selection {
            dims: Vec::new(),
            ids: Vec::new(),
        };
        for id in selection.ids {
            let found = self.children_named(id, field);
            if found.ids.is_empty() {
                let kind = InstErrorKind::UnknownName {
                    name: format!("{}.{field}", self.instance(id).path),
                    suggestions: Vec::new(),
                };
                self.error(kind, span);
                return None;
            }
            out.dims = found.dims;
            out.ids.extend(found.ids);
        }
        out.dims = [selection.dims, out.dims].concat();
        Some(out)
    }

    /// `lhs = rhs` between records: one equation per scalar field. `None` when neither side
    /// is a record expression; `Some(None)` when an error was recorded.
    pub(crate) fn record_equation(
        &mut self,
        lhs: &'a Expr,
        rhs: &'a Expr,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Option<Vec<(FlatExpr, FlatExpr)>>> {
        if !self.is_record_expression(lhs, scope, locals)
            && !self.is_record_expression(rhs, scope, locals)
        {
            return None;
        }
        let l = self.record_fields_of(lhs, scope, locals);
        let r = self.record_fields_of(rhs, scope, locals);
        let (Some(l), Some(r)) = (l, r) else {
            return Some(None);
        };
        let names = |f: &Fields| f.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
        if names(&l) != names(&r) {
            let kind = InstErrorKind::ShapeMismatch {
                what: "the two records of the equation".into(),
                left: format!("{{{}}}", names(&l).join(", ")),
                right: format!("{{{}}}", names(&r).join(", ")),
            };
            self.error(kind, span);
            return Some(None);
        }
        Some(Some(
            l.into_iter()
                .zip(r)
                .map(|((_, a), (_, b))| (a, b))
                .collect(),
        ))
    }

    fn is_record_expression(&self, e: &'a Expr, scope: Scope, locals: &Locals) -> bool {
        match &e.kind {
            ExprKind::Binary { .. } | ExprKind::Unary { .. } => {
                self.record_class_of(e, scope, locals).is_some()
            }
            ExprKind::Ref(r) if super::operator_records::bound(locals, r).is_some() => {
                self.record_class_of(e, scope, locals).is_some()
            }
            ExprKind::Ref(r) => scope
                .instance
                .is_some_and(|i| self.reference_is_composite(i, r)),
            ExprKind::Call {
                function: CallTarget::Ref(r),
                ..
            } => self.record_class(scope, r).is_some() || self.calls_record_function(scope, r),
            ExprKind::Array(items) => items
                .first()
                .is_some_and(|i| self.is_record_expression(i, scope, locals)),
            ExprKind::ArrayComprehension { body, .. } => {
                self.is_record_expression(body, scope, locals)
            }
            ExprKind::If {
                branches,
                otherwise,
            } => {
                branches
                    .iter()
                    .any(|(_, v)| self.is_record_expression(v, scope, locals))
                    || self.is_record_expression(otherwise, scope, locals)
            }
            _ => false,
        }
    }

    /// Whether a reference ends at a composite instance (an array element stands for all).
    fn reference_is_composite(&self, start: InstanceId, r: &ComponentRef) -> bool {
        let mut at = start;
        for part in &r.parts {
            let next = self
                .instance(at)
                .by_name
                .get(part.ident.name.as_str())
                .and_then(|ids| ids.first());
            match next {
                Some(&id) => at = id,
                None => return false,
            }
        }
        matches!(self.instance(at).kind, InstanceKind::Composite { .. })
    }

    /// The scalar fields of a record expression: a record component (or an array of them),
    /// or a record constructor call whose missing arguments take the fields' defaults.
    pub(crate) fn record_fields_of(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Fields> {
        if let Some(lowered) = self.operator_fields(e, scope, locals) {
            return lowered;
        }
        if !matches!(e.kind, ExprKind::Array(_))
            && let Some(array) = self.record_array_fields(e, scope, locals)
        {
            return array;
        }
        match &e.kind {
            ExprKind::Ref(r) => {
                let start = scope.instance?;
                let selection = self.select(start, r, scope, locals)?;
                let many = selection.ids.len() != 1 || !selection.dims.is_empty();
                let mut out = Vec::new();
                for (k, id) in selection.ids.iter().enumerate() {
                    let prefix = if many {
                        format!("[{}]", k + 1)
                    } else {
                        String::new()
                    };
                    out.extend(
                        self.leaves(*id, &prefix)
                            .into_iter()
                            .map(|(n, v)| (n, FlatExpr::Var(v))),
                    );
                }
                Some(out)
            }
            ExprKind::Call {
                function: CallTarget::Ref(r),
                args,
            } => match self.record_class(scope, r) {
                Some(class) => self.constructor_fields(class, args, scope, locals, e.span),
                None => self.call_fields(e, r, scope, locals),
            },
            ExprKind::If {
                branches,
                otherwise,
            } => self.if_fields(branches, otherwise, scope, locals, e.span),
            ExprKind::Array(items) => {
                let mut out = Vec::new();
                for (k, item) in items.iter().enumerate() {
                    let fields = self.record_fields_of(item, scope, locals)?;
                    out.extend(
                        fields
                            .into_iter()
                            .map(|(n, x)| (format!("[{}].{n}", k + 1), x)),
                    );
                }
                Some(out)
            }
            _ => {
                self.unsupported(
                    "an expression of record type other than a record component, a constructor \
                     call, a function call, an if-expression or an array of them",
                    e.span,
                );
                None
            }
        }
    }

    /// The fields of `R(...)` in an equation, each scalar or array field expanded.
    fn constructor_fields(
        &mut self,
        class: ClassId,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Fields> {
        let fields = self.record_fields(class);
        if args.positional.len() > fields.len() {
            self.too_many_fields(class, args.positional.len(), span);
            return None;
        }
        let mut out = Vec::new();
        for (k, (name, decl)) in fields.iter().enumerate() {
            let named = args
                .named
                .iter()
                .find(|n| n.name.name == *name)
                .map(|n| &n.value);
            let (expr, at) = match (args.positional.get(k).or(named), default_of(decl)) {
                (Some(FunctionArg::Expr(e)), _) => (e, scope),
                (None, Some(d)) => (
                    d,
                    Scope {
                        instance: None,
                        class,
                    },
                ),
                _ => {
                    let kind = InstErrorKind::ShapeMismatch {
                        what: format!(
                            "the arguments of the record constructor `{}`",
                            self.library.full_name(class)
                        ),
                        left: format!("no value for field `{name}`"),
                        right: "an argument or a default for every field".into(),
                    };
                    self.error(kind, span);
                    return None;
                }
            };
            if self.is_record_expression(expr, at, locals) {
                let inner = self.record_fields_of(expr, at, locals)?;
                out.extend(inner.into_iter().map(|(n, x)| (format!("{name}.{n}"), x)));
                continue;
            }
            let shaped = self.translate(expr, at, locals)?;
            let many = !shaped.dims.is_empty();
            for (index, element) in super::tree::indices(&shaped.dims)
                .iter()
                .zip(shaped.elements)
            {
                let suffix = if many {
                    super::tree::subscript_text(index)
                } else {
                    String::new()
                };
                out.push((format!("{name}{suffix}"), element));
            }
        }
        Some(out)
    }
}

/// The binding written in a record field's declaration.
pub(crate) fn default_of(decl: &ComponentDecl) -> Option<&Expr> {
    match &decl.modification.as_ref()?.binding.as_ref()?.value {
        ModificationValue::Expr(e) => Some(e),
        ModificationValue::Break(_) => None,
    }
}
