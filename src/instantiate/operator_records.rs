//! Operator records (spec 14): `a * b`, `-a`, `a == b` and `C(...)` on operator records
//! resolved to the operator function the spec's matching rules choose (14.2-14.5: the
//! unique valid match among the operands' operator functions, else the unique match
//! through one constructor conversion of an operand, `2 * c` as
//! `Complex.'*'.multiply(Complex(2), c)`), and calls of functions that take or return
//! operator records, each inlined into flat expressions field by field
//! (`operator_records_inline`). Records in equations are then flattened per field as any
//! record.
//!
//! Reads the operator record classes, their operator classes and functions and the
//! expressions; records errors (E0475 no matching overload, E0476 ambiguous overloads).

use crate::flat::{FlatExpr, Literal};
use crate::library::ClassId;
use crate::syntax::ast::{
    BinaryOp, CallTarget, ClassBody, ClassKind, ComponentRef, Expr, ExprKind, FunctionArg,
    FunctionArgs, Span, UnaryOp,
};

use super::Instantiator;
use super::expr::Locals;
use super::lookup::TypeRef;
use super::modifier::Scope;
use super::records::Fields;
use super::rules::Rule;
use super::tree::InstanceKind;

/// A value inside a function body being inlined: a scalar or a record's scalar fields,
/// each unset (`None`) until assigned.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Scalar(Option<FlatExpr>),
    Record {
        class: ClassId,
        fields: Vec<(String, Option<FlatExpr>)>,
    },
}

/// The type of an argument or an input as the matching rules see it (spec 14.2: Integer
/// and Real are the same).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ArgType {
    Number,
    Boolean,
    String,
    Record(ClassId),
    /// An array input: it never matches a scalar argument.
    Array,
}

/// One argument of an operator call: its type and the expression it is made of.
#[derive(Clone, Copy)]
pub(crate) struct Arg<'a> {
    pub ty: ArgType,
    pub expr: &'a Expr,
}

/// The function a call resolves to; `convert` names the argument made a record through a
/// constructor first (spec 14.5 item 3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Choice {
    pub function: ClassId,
    pub convert: Option<(usize, ClassId)>,
}

/// Why no function was chosen.
pub(crate) enum NoChoice {
    None,
    Many(Vec<ClassId>),
}

impl<'a> Instantiator<'a> {
    /// The class an operator record is defined by: short definitions (`operator record
    /// ComplexCurrent = Complex(...)`) followed to their base.
    pub(crate) fn record_root(&self, mut class: ClassId) -> ClassId {
        for _ in 0..super::tree::MAX_DEPTH {
            let Some(def) = self.library.def(class) else {
                break;
            };
            let short = matches!(def.body, ClassBody::Short { .. });
            match self.lookup.bases(class, def).first() {
                Some(&base) if short => class = base,
                _ => break,
            }
        }
        class
    }

    pub(crate) fn is_operator_record(&self, class: ClassId) -> bool {
        let root = self.record_root(class);
        self.library
            .def(root)
            .is_some_and(|d| d.kind == ClassKind::OperatorRecord)
    }

    /// The record class of an expression, `None` for a scalar (or an unknown type).
    pub(crate) fn record_class_of(
        &self,
        e: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<ClassId> {
        match &e.kind {
            ExprKind::Ref(r) => self.reference_record(r, scope, locals),
            ExprKind::Call {
                function: CallTarget::Ref(r),
                ..
            } => {
                if is_string_call(r) {
                    return None;
                }
                if let Some(c) = self.record_class(scope, r) {
                    return Some(self.record_root(c));
                }
                let f = self.function_class(scope, r)?;
                self.output_record(f).map(|c| self.record_root(c))
            }
            ExprKind::Binary { op, lhs, rhs } => {
                let a = self.record_class_of(lhs, scope, locals);
                let b = self.record_class_of(rhs, scope, locals);
                if a.is_none() && b.is_none() {
                    return None;
                }
                let args = [self.arg_of(lhs, a), self.arg_of(rhs, b)];
                match self.resolve_binary(*op, &args) {
                    Ok(choice) => self
                        .output_record(choice.function)
                        .map(|c| self.record_root(c)),
                    Err(_) if is_relation(*op) => None,
                    Err(_) => a.or(b),
                }
            }
            ExprKind::Unary { operand, .. } => self.record_class_of(operand, scope, locals),
            ExprKind::If { otherwise, .. } => self.record_class_of(otherwise, scope, locals),
            _ => None,
        }
    }

    fn reference_record(&self, r: &ComponentRef, scope: Scope, locals: &Locals) -> Option<ClassId> {
        if let Some(Value::Record { class, .. }) = bound(locals, r) {
            return (r.parts.len() == 1).then_some(*class);
        }
        if bound(locals, r).is_some() {
            return None;
        }
        let first = r.parts.first()?.ident.name.as_str();
        let Some(mut at) = scope
            .instance
            .filter(|&i| self.instance(i).by_name.contains_key(first))
        else {
            return self
                .record_constant(r, scope, locals)
                .map(|(class, _, _)| class);
        };
        for part in &r.parts {
            at = *self
                .instance(at)
                .by_name
                .get(part.ident.name.as_str())?
                .first()?;
        }
        match self.instance(at).kind {
            // A record, or a connector defined as one (`connector ComplexOutput = output
            // Complex`).
            InstanceKind::Composite { class, .. } => {
                let root = self.record_root(class);
                self.is_record_class(root).then_some(root)
            }
            InstanceKind::Scalar(_) => None,
        }
    }

    /// A package constant of a record type (`Modelica.ComplexMath.j`, or `j` imported):
    /// its record class, its binding and the class that declares it.
    pub(crate) fn record_constant(
        &self,
        r: &ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<(ClassId, &'a Expr, Scope)> {
        if locals.depth >= super::tree::MAX_DEPTH {
            return None;
        }
        let (owner, binding) = self.package_constant_binding(scope.instance, scope.class, r)?;
        let own = Scope {
            instance: None,
            class: owner,
        };
        let deeper = Locals {
            depth: locals.depth + 1,
            ..Locals::default()
        };
        let class = self.record_class_of(binding, own, &deeper)?;
        Some((class, binding, own))
    }

    fn is_record_class(&self, class: ClassId) -> bool {
        self.library
            .def(class)
            .is_some_and(|d| matches!(d.kind, ClassKind::Record | ClassKind::OperatorRecord))
    }

    /// The function class a call names (not a record constructor).
    pub(crate) fn function_class(&self, scope: Scope, r: &ComponentRef) -> Option<ClassId> {
        let name = r.as_name(r.parts.len());
        match self.class_in_scope(scope.instance, scope.class, &name)? {
            TypeRef::Class(c) => self
                .library
                .def(c)
                .filter(|d| matches!(d.kind, ClassKind::Function { .. }))
                .map(|_| c),
            TypeRef::Builtin(_) => None,
        }
    }

    pub(crate) fn arg_of(&self, e: &'a Expr, record: Option<ClassId>) -> Arg<'a> {
        let ty = match (record, &e.kind) {
            (Some(c), _) => ArgType::Record(c),
            (None, ExprKind::Bool(_)) => ArgType::Boolean,
            (None, ExprKind::String(_)) => ArgType::String,
            _ => ArgType::Number,
        };
        Arg { ty, expr: e }
    }

    /// The functions of operator `op` (`'+'`) of an operator record: the members of an
    /// `operator` class, or the one `operator function`.
    pub(crate) fn operator_functions(&self, record: ClassId, op: &str) -> Vec<ClassId> {
        let root = self.record_root(record);
        let Some(class) = self.library.member(root, op) else {
            return Vec::new();
        };
        match self.library.def(class).map(|d| d.kind) {
            Some(ClassKind::Function { .. }) => vec![class],
            Some(ClassKind::Operator) => (self.library.members(class).iter().copied())
                .filter(|&f| {
                    let def = self.library.def(f);
                    def.is_some_and(|d| matches!(d.kind, ClassKind::Function { .. }))
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    /// `a op b` with a record operand (spec 14.5).
    pub(crate) fn resolve_binary(
        &self,
        op: BinaryOp,
        args: &[Arg<'a>; 2],
    ) -> Result<Choice, NoChoice> {
        let name = format!("'{}'", binary_symbol(op));
        let mut pool: Vec<ClassId> = Vec::new();
        for a in args {
            if let ArgType::Record(c) = a.ty {
                for f in self.operator_functions(c, &name) {
                    if !pool.contains(&f) {
                        pool.push(f);
                    }
                }
            }
        }
        let types = [args[0].ty, args[1].ty];
        let direct: Vec<ClassId> = (pool.iter().copied())
            .filter(|&f| self.valid_match(f, &types, &[]))
            .collect();
        match direct.as_slice() {
            [f] => {
                return Ok(Choice {
                    function: *f,
                    convert: None,
                });
            }
            [] => {}
            _ => return Err(NoChoice::Many(direct)),
        }
        let mut converted = Vec::new();
        for f in pool {
            for k in 0..2 {
                let Some(ArgType::Record(target)) = self.input_types(f).get(k).map(|i| i.0) else {
                    continue;
                };
                if types[k] == ArgType::Record(target) || !self.constructs(target, types[k]) {
                    continue;
                }
                let mut t = types;
                t[k] = ArgType::Record(target);
                if self.valid_match(f, &t, &[]) {
                    converted.push(Choice {
                        function: f,
                        convert: Some((k, target)),
                    });
                }
            }
        }
        match converted.as_slice() {
            [c] => Ok(*c),
            [] => Err(NoChoice::None),
            _ => Err(NoChoice::Many(
                converted.iter().map(|c| c.function).collect(),
            )),
        }
    }

    /// Whether some constructor of `record` takes one argument of type `ty`.
    fn constructs(&self, record: ClassId, ty: ArgType) -> bool {
        let pool = self.operator_functions(record, "'constructor'");
        pool.iter()
            .filter(|&&f| self.valid_match(f, &[ty], &[]))
            .count()
            == 1
    }

    /// `op a` with a record operand (spec 14.6).
    pub(crate) fn resolve_unary(&self, op: UnaryOp, arg: Arg<'a>) -> Result<Choice, NoChoice> {
        let ArgType::Record(c) = arg.ty else {
            return Err(NoChoice::None);
        };
        let name = match op {
            UnaryOp::Not => "'not'",
            _ => "'-'",
        };
        let found: Vec<ClassId> = (self.operator_functions(c, name).into_iter())
            .filter(|&f| self.valid_match(f, &[arg.ty], &[]))
            .collect();
        pick(found)
    }

    /// `C(args)` of an operator record with an operator `'constructor'` (spec 14.3);
    /// `None` when it has none (the record constructor applies).
    pub(crate) fn resolve_constructor(
        &self,
        record: ClassId,
        positional: &[ArgType],
        named: &[(String, ArgType)],
    ) -> Option<Result<Choice, NoChoice>> {
        let pool = self.operator_functions(record, "'constructor'");
        if pool.is_empty() {
            return None;
        }
        let found: Vec<ClassId> = (pool.into_iter())
            .filter(|&f| self.valid_match(f, positional, named))
            .collect();
        Some(pick(found))
    }

    /// A valid match (spec 14.2): each positional argument fits its input, each named one
    /// the input of its name after them, every other input has a default.
    pub(crate) fn valid_match(
        &self,
        f: ClassId,
        positional: &[ArgType],
        named: &[(String, ArgType)],
    ) -> bool {
        let inputs = self.input_types(f);
        if positional.len() > inputs.len() {
            return false;
        }
        let mut given = vec![false; inputs.len()];
        for (k, ty) in positional.iter().enumerate() {
            if inputs[k].0 != *ty {
                return false;
            }
            given[k] = true;
        }
        for (name, ty) in named {
            match inputs.iter().position(|i| i.1 == *name) {
                Some(k) if !given[k] && inputs[k].0 == *ty => given[k] = true,
                _ => return false,
            }
        }
        inputs.iter().zip(given).all(|(i, g)| g || i.2)
    }

    /// Each input of a function: its type (`Number` also for a type the rules do not know),
    /// its name and whether it has a default; an array input never matches a scalar.
    pub(crate) fn input_types(&self, f: ClassId) -> Vec<(ArgType, String, bool)> {
        let Some(def) = self.library.def(f) else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for (element, _) in super::lookup::elements(def) {
            let crate::syntax::ast::ElementKind::Component { clause, .. } = &element.kind else {
                continue;
            };
            if clause.prefix.causality != Some(crate::syntax::ast::Causality::Input) {
                continue;
            }
            let ty = self.clause_type(f, clause);
            for d in &clause.components {
                let array = !d.subscripts.is_empty() || !clause.subscripts.is_empty();
                let has_default = super::records::default_of(d).is_some();
                let ty = if array { ArgType::Array } else { ty };
                out.push((ty, d.name.name.to_string(), has_default));
            }
        }
        out
    }

    /// The matching type of a declared component of function (or record) `owner`.
    pub(crate) fn clause_type(
        &self,
        owner: ClassId,
        clause: &crate::syntax::ast::ComponentClause,
    ) -> ArgType {
        use crate::flat::ScalarType as S;
        let scalar = |s: &S| match s {
            S::Boolean => ArgType::Boolean,
            S::String => ArgType::String,
            _ => ArgType::Number,
        };
        match self.lookup.class(Some(owner), &clause.type_name) {
            Some(TypeRef::Builtin(s)) => scalar(&s),
            Some(TypeRef::Class(c)) if self.is_record_class(c) => {
                ArgType::Record(self.record_root(c))
            }
            Some(TypeRef::Class(c)) => match self.lookup.predefined_base(c) {
                Some((s, _)) => scalar(&s),
                None => ArgType::Number,
            },
            None => ArgType::Number,
        }
    }

    /// Reports a failed resolution of the operator `what` at `span`.
    pub(crate) fn no_choice<T>(&mut self, failure: NoChoice, what: &str, span: Span) -> Option<T> {
        match failure {
            NoChoice::None => {
                let message = format!("no operator function matches {what}");
                self.broken(Rule::OperatorNoMatch, message, span);
            }
            NoChoice::Many(found) => {
                let names: Vec<String> = found
                    .iter()
                    .map(|f| format!("`{}`", self.library.full_name(*f)))
                    .collect();
                let message = format!(
                    "{what} matches {} operator functions: {}",
                    names.len(),
                    names.join(", ")
                );
                self.broken(Rule::OperatorAmbiguous, message, span);
            }
        }
        None
    }

    /// The words for an operator call's types in messages: `Complex * Boolean`.
    pub(crate) fn type_words(&self, ty: ArgType) -> String {
        match ty {
            ArgType::Number => "Real".into(),
            ArgType::Boolean => "Boolean".into(),
            ArgType::String => "String".into(),
            ArgType::Record(c) => self.library.full_name(c),
            ArgType::Array => "an array".into(),
        }
    }
}

fn pick(found: Vec<ClassId>) -> Result<Choice, NoChoice> {
    match found.as_slice() {
        [f] => Ok(Choice {
            function: *f,
            convert: None,
        }),
        [] => Err(NoChoice::None),
        _ => Err(NoChoice::Many(found)),
    }
}

/// The value a reference's first name is bound to inside an inlined function body.
pub(crate) fn bound<'l>(locals: &'l Locals, r: &ComponentRef) -> Option<&'l Value> {
    if r.global || locals.values.is_empty() {
        return None;
    }
    let name = &r.parts.first()?.ident.name;
    locals
        .values
        .iter()
        .rev()
        .find(|(n, _)| n == name)
        .map(|(_, v)| v)
}

pub(crate) fn is_relation(op: BinaryOp) -> bool {
    matches!(
        op,
        BinaryOp::Eq | BinaryOp::Ne | BinaryOp::Lt | BinaryOp::Le | BinaryOp::Gt | BinaryOp::Ge
    )
}

/// The operator's name in an operator record (`.+` is defined by `'+'`, spec 14.5).
pub(crate) fn binary_symbol(op: BinaryOp) -> &'static str {
    match op {
        BinaryOp::Add | BinaryOp::ElemAdd => "+",
        BinaryOp::Sub | BinaryOp::ElemSub => "-",
        BinaryOp::Mul | BinaryOp::ElemMul => "*",
        BinaryOp::Div | BinaryOp::ElemDiv => "/",
        BinaryOp::Pow | BinaryOp::ElemPow => "^",
        other => other.symbol(),
    }
}

fn is_string_call(r: &ComponentRef) -> bool {
    r.parts.len() == 1 && r.parts[0].ident.name == "String"
}

/// The scalar field `leaf` of fields.
pub(crate) fn leaf_of(fields: &Fields, leaf: &str) -> Option<FlatExpr> {
    fields
        .iter()
        .find(|(n, _)| n == leaf)
        .map(|(_, x)| x.clone())
}

/// Whether an inlined branch condition is known: `Some(true)` for a literal `true`.
pub(crate) fn known_condition(c: &FlatExpr) -> Option<bool> {
    match c {
        FlatExpr::Literal(Literal::Boolean(b)) => Some(*b),
        _ => None,
    }
}

/// A call's positional argument expressions, then its named ones with their names.
pub(crate) type CallExprs<'a> = (Vec<&'a Expr>, Vec<(String, &'a Expr)>);

/// The arguments of a call, positional ones first, as expressions.
pub(crate) fn call_exprs(args: &FunctionArgs) -> Option<CallExprs<'_>> {
    let mut positional = Vec::new();
    for a in &args.positional {
        let FunctionArg::Expr(e) = a else { return None };
        positional.push(e);
    }
    let mut named = Vec::new();
    for n in &args.named {
        let FunctionArg::Expr(e) = &n.value else {
            return None;
        };
        named.push((n.name.name.to_string(), e));
    }
    Some((positional, named))
}
