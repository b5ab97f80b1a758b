//! Records passed by value to a user function kept as a run-time call (spec 12.4.1, 12.6):
//! a record argument — a record component, a connector member such as `frame_a.R`, a
//! constructor call or any record value `record_fields_of` reads — is passed as its scalar
//! fields, arrays included, in the order of the record's declaration. The function is put
//! in the flat model with each record input `input R r` replaced by one input per field
//! (`input Real 'r.T'[3, 3]`, `input Real 'r.w'[3]`, nested records spread as `'r.s.x'`)
//! and a protected `R r = R(T = 'r.T', w = 'r.w')` that rebuilds the record, so its body
//! runs unchanged in the evaluator. A function of hundreds of lines (Spice3's
//! `bjtNoBypassCode`) is thus compiled once, not inlined at every call.
//!
//! Reads the function's and the records' classes and the arguments; adds the flat
//! function (through `fitted_call`); records errors.

use crate::flat::{FlatExpr, ScalarType};
use crate::library::ClassId;
use crate::syntax::ast::{
    Binding, CallTarget, Causality, ClassBody, ClassDef, ComponentRef, Element, ElementKind, Expr,
    ExprKind, FunctionArg, FunctionArgs, Ident, Modification, ModificationValue, Name, NamedArg,
    RefPart, Section, Span, Subscript,
};

use super::Instantiator;
use super::expr::{Locals, Shaped};
use super::lookup::TypeRef;
use super::modifier::Scope;
use super::named_args::{Arguments, Named};
use super::operator_records::ArgType;

/// One scalar or array field of a record input: its path below the record (`s.x`), its
/// predefined type and its dimensions.
#[derive(Clone, Debug, PartialEq)]
struct Leaf {
    path: Vec<String>,
    ty: &'static str,
    dims: Vec<usize>,
    /// The full names of the records along the path (one fewer than its parts).
    records: Vec<String>,
}

/// A record argument spread over its fields: the fields and the value of each.
struct Spread {
    leaves: Vec<Leaf>,
    values: Vec<Shaped>,
}

impl<'a> Instantiator<'a> {
    /// The call of a user function with a record input, its records passed field by
    /// field; `None` when the function called has no record input (another path calls it).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn record_argument_call(
        &mut self,
        target: &'a CallTarget,
        name: &str,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
        record_field: bool,
    ) -> Option<Option<Shaped>> {
        let CallTarget::Ref(r) = target else {
            return None;
        };
        let f = self.function_class(scope, r)?;
        let inputs = self.input_types(f);
        if !inputs.iter().any(|i| matches!(i.0, ArgType::Record(_))) {
            return None;
        }
        Some(self.call_with_records(name, f, &inputs, args, scope, locals, span, record_field))
    }

    /// Whether every error recorded since `mark` is a refusal (E0405, "not supported
    /// yet"), which a run-time call of the function may not meet.
    pub(crate) fn only_refusals_since(&self, mark: usize) -> bool {
        self.errors[mark.min(self.errors.len())..]
            .iter()
            .all(|e| matches!(e.kind, super::InstErrorKind::Unsupported { .. }))
    }

    #[allow(clippy::too_many_arguments)]
    fn call_with_records(
        &mut self,
        name: &str,
        f: ClassId,
        inputs: &[(ArgType, String, bool)],
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
        record_field: bool,
    ) -> Option<Shaped> {
        if args.comprehension.is_some() {
            return self.not_here("a reduction over a function with a record input", span);
        }
        let mut spreads: Vec<(String, Spread)> = Vec::new();
        let mut arguments = Arguments::default();
        for (k, a) in args.positional.iter().enumerate() {
            let input = inputs.get(k);
            let value = self.argument_value(a, input, scope, locals, span)?;
            match value {
                Err(spread) => {
                    let input = &input?.1;
                    arguments.positional.extend(spread.values.iter().cloned());
                    spreads.push((input.clone(), spread));
                }
                Ok(shaped) => arguments.positional.push(shaped),
            }
        }
        for n in &args.named {
            let input = inputs.iter().find(|i| i.1 == n.name.name.as_str());
            match self.argument_value(&n.value, input, scope, locals, span)? {
                Err(spread) => {
                    for (leaf, value) in spread.leaves.iter().zip(&spread.values) {
                        arguments.named.push(Named {
                            name: leaf_input(&n.name.name, leaf),
                            value: value.clone(),
                            span: n.name.span,
                        });
                    }
                    spreads.push((n.name.name.to_string(), spread));
                }
                Ok(value) => arguments.named.push(Named {
                    name: n.name.name.to_string(),
                    value,
                    span: n.name.span,
                }),
            }
        }
        if let Some(missing) = inputs
            .iter()
            .find(|i| matches!(i.0, ArgType::Record(_)) && !spreads.iter().any(|s| s.0 == i.1))
        {
            let what = format!(
                "`{name}` called without its record input `{}` (its default)",
                missing.1
            );
            return self.not_here(&what, span);
        }
        if !record_field && let Some(record) = self.output_record(f) {
            return self.record_as_scalar(record, span);
        }
        if !self.check_callable(f, name, span) {
            return None;
        }
        let definition = self.with_plain_types(f, self.self_contained_function(f)?);
        let definition = self.spread_inputs(definition, &spreads)?;
        let (definition, positional) =
            self.positional_arguments(name, definition, arguments, span)?;
        let definition = self.with_package_constants(f, definition);
        self.fitted_call(f, name, definition, positional, span)
    }

    /// An argument's value: `Ok` as an expression, `Err` spread over its fields when its
    /// input is a record.
    fn argument_value(
        &mut self,
        a: &'a FunctionArg,
        input: Option<&(ArgType, String, bool)>,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Result<Shaped, Spread>> {
        let FunctionArg::Expr(e) = a else {
            return self.not_here("function partial application", span);
        };
        match input.map(|i| i.0) {
            Some(ArgType::Record(class)) => {
                let fields = self.record_fields_of(e, scope, locals)?;
                Some(Err(self.spread(class, fields, e.span)?))
            }
            _ => Some(Ok(self.translate(e, scope, locals)?)),
        }
    }

    /// The scalar fields of a record value grouped into the record's scalar and array
    /// fields (`T[1,1]` ... `T[3,3]` is the field `T` of dimensions [3, 3]).
    fn spread(
        &mut self,
        class: ClassId,
        fields: Vec<(String, FlatExpr)>,
        span: Span,
    ) -> Option<Spread> {
        let mut leaves: Vec<Leaf> = Vec::new();
        let mut values: Vec<Shaped> = Vec::new();
        for (field, value) in fields {
            let (base, index) = split_index(&field);
            if base.contains('[') {
                let what =
                    format!("the field `{field}` (an array of records) of a record argument");
                return self.not_here(&what, span);
            }
            let path: Vec<String> = base.split('.').map(str::to_string).collect();
            match leaves.last_mut() {
                Some(last) if last.path == path && index.is_some() => {
                    last.dims = index.unwrap_or_default();
                    values.last_mut()?.elements.push(value);
                }
                _ => {
                    let mut records = Vec::new();
                    let Some(ty) = self.leaf_type(class, &path, &mut records) else {
                        return self.other_record(class, base, span);
                    };
                    let dims = index.unwrap_or_default();
                    leaves.push(Leaf {
                        path,
                        ty,
                        dims,
                        records,
                    });
                    values.push(Shaped {
                        dims: Vec::new(),
                        elements: vec![value],
                    });
                }
            }
        }
        let given: Vec<&str> = leaves.iter().map(|l| l.path[0].as_str()).collect();
        if let Some((missing, _)) =
            (self.record_fields(class).into_iter()).find(|(n, _)| !given.contains(&n.as_str()))
        {
            return self.other_record(class, &missing, span);
        }
        for (leaf, value) in leaves.iter().zip(values.iter_mut()) {
            let count: usize = leaf.dims.iter().product();
            if !leaf.dims.is_empty() && count != value.elements.len() {
                let what = format!(
                    "the array field `{}` of a record argument",
                    leaf.path.join(".")
                );
                return self.not_here(&what, span);
            }
            value.dims = leaf.dims.clone();
        }
        Some(Spread { leaves, values })
    }

    /// A record argument whose fields are not those of its input's record (spec 12.6: a
    /// record argument has the fields of the input's record): `field` is one that differs.
    fn other_record<T>(&mut self, class: ClassId, field: &str, span: Span) -> Option<T> {
        let kind = super::InstErrorKind::ShapeMismatch {
            what: "a record argument".into(),
            left: format!("a record `{}`", self.library.full_name(class)),
            right: format!("a record whose field `{field}` is not one of its fields"),
        };
        self.error(kind, span);
        None
    }

    /// The predefined type of field `path` of record `class` (Real where it is not known),
    /// the nested records on the way pushed to `records`; `None`: no such field.
    fn leaf_type(
        &self,
        class: ClassId,
        path: &[String],
        records: &mut Vec<String>,
    ) -> Option<&'static str> {
        let Some((first, rest)) = path.split_first() else {
            return Some("Real");
        };
        let clauses = self.record_field_clauses(class);
        let (_, _, clause, owner) = clauses.iter().find(|c| c.0 == *first)?;
        let scalar = |s: ScalarType| match s {
            ScalarType::Integer => "Integer",
            ScalarType::Boolean => "Boolean",
            ScalarType::String => "String",
            _ => "Real",
        };
        match self.lookup.class(Some(*owner), &clause.type_name) {
            Some(TypeRef::Class(c)) if !rest.is_empty() => {
                records.push(self.library.full_name(c));
                self.leaf_type(c, rest, records)
            }
            _ if !rest.is_empty() => None,
            Some(TypeRef::Builtin(s)) => Some(scalar(s)),
            Some(TypeRef::Class(c)) => match self.lookup.predefined_base(c) {
                Some((s, _)) => Some(scalar(s)),
                None => Some("Real"),
            },
            None => Some("Real"),
        }
    }

    /// `definition` with each spread record input replaced by one input per field and a
    /// protected record bound to the constructor of those inputs.
    fn spread_inputs(
        &mut self,
        mut definition: ClassDef,
        spreads: &[(String, Spread)],
    ) -> Option<ClassDef> {
        let (ClassBody::Long { composition: c, .. } | ClassBody::Extends { composition: c, .. }) =
            &mut definition.body
        else {
            return Some(definition);
        };
        let mut protected = Vec::new();
        let mut rewrite = |list: &mut Vec<Element>| {
            let mut out = Vec::with_capacity(list.len());
            for element in list.drain(..) {
                out.extend(spread_element(element, spreads, &mut protected));
            }
            *list = out;
        };
        rewrite(&mut c.elements);
        for section in &mut c.sections {
            if let Section::Public(list) = section {
                rewrite(list);
            }
        }
        c.sections.push(Section::Protected(protected));
        Some(definition)
    }
}

/// The input standing for field `leaf` of record input `input` (a quoted identifier).
fn leaf_input(input: &str, leaf: &Leaf) -> String {
    format!("'{input}.{}'", leaf.path.join("."))
}

/// `T[2,3]` as `("T", Some([2, 3]))`; a name without a trailing subscript as itself.
fn split_index(field: &str) -> (&str, Option<Vec<usize>>) {
    let Some(open) = field.rfind('[').filter(|_| field.ends_with(']')) else {
        return (field, None);
    };
    if field[open..].contains('.') {
        return (field, None);
    }
    let index: Option<Vec<usize>> = field[open + 1..field.len() - 1]
        .split(',')
        .map(|s| s.trim().parse().ok())
        .collect();
    match index {
        Some(index) => (&field[..open], Some(index)),
        None => (field, None),
    }
}

/// One element of the function's public part: itself, or for a spread record input its
/// field inputs (the record itself moved to `protected`).
fn spread_element(
    element: Element,
    spreads: &[(String, Spread)],
    protected: &mut Vec<Element>,
) -> Vec<Element> {
    let ElementKind::Component {
        prefixes,
        clause,
        constraint,
    } = &element.kind
    else {
        return vec![element];
    };
    if clause.prefix.causality != Some(Causality::Input) {
        return vec![element];
    }
    let mut out = Vec::new();
    for decl in &clause.components {
        let Some((_, spread)) = spreads.iter().find(|s| s.0 == decl.name.name.as_str()) else {
            let mut one = clause.clone();
            one.components = vec![decl.clone()];
            out.push(component(*prefixes, one, constraint.clone(), element.span));
            continue;
        };
        let span = decl.span;
        for leaf in &spread.leaves {
            let mut field = clause.clone();
            field.type_name = name_of(leaf.ty, span);
            field.subscripts = Vec::new();
            let mut d = decl.clone();
            d.name = ident(&leaf_input(&decl.name.name, leaf), span);
            d.subscripts = (leaf.dims.iter())
                .map(|n| Subscript::Expr(Expr::new(ExprKind::Integer(n.to_string()), span)))
                .collect();
            d.modification = None;
            field.components = vec![d];
            out.push(component(*prefixes, field, None, element.span));
        }
        let mut record = clause.clone();
        record.prefix.causality = None;
        let mut d = decl.clone();
        d.modification = Some(Modification {
            arguments: None,
            binding: Some(Binding {
                assign: false,
                value: ModificationValue::Expr(constructor(
                    &clause.type_name,
                    &decl.name.name,
                    &spread.leaves,
                    span,
                )),
            }),
        });
        record.components = vec![d];
        protected.push(component(*prefixes, record, None, element.span));
    }
    out
}

fn component(
    prefixes: crate::syntax::ast::ElementPrefixes,
    clause: crate::syntax::ast::ComponentClause,
    constraint: Option<crate::syntax::ast::Constraint>,
    span: Span,
) -> Element {
    Element {
        kind: ElementKind::Component {
            prefixes,
            clause,
            constraint,
        },
        span,
    }
}

/// `R(a = 'r.a', s = S(x = 'r.s.x'))`: the record rebuilt from its field inputs, a nested
/// record by the constructor of its own class.
fn constructor(record: &Name, input: &str, leaves: &[Leaf], span: Span) -> Expr {
    let refs: Vec<(&Leaf, usize)> = leaves.iter().map(|l| (l, 0)).collect();
    nested_constructor(record.clone(), input, &refs, span)
}

/// The constructor of the record at depth `depth` of the paths of `leaves`.
fn nested_constructor(record: Name, input: &str, leaves: &[(&Leaf, usize)], span: Span) -> Expr {
    let mut named: Vec<NamedArg> = Vec::new();
    let mut k = 0;
    while k < leaves.len() {
        let (leaf, depth) = leaves[k];
        let field = &leaf.path[depth];
        if leaf.path.len() == depth + 1 {
            named.push(NamedArg {
                name: ident(field, span),
                value: FunctionArg::Expr(reference(&leaf_input(input, leaf), span)),
            });
            k += 1;
            continue;
        }
        let end = (k..leaves.len())
            .find(|&j| {
                leaves[j].0.path.get(depth) != Some(field) || leaves[j].0.path.len() == depth + 1
            })
            .unwrap_or(leaves.len());
        let inner: Vec<(&Leaf, usize)> = leaves[k..end].iter().map(|(l, d)| (*l, d + 1)).collect();
        let class = dotted_name(leaf.records.get(depth).map_or("", String::as_str), span);
        named.push(NamedArg {
            name: ident(field, span),
            value: FunctionArg::Expr(nested_constructor(class, input, &inner, span)),
        });
        k = end;
    }
    let function = CallTarget::Ref(ComponentRef {
        global: record.global,
        parts: (record.parts.iter())
            .map(|p| RefPart {
                ident: p.clone(),
                subscripts: Vec::new(),
            })
            .collect(),
        span,
    });
    let args = FunctionArgs {
        positional: Vec::new(),
        named,
        comprehension: None,
    };
    Expr::new(
        ExprKind::Call {
            function,
            args: Box::new(args),
        },
        span,
    )
}

fn dotted_name(full: &str, span: Span) -> Name {
    Name {
        global: false,
        parts: full.split('.').map(|p| ident(p, span)).collect(),
        span,
    }
}

fn reference(name: &str, span: Span) -> Expr {
    let r = ComponentRef {
        global: false,
        parts: vec![RefPart {
            ident: ident(name, span),
            subscripts: Vec::new(),
        }],
        span,
    };
    Expr::new(ExprKind::Ref(r), span)
}

fn ident(name: &str, span: Span) -> Ident {
    Ident {
        name: name.into(),
        span,
    }
}

fn name_of(ty: &str, span: Span) -> Name {
    Name {
        global: false,
        parts: vec![ident(ty, span)],
        span,
    }
}
