//! A function that takes or returns operator records inlined into flat expressions: its
//! inputs bound to the arguments' values (a record as its scalar fields), its outputs and
//! protected variables to their bindings or modifiers (`output Complex c(re = re, im =
//! im)`), then its algorithm run symbolically: an assignment replaces a variable's value
//! by the flat expression of its right-hand side, an if-statement becomes if-expressions
//! of the values its branches leave. The first output's value is the call's value.
//! Loops, `when`, `return` and array variables are refused (E0405); `assert` statements
//! are not checked in an inlined body.
//!
//! The function's declarations and algorithms are those of its self-contained definition,
//! bases (a `redeclare function extends`, an `extends`) first
//! (`operator_records_inline_parts`).
//!
//! Reads the function's class; records errors; adds nothing to the flat model.

use crate::flat::FlatExpr;
use crate::library::ClassId;
use crate::syntax::ast::{
    Argument, Causality, ComponentDecl, ComponentRef, Element, ElementKind, Expr,
    ModificationValue, Span, Statement, StatementKind,
};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::modifier::Scope;
use super::operator_records::{ArgType, Value, known_condition};
use super::operator_records_inline_parts::UnsplitBase;
use super::records::default_of;

/// How deep inlined calls may nest (a recursive function stops here).
const MAX_INLINE_DEPTH: usize = 24;

impl<'a> Instantiator<'a> {
    /// The value of the first output of `f` called with these arguments.
    pub(crate) fn inline_function(
        &mut self,
        f: ClassId,
        positional: Vec<Value>,
        named: Vec<(String, Value)>,
        locals: &Locals,
        span: Span,
    ) -> Option<Value> {
        let name = self.library.full_name(f);
        if locals.depth >= MAX_INLINE_DEPTH {
            let what = format!(
                "`{name}`: calls on operator records nested deeper than {MAX_INLINE_DEPTH} (recursion)"
            );
            return self.not_here(&what, span);
        }
        let parts = match self.inline_parts(f) {
            Ok(parts) if !parts.external => parts,
            Ok(_) => {
                let what =
                    format!("`{name}`, a function without an algorithm, on operator records");
                return self.not_here(&what, span);
            }
            Err(UnsplitBase(base)) => {
                let what = format!(
                    "`{name}`, whose base `{base}` is modified or not found, inlined for operator records"
                );
                return self.not_here(&what, span);
            }
        };
        let mut env = Locals {
            depth: locals.depth + 1,
            ..Locals::default()
        };
        let scope = Scope {
            instance: None,
            class: f,
        };
        let output =
            self.bind_declarations(f, &parts.elements, positional, named, &mut env, span)?;
        for statements in parts.algorithms {
            self.run_statements(statements, &mut env, scope, &name)?;
        }
        (env.values.iter().rev())
            .find(|(n, _)| *n == output)
            .map(|(_, v)| v.clone())
    }

    /// Binds the inputs, outputs and protected variables of `f` (its `elements`) in `env`;
    /// the name of the first output.
    fn bind_declarations(
        &mut self,
        f: ClassId,
        elements: &[(&'a Element, bool)],
        positional: Vec<Value>,
        mut named: Vec<(String, Value)>,
        env: &mut Locals,
        span: Span,
    ) -> Option<String> {
        let name = self.library.full_name(f);
        let scope = Scope {
            instance: None,
            class: f,
        };
        let given = positional.len();
        let mut positional = positional.into_iter();
        let (mut output, mut inputs, mut missing) = (None, 0, Vec::new());
        for &(element, _) in elements {
            let ElementKind::Component { clause, .. } = &element.kind else {
                continue;
            };
            let ty = self.clause_type(f, clause);
            let causality = clause.prefix.causality;
            for d in &clause.components {
                if !d.subscripts.is_empty() || !clause.subscripts.is_empty() {
                    let what = format!(
                        "the array `{}` of `{name}`, a function inlined for operator records",
                        d.name.name
                    );
                    return self.not_here(&what, d.span);
                }
                let value = if causality == Some(Causality::Input) {
                    inputs += 1;
                    let argument = positional
                        .next()
                        .or_else(|| take_named(&mut named, &d.name.name));
                    match (argument, default_of(d)) {
                        (Some(v), _) => v,
                        (None, Some(e)) => self.declared_value(e, ty, scope, env)?,
                        (None, None) => {
                            missing.push(d.name.name.to_string());
                            Value::Scalar(None)
                        }
                    }
                } else {
                    if causality == Some(Causality::Output) && output.is_none() {
                        output = Some(d.name.name.to_string());
                    }
                    self.op_initial_value(d, ty, scope, env)?
                };
                env.values.push((d.name.name.to_string(), value));
            }
        }
        self.check_call(&name, given, inputs, missing, named, span)?;
        match output {
            Some(o) => Some(o.to_string()),
            None => self.not_here(
                &format!("`{name}`, a function without an output, inlined"),
                span,
            ),
        }
    }

    fn check_call(
        &mut self,
        name: &str,
        given: usize,
        inputs: usize,
        missing: Vec<String>,
        named: Vec<(String, Value)>,
        span: Span,
    ) -> Option<()> {
        let function = name.to_string();
        if given > inputs {
            let kind = InstErrorKind::TooManyArguments {
                function,
                given,
                inputs,
            };
            self.error(kind, span);
            return None;
        }
        if let Some((argument, _)) = named.into_iter().next() {
            let kind = InstErrorKind::UnknownArgument {
                function,
                name: argument,
                suggestions: Vec::new(),
            };
            self.error(kind, span);
            return None;
        }
        if !missing.is_empty() {
            self.error(InstErrorKind::MissingArguments { function, missing }, span);
            return None;
        }
        Some(())
    }

    /// The value of a binding `e` of a variable of type `ty`.
    fn declared_value(
        &mut self,
        e: &'a Expr,
        ty: ArgType,
        scope: Scope,
        env: &Locals,
    ) -> Option<Value> {
        self.op_value_of(e, ty, scope, env)
    }

    /// An output's or a protected variable's value before the algorithm: its binding, or
    /// for a record its fields' modifiers and defaults (unset where it has none).
    fn op_initial_value(
        &mut self,
        d: &'a ComponentDecl,
        ty: ArgType,
        scope: Scope,
        env: &Locals,
    ) -> Option<Value> {
        if let Some(e) = default_of(d) {
            return self.declared_value(e, ty, scope, env);
        }
        let ArgType::Record(class) = ty else {
            return Some(Value::Scalar(None));
        };
        let leaves = self.record_leaves(class, d.span)?;
        let own = Scope {
            instance: None,
            class,
        };
        let defaults = self.record_fields(class);
        let mut fields = Vec::with_capacity(leaves.len());
        for leaf in leaves {
            let modified = field_modifier(d, &leaf);
            let x = match modified {
                Some(e) => Some(self.translate_scalar(e, scope, env)?),
                None => match defaults
                    .iter()
                    .find(|(n, _)| *n == leaf)
                    .and_then(|(_, f)| default_of(f))
                {
                    Some(e) => Some(self.translate_scalar(e, own, &Locals::default())?),
                    None => None,
                },
            };
            fields.push((leaf, x));
        }
        Some(Value::Record { class, fields })
    }

    fn run_statements(
        &mut self,
        statements: &'a [Statement],
        env: &mut Locals,
        scope: Scope,
        function: &str,
    ) -> Option<()> {
        for s in statements {
            match &s.kind {
                StatementKind::Assign { target, value } => {
                    self.assign(target, value, env, scope)?
                }
                StatementKind::If {
                    branches,
                    otherwise,
                } => self.run_if(branches, otherwise.as_deref(), env, scope, function)?,
                StatementKind::Call { function: f, .. }
                    if f.parts.len() == 1 && f.parts[0].ident.name == "assert" => {}
                other => {
                    let what = format!(
                        "{} in `{function}`, a function inlined for operator records",
                        statement_words(other)
                    );
                    return self.not_here(&what, s.span);
                }
            }
        }
        Some(())
    }

    fn assign(
        &mut self,
        target: &'a ComponentRef,
        value: &'a Expr,
        env: &mut Locals,
        scope: Scope,
    ) -> Option<()> {
        if target.parts.iter().any(|p| !p.subscripts.is_empty()) {
            return self.not_here(
                "an assignment to an element in an inlined function",
                target.span,
            );
        }
        let name = &target.parts[0].ident.name;
        let Some(at) = env.values.iter().rposition(|(n, _)| n == name) else {
            self.unknown_name(name, Some(scope.class), target.span);
            return None;
        };
        let leaf: Vec<&str> = target.parts[1..]
            .iter()
            .map(|p| p.ident.name.as_str())
            .collect();
        let leaf = leaf.join(".");
        let new = match env.values[at].1.clone() {
            Value::Scalar(_) if leaf.is_empty() => {
                Value::Scalar(Some(self.translate_scalar(value, scope, env)?))
            }
            Value::Record { class, .. } if leaf.is_empty() => {
                self.op_value_of(value, ArgType::Record(class), scope, env)?
            }
            Value::Record { class, mut fields } => {
                let x = self.translate_scalar(value, scope, env)?;
                match fields.iter_mut().find(|(n, _)| *n == leaf) {
                    Some(slot) => slot.1 = Some(x),
                    None => {
                        return self
                            .pick_field(Vec::new(), &[leaf], target.span)
                            .map(|_| ());
                    }
                }
                Value::Record { class, fields }
            }
            Value::Scalar(_) => return self.not_here("a field of a scalar assigned", target.span),
        };
        env.values[at].1 = new;
        Some(())
    }

    /// An if-statement: each branch run on a copy of the values, then every value the
    /// if-expression of the branches' values (a condition known to be true or false picks).
    fn run_if(
        &mut self,
        branches: &'a [(Expr, Vec<Statement>)],
        otherwise: Option<&'a [Statement]>,
        env: &mut Locals,
        scope: Scope,
        function: &str,
    ) -> Option<()> {
        let mut arms: Vec<(FlatExpr, Locals)> = Vec::new();
        let mut rest: Option<Locals> = None;
        for (condition, body) in branches {
            let c = self.translate_scalar(condition, scope, env)?;
            match known_condition(&c) {
                Some(false) => continue,
                Some(true) => {
                    let mut taken = env.clone();
                    self.run_statements(body, &mut taken, scope, function)?;
                    rest = Some(taken);
                    break;
                }
                None => {
                    let mut arm = env.clone();
                    self.run_statements(body, &mut arm, scope, function)?;
                    arms.push((c, arm));
                }
            }
        }
        let rest = match rest {
            Some(r) => r,
            None => {
                let mut r = env.clone();
                if let Some(o) = otherwise {
                    self.run_statements(o, &mut r, scope, function)?;
                }
                r
            }
        };
        for (k, slot) in env.values.iter_mut().enumerate() {
            let values: Vec<(&FlatExpr, &Value)> =
                arms.iter().map(|(c, e)| (c, &e.values[k].1)).collect();
            slot.1 = merge(&values, &rest.values[k].1);
        }
        Some(())
    }

    /// The scalar field names of a record class (`re`, `b.c`).
    fn record_leaves(&mut self, class: ClassId, span: Span) -> Option<Vec<String>> {
        self.class_leaves(class, "", 0, span)
    }
}

fn take_named(named: &mut Vec<(String, Value)>, name: &str) -> Option<Value> {
    let at = named.iter().position(|(n, _)| n == name)?;
    Some(named.remove(at).1)
}

/// The binding of a field in a declaration's modification: `re` in `c(re = x)`.
fn field_modifier<'a>(d: &'a ComponentDecl, leaf: &str) -> Option<&'a Expr> {
    let arguments = d.modification.as_ref()?.arguments.as_ref()?;
    arguments.arguments.iter().find_map(|a| match a {
        Argument::Modify(m) if m.name.dotted() == leaf => {
            match &m.modification.as_ref()?.binding.as_ref()?.value {
                ModificationValue::Expr(e) => Some(e),
                ModificationValue::Break(_) => None,
            }
        }
        _ => None,
    })
}

/// One value from the branches of an if-statement: the same expression where all agree,
/// else an if-expression; unset where a branch leaves it unset.
fn merge(arms: &[(&FlatExpr, &Value)], otherwise: &Value) -> Value {
    let pick = |get: &dyn Fn(&Value) -> Option<FlatExpr>| -> Option<FlatExpr> {
        let last = get(otherwise)?;
        let mut branches = Vec::with_capacity(arms.len());
        for (c, v) in arms {
            branches.push(((*c).clone(), get(v)?));
        }
        if branches.iter().all(|(_, x)| *x == last) {
            return Some(last);
        }
        Some(FlatExpr::If {
            branches,
            otherwise: Box::new(last),
        })
    };
    match otherwise {
        Value::Scalar(_) => Value::Scalar(pick(&|v| match v {
            Value::Scalar(x) => x.clone(),
            Value::Record { .. } => None,
        })),
        Value::Record { class, fields } => {
            let merged = fields
                .iter()
                .enumerate()
                .map(|(k, (name, _))| {
                    let x = pick(&|v| match v {
                        Value::Record { fields, .. } => fields.get(k).and_then(|f| f.1.clone()),
                        Value::Scalar(_) => None,
                    });
                    (name.clone(), x)
                })
                .collect();
            Value::Record {
                class: *class,
                fields: merged,
            }
        }
    }
}

fn statement_words(kind: &StatementKind) -> &'static str {
    match kind {
        StatementKind::For { .. } => "a `for` loop",
        StatementKind::While { .. } => "a `while` loop",
        StatementKind::When { .. } => "a `when` statement",
        StatementKind::Return => "`return`",
        StatementKind::Break => "`break`",
        StatementKind::MultiAssign { .. } => "an assignment of several outputs",
        StatementKind::Call { .. } => "a function call statement",
        _ => "this statement",
    }
}
