//! Expressions on operator records lowered to their operator functions (spec 14): the
//! hooks that `translate` (a scalar wanted), `record_fields_of` and `field_of_expression`
//! (a record wanted) call first. Each handles a binary or unary operator with a record
//! operand, a constructor call of an operator record with an operator `'constructor'`,
//! `String` of a record, a call of a function that takes a record or returns an operator
//! record, and a name bound inside a function body being inlined; anything else is left
//! to the caller (`None`).
//!
//! Reads the expressions and the classes; adds no flat functions (the operator functions
//! are inlined); records errors.

use crate::flat::FlatExpr;
use crate::library::ClassId;
use crate::syntax::ast::{
    BinaryOp, CallTarget, ComponentRef, Expr, ExprKind, FunctionArgs, Span, UnaryOp,
};

use super::Instantiator;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;
use super::operator_records::{ArgType, Value, bound, call_exprs};
use super::records::Fields;

/// A call's positional argument values, then its named ones with their names.
type ArgumentValues = (Vec<Value>, Vec<(String, Value)>);

impl<'a> Instantiator<'a> {
    /// A record value this module lowers, as its scalar fields; `None`: not one of its forms.
    pub(crate) fn operator_fields(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Fields>> {
        let value = self.operator_value(e, scope, locals)?;
        Some(value.and_then(|v| self.fields_of_value(v, e.span)))
    }

    /// A scalar this module lowers (`a == b`, `abs(c)`, `c.re` inside a body being
    /// inlined); `None`: not one of its forms.
    pub(crate) fn operator_scalar(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Shaped>> {
        if let ExprKind::Ref(r) = &e.kind {
            let v = bound(locals, r)?.clone();
            return Some(self.bound_scalar(v, r, e.span));
        }
        let value = self.operator_value(e, scope, locals)?;
        Some(value.and_then(|v| self.scalar_of_value(v, e.span)))
    }

    fn operator_value(
        &mut self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Value>> {
        match &e.kind {
            ExprKind::Ref(r) => match bound(locals, r) {
                Some(v @ Value::Record { .. }) if r.parts.len() == 1 => Some(Some(v.clone())),
                Some(_) => None,
                None => self.record_constant_value(r, scope, locals),
            },
            ExprKind::Binary { op, lhs, rhs } => {
                let a = self.record_class_of(lhs, scope, locals);
                let b = self.record_class_of(rhs, scope, locals);
                if a.is_none() && b.is_none() {
                    return None;
                }
                if (a.is_some() && self.is_record_array(lhs, scope, locals))
                    || (b.is_some() && self.is_record_array(rhs, scope, locals))
                {
                    let what = format!(
                        "`{}` of an array of records (an operator function with array inputs, \
                         such as `Complex.'*'.scalarProduct`, inlined)",
                        op.symbol()
                    );
                    return Some(self.not_here(&what, e.span));
                }
                Some(self.lower_binary(*op, [lhs, rhs], [a, b], scope, locals, e.span))
            }
            ExprKind::Unary { op, operand } => {
                let a = self.record_class_of(operand, scope, locals)?;
                Some(self.lower_unary(*op, operand, a, scope, locals, e.span))
            }
            ExprKind::Call {
                function: CallTarget::Ref(r),
                args,
            } => self.operator_call(r, args, scope, locals, e.span),
            _ => None,
        }
    }

    /// The value of a record package constant, read where no component has its name.
    fn record_constant_value(
        &mut self,
        r: &ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Value>> {
        let first = r.parts.first()?.ident.name.as_str();
        if scope
            .instance
            .is_some_and(|i| self.instance(i).by_name.contains_key(first))
        {
            return None;
        }
        let (class, binding, own) = self.record_constant(r, scope, locals)?;
        let deeper = Locals {
            depth: locals.depth + 1,
            ..Locals::default()
        };
        Some(self.op_value_of(binding, ArgType::Record(class), own, &deeper))
    }

    fn operator_call(
        &mut self,
        r: &'a ComponentRef,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Option<Value>> {
        if args.comprehension.is_some() {
            return None;
        }
        if r.parts.len() == 1 && r.parts[0].ident.name == "String" {
            let (positional, _) = call_exprs(args)?;
            let record = self.record_class_of(positional.first()?, scope, locals)?;
            let pool = self.operator_functions(record, "'String'");
            return Some(self.lower_overloaded(pool, "String", args, scope, locals, span));
        }
        if let Some(c) = self.record_class(scope, r) {
            let pool = self.operator_functions(c, "'constructor'");
            if pool.is_empty() {
                return None;
            }
            let name = self.library.full_name(c);
            return Some(self.lower_overloaded(pool, &name, args, scope, locals, span));
        }
        let f = self.function_class(scope, r)?;
        if !self.inlines(f, args, scope, locals) {
            return None;
        }
        // A body the inliner refuses (loops, arrays: E0405) is called at run time instead,
        // its records passed by value (`record_arguments`): its refusals are taken back.
        let mark = self.errors.len();
        let before = self.enter_call_package(scope, r, f);
        let inlined = self
            .argument_values(args, scope, locals)
            .and_then(|(positional, named)| {
                self.inline_function(f, positional, named, locals, span)
            });
        self.call_package.set(before);
        if inlined.is_none() && self.only_refusals_since(mark) {
            self.errors.truncate(mark);
            return None;
        }
        Some(inlined)
    }

    /// Whether a call of `f` is inlined here: it takes a record (as an argument or an
    /// input) or returns an operator record, and has a body.
    fn inlines(&self, f: ClassId, args: &'a FunctionArgs, scope: Scope, locals: &Locals) -> bool {
        let Some(def) = self.library.def(f) else {
            return false;
        };
        if def.composition().is_none_or(|c| c.external.is_some()) {
            return false;
        }
        let record_input = self
            .input_types(f)
            .iter()
            .any(|i| matches!(i.0, ArgType::Record(_)));
        let record_output = self
            .output_record(f)
            .is_some_and(|c| self.is_operator_record(c));
        let record_argument = call_exprs(args).is_some_and(|(p, n)| {
            let named = n.into_iter().map(|(_, e)| e);
            p.into_iter()
                .chain(named)
                .any(|e| self.record_class_of(e, scope, locals).is_some())
        });
        let array_input = self.input_types(f).iter().any(|i| i.0 == ArgType::Array);
        (record_input || record_output || record_argument) && !array_input
    }

    /// `C(args)` through `'constructor'`, or `String(c, ...)` through `'String'`: the
    /// unique function of `pool` that the arguments match (spec 14.3, 14.4).
    fn lower_overloaded(
        &mut self,
        pool: Vec<ClassId>,
        what: &str,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Value> {
        let (positional, named) = call_exprs(args)?;
        let types: Vec<ArgType> = positional
            .iter()
            .map(|e| self.arg_type(e, scope, locals))
            .collect();
        let named_types: Vec<(String, ArgType)> = named
            .iter()
            .map(|(n, e)| (n.clone(), self.arg_type(e, scope, locals)))
            .collect();
        let found: Vec<ClassId> = (pool.into_iter())
            .filter(|&f| self.valid_match(f, &types, &named_types))
            .collect();
        if found.len() != 1 {
            let mut words: Vec<String> = types.iter().map(|t| self.type_words(*t)).collect();
            words.extend(
                named_types
                    .iter()
                    .map(|(n, t)| format!("{n} = {}", self.type_words(*t))),
            );
            let what = format!("`{what}({})`", words.join(", "));
            let failure = match found.is_empty() {
                true => super::operator_records::NoChoice::None,
                false => super::operator_records::NoChoice::Many(found),
            };
            return self.no_choice(failure, &what, span);
        }
        let (positional, named) = self.argument_values(args, scope, locals)?;
        self.inline_function(found[0], positional, named, locals, span)
    }

    fn lower_binary(
        &mut self,
        op: BinaryOp,
        operands: [&'a Expr; 2],
        records: [Option<ClassId>; 2],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Value> {
        let args = [0, 1].map(|k| self.arg_of(operands[k], records[k]));
        let choice = match self.resolve_binary(op, &args) {
            Ok(choice) => choice,
            Err(failure) => {
                let what = format!(
                    "`{} {} {}`",
                    self.type_words(args[0].ty),
                    op.symbol(),
                    self.type_words(args[1].ty)
                );
                return self.no_choice(failure, &what, span);
            }
        };
        let mut values = Vec::with_capacity(2);
        for a in args {
            values.push(self.op_value_of(a.expr, a.ty, scope, locals)?);
        }
        if let Some((k, target)) = choice.convert {
            let converted = self.convert(target, values[k].clone(), args[k].ty, locals, span)?;
            values[k] = converted;
        }
        self.inline_function(choice.function, values, Vec::new(), locals, span)
    }

    /// A value made a record of `target` by its constructor (spec 14.5 item 3).
    fn convert(
        &mut self,
        target: ClassId,
        value: Value,
        ty: ArgType,
        locals: &Locals,
        span: Span,
    ) -> Option<Value> {
        match self.resolve_constructor(target, &[ty], &[])? {
            Ok(choice) => {
                self.inline_function(choice.function, vec![value], Vec::new(), locals, span)
            }
            Err(failure) => self.no_choice(failure, "the conversion", span),
        }
    }

    fn lower_unary(
        &mut self,
        op: UnaryOp,
        operand: &'a Expr,
        record: ClassId,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Value> {
        let arg = self.arg_of(operand, Some(record));
        if matches!(op, UnaryOp::Plus | UnaryOp::ElemPlus) {
            return self.op_value_of(operand, arg.ty, scope, locals);
        }
        let choice = match self.resolve_unary(op, arg) {
            Ok(choice) => choice,
            Err(failure) => {
                let what = format!("`{}{}`", op.symbol(), self.type_words(arg.ty));
                return self.no_choice(failure, &what, span);
            }
        };
        let value = self.op_value_of(operand, arg.ty, scope, locals)?;
        self.inline_function(choice.function, vec![value], Vec::new(), locals, span)
    }

    fn arg_type(&self, e: &'a Expr, scope: Scope, locals: &Locals) -> ArgType {
        let record = self.record_class_of(e, scope, locals);
        self.arg_of(e, record).ty
    }

    /// The values of a call's arguments, positional then named.
    fn argument_values(
        &mut self,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
    ) -> Option<ArgumentValues> {
        let (positional, named) = call_exprs(args)?;
        let mut p = Vec::new();
        for e in positional {
            let ty = self.arg_type(e, scope, locals);
            p.push(self.op_value_of(e, ty, scope, locals)?);
        }
        let mut n = Vec::new();
        for (name, e) in named {
            let ty = self.arg_type(e, scope, locals);
            n.push((name, self.op_value_of(e, ty, scope, locals)?));
        }
        Some((p, n))
    }

    /// The value of an argument of type `ty`: a record's fields or a scalar.
    pub(crate) fn op_value_of(
        &mut self,
        e: &'a Expr,
        ty: ArgType,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Value> {
        match ty {
            ArgType::Record(class) => {
                let fields = self.record_fields_of(e, scope, locals)?;
                let fields = fields.into_iter().map(|(n, x)| (n, Some(x))).collect();
                Some(Value::Record { class, fields })
            }
            _ => Some(Value::Scalar(Some(
                self.translate_scalar(e, scope, locals)?,
            ))),
        }
    }

    fn fields_of_value(&mut self, v: Value, span: Span) -> Option<Fields> {
        match v {
            Value::Record { fields, .. } => {
                let mut out = Vec::with_capacity(fields.len());
                for (name, x) in fields {
                    match x {
                        Some(x) => out.push((name, x)),
                        None => return self.unassigned(&name, span),
                    }
                }
                Some(out)
            }
            Value::Scalar(_) => {
                let kind = super::InstErrorKind::ShapeMismatch {
                    what: "this expression".into(),
                    left: "a scalar".into(),
                    right: "a record".into(),
                };
                self.error(kind, span);
                None
            }
        }
    }

    fn scalar_of_value(&mut self, v: Value, span: Span) -> Option<Shaped> {
        match v {
            Value::Scalar(Some(x)) => Some(Shaped::scalar(x)),
            Value::Scalar(None) => self.unassigned("the output", span),
            Value::Record { class, .. } => self.record_as_scalar(class, span),
        }
    }

    /// A name bound inside a function body being inlined, read as a scalar: `x`, `c.re`.
    fn bound_scalar(&mut self, v: Value, r: &ComponentRef, span: Span) -> Option<Shaped> {
        if r.parts.iter().any(|p| !p.subscripts.is_empty()) {
            let what = "subscripts in a function inlined for operator records";
            return self.not_here(what, span);
        }
        let leaf: Vec<&str> = r.parts[1..].iter().map(|p| p.ident.name.as_str()).collect();
        let leaf = leaf.join(".");
        let x = match v {
            Value::Scalar(x) if leaf.is_empty() => x,
            Value::Record { class, .. } if leaf.is_empty() => {
                return self.record_as_scalar(class, span);
            }
            Value::Record { fields, class } => match fields.into_iter().find(|(n, _)| *n == leaf) {
                Some((_, x)) => x,
                None => {
                    let record = self.library.full_name(class);
                    let kind = super::InstErrorKind::UnknownName {
                        name: format!("{record}.{leaf}"),
                        suggestions: Vec::new(),
                    };
                    self.error(kind, span);
                    return None;
                }
            },
            Value::Scalar(_) => {
                let what = format!(
                    "`{}`: a field of a scalar",
                    r.as_name(r.parts.len()).dotted()
                );
                return self.not_here(&what, span);
            }
        };
        match x {
            Some(x) => Some(Shaped::scalar(x)),
            None => self.unassigned(&r.as_name(r.parts.len()).dotted(), span),
        }
    }

    pub(crate) fn unassigned<T>(&mut self, name: &str, span: Span) -> Option<T> {
        let what = format!(
            "`{name}` read before it is assigned in a function inlined for operator records"
        );
        self.not_here(&what, span)
    }

    /// Field `path` of a record value's fields.
    pub(crate) fn pick_field(
        &mut self,
        fields: Fields,
        path: &[String],
        span: Span,
    ) -> Option<FlatExpr> {
        let leaf = path.join(".");
        match super::operator_records::leaf_of(&fields, &leaf) {
            Some(x) => Some(x),
            None => {
                let kind = super::InstErrorKind::UnknownName {
                    name: format!("the record value's field {leaf}"),
                    suggestions: Vec::new(),
                };
                self.error(kind, span);
                None
            }
        }
    }
}
