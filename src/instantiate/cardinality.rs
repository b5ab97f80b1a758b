//! `cardinality(c)` (spec 3.7.4.3, deprecated, still used by Modelica.StateGraph and
//! Modelica.Fluid): the number of connect equations connector `c` occurs in, those of the
//! class where it is written (`connect(c, d)`) and those of the class around the component
//! (`connect(a.c, d)` in the parent of `a`). An array connector connected whole
//! (`connect(a.c, b.c)`) counts for each of its elements. The value is an Integer known
//! when compiling, so it may stand in asserts and in the conditions of if-equations
//! (`if cardinality(p) == 0 then ... end if`).
//!
//! A connect inside a for-equation counts once for each value of the loop index that makes
//! it name `c`; one inside an if-equation only in the branch its conditions (known when
//! compiling) choose. A subscript, range or condition that cannot be evaluated is an error
//! naming it; so is an argument that is not a connector (E0408).
//!
//! Reads the instance tree (each instance's equations, the AST of its class and bases) and
//! evaluates subscripts, ranges and conditions through `tree_env`; changes nothing.

use crate::eval::Value;
use crate::flat::{FlatExpr, Literal};
use crate::syntax::ast::{ComponentRef, Equation, EquationKind, ForIndex, Subscript};

use super::Instantiator;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;
use super::tree::{InstanceId, InstanceKind};

/// One part of a connector's path: a name and the values of its subscripts.
pub(crate) type PathPart = (String, Vec<i64>);

impl<'a> Instantiator<'a> {
    /// `cardinality(c)` in an expression written in `scope`: its value as an Integer
    /// literal, or `None` with the error recorded.
    pub(crate) fn cardinality_call(
        &mut self,
        args: &'a crate::syntax::ast::FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: crate::syntax::ast::Span,
    ) -> Option<Shaped> {
        use crate::syntax::ast::{ExprKind, FunctionArg};
        let connector = match (args.positional.as_slice(), args.named.is_empty()) {
            ([FunctionArg::Expr(e)], true) => match &e.kind {
                ExprKind::Ref(r) => Some(r),
                _ => None,
            },
            _ => None,
        };
        let (Some(r), Some(instance)) = (connector, scope.instance) else {
            return self.not_a_connector("an expression that is not a component", span);
        };
        let mut path = Vec::with_capacity(r.parts.len());
        for part in &r.parts {
            let mut values = Vec::with_capacity(part.subscripts.len());
            for sub in &part.subscripts {
                let Subscript::Expr(e) = sub else {
                    return self.not_a_connector("a slice `:` of connectors", span);
                };
                values.push(self.structural_integer(e, scope, locals, "a subscript")?);
            }
            path.push((part.ident.name.to_string(), values));
        }
        if !self.names_connector(instance, &path) {
            return self.not_a_connector(&r_text(r), span);
        }
        match self.cardinality_of(instance, &path) {
            Ok(n) => Some(Shaped::scalar(FlatExpr::Literal(Literal::Integer(n)))),
            Err(what) => self.not_here(&what, span),
        }
    }

    fn not_a_connector<T>(&mut self, what: &str, span: crate::syntax::ast::Span) -> Option<T> {
        let name = format!("{what}` in `cardinality(...)");
        self.error(super::error::InstErrorKind::NotAConnector { name }, span);
        None
    }

    /// Whether `path` (from instance `instance`) names a connector instance.
    pub(crate) fn names_connector(&self, instance: InstanceId, path: &[PathPart]) -> bool {
        let mut at = instance;
        for (name, subscripts) in path {
            let text = match subscripts.as_slice() {
                [] => name.clone(),
                s => format!("{name}{}", subscript_text(s)),
            };
            let found = self
                .instance(at)
                .by_name
                .get(name.as_str())
                .and_then(|ids| {
                    ids.iter()
                        .copied()
                        .find(|&id| self.instance(id).name == text)
                        .or_else(|| ids.first().copied().filter(|_| subscripts.is_empty()))
                });
            let Some(next) = found else { return false };
            at = next;
        }
        matches!(
            self.instance(at).kind,
            InstanceKind::Composite {
                connector: true,
                ..
            }
        )
    }

    /// The number of connect equations naming connector `path` of `instance`: its own
    /// and its parent's.
    pub(crate) fn cardinality_of(
        &self,
        instance: InstanceId,
        path: &[PathPart],
    ) -> Result<i64, String> {
        let mut count = self.connects_naming(instance, path)?;
        if let Some(parent) = self.instance(instance).parent {
            let mut outside = vec![own_part(&self.instance(instance).name)];
            outside.extend(path.iter().cloned());
            count += self.connects_naming(parent, &outside)?;
        }
        Ok(count)
    }

    fn connects_naming(&self, owner: InstanceId, path: &[PathPart]) -> Result<i64, String> {
        let sources: Vec<_> = (self.instance(owner).equations.iter())
            .map(|s| (s.equations, s.class))
            .collect();
        let mut count = 0;
        for (equations, class) in sources {
            let scope = Scope {
                instance: Some(owner),
                class,
            };
            count += self.count_in(equations, scope, &Locals::default(), path)?;
        }
        Ok(count)
    }

    fn count_in(
        &self,
        equations: &[Equation],
        scope: Scope,
        locals: &Locals,
        path: &[PathPart],
    ) -> Result<i64, String> {
        let mut count = 0;
        for eq in equations.iter().filter(|e| mentions(e, &path[0].0)) {
            count += match &eq.kind {
                EquationKind::Connect { from, to } => {
                    i64::from(self.ref_matches(from, scope, locals, path)?)
                        + i64::from(self.ref_matches(to, scope, locals, path)?)
                }
                EquationKind::For { indices, body } => {
                    self.count_in_for(indices, body, scope, locals, path)?
                }
                EquationKind::If {
                    branches,
                    otherwise,
                } => match self.chosen_branch(branches, otherwise, scope, locals)? {
                    Some(body) => self.count_in(body, scope, locals, path)?,
                    None => 0,
                },
                _ => 0,
            };
        }
        Ok(count)
    }

    fn count_in_for(
        &self,
        indices: &[ForIndex],
        body: &[Equation],
        scope: Scope,
        locals: &Locals,
        path: &[PathPart],
    ) -> Result<i64, String> {
        let Some((first, rest)) = indices.split_first() else {
            return self.count_in(body, scope, locals, path);
        };
        let Some(range) = &first.range else {
            return Err("cardinality with a connect in a for-loop without a range".into());
        };
        let values = match self.evaluate_quietly(range, scope, locals) {
            Ok(v) => integers(&v),
            Err(_) => None,
        };
        let Some(values) = values else {
            return Err(
                "cardinality with a connect in a for-loop whose range is not known when compiling"
                    .into(),
            );
        };
        let mut count = 0;
        for v in values {
            let mut inner = locals.clone();
            inner.indices.push((first.name.name.to_string(), v));
            count += self.count_in_for(rest, body, scope, &inner, path)?;
        }
        Ok(count)
    }

    fn chosen_branch<'e>(
        &self,
        branches: &'e [(crate::syntax::ast::Expr, Vec<Equation>)],
        otherwise: &'e Option<Vec<Equation>>,
        scope: Scope,
        locals: &Locals,
    ) -> Result<Option<&'e [Equation]>, String> {
        for (condition, body) in branches {
            match self.evaluate_quietly(condition, scope, locals) {
                Ok(Value::Boolean(true)) => return Ok(Some(body)),
                Ok(Value::Boolean(false)) => {}
                _ => {
                    return Err(
                        "cardinality with a connect in an if-equation whose condition is not known when compiling"
                            .into(),
                    );
                }
            }
        }
        Ok(otherwise.as_deref())
    }

    /// Whether connect argument `r` names `path` (or an array holding it, or an element of it).
    fn ref_matches(
        &self,
        r: &ComponentRef,
        scope: Scope,
        locals: &Locals,
        path: &[PathPart],
    ) -> Result<bool, String> {
        if r.global || r.parts.len() != path.len() {
            return Ok(false);
        }
        if r.parts
            .iter()
            .zip(path)
            .any(|(p, (n, _))| p.ident.name != *n)
        {
            return Ok(false);
        }
        for (part, (_, wanted)) in r.parts.iter().zip(path) {
            if wanted.is_empty() {
                continue;
            }
            for (sub, want) in part.subscripts.iter().zip(wanted) {
                let Subscript::Expr(e) = sub else { continue };
                let values = match self.evaluate_quietly(e, scope, locals) {
                    Ok(v) => integers(&v),
                    Err(_) => None,
                };
                let Some(values) = values else {
                    return Err(format!(
                        "cardinality of a connector connected in `connect({}, ...)` whose subscript is not known when compiling",
                        r_text(r)
                    ));
                };
                if !values.contains(want) {
                    return Ok(false);
                }
            }
        }
        Ok(true)
    }
}

/// Whether equation `e` is or holds a connect whose first name is `first`.
fn mentions(e: &Equation, first: &str) -> bool {
    match &e.kind {
        EquationKind::Connect { from, to } => [from, to]
            .iter()
            .any(|r| r.parts.first().is_some_and(|p| p.ident.name == first)),
        EquationKind::For { body, .. } => body.iter().any(|e| mentions(e, first)),
        EquationKind::If {
            branches,
            otherwise,
        } => {
            branches
                .iter()
                .flat_map(|(_, b)| b)
                .any(|e| mentions(e, first))
                || otherwise.iter().flatten().any(|e| mentions(e, first))
        }
        _ => false,
    }
}

/// The Integers of a value: one, or the elements of a vector (a range `1:3`).
fn integers(v: &Value) -> Option<Vec<i64>> {
    match v {
        Value::Integer(i) => Some(vec![*i]),
        Value::Array(a) => a
            .elements()
            .iter()
            .map(|e| match e {
                Value::Integer(i) => Some(*i),
                _ => None,
            })
            .collect(),
        _ => None,
    }
}

/// A connector reference whose subscripts are Integer literals as a path.
pub(crate) fn literal_path(r: &ComponentRef) -> Option<Vec<PathPart>> {
    use crate::syntax::ast::ExprKind;
    let part = |p: &crate::syntax::ast::RefPart| {
        let values = p.subscripts.iter().map(|s| match s {
            Subscript::Expr(e) => match &e.kind {
                ExprKind::Integer(text) => text.parse().ok(),
                _ => None,
            },
            Subscript::All(_) => None,
        });
        Some((
            p.ident.name.to_string(),
            values.collect::<Option<Vec<i64>>>()?,
        ))
    };
    r.parts.iter().map(part).collect()
}

/// `step[2, 1]` as its name and subscripts.
fn own_part(name: &str) -> PathPart {
    match name.split_once('[') {
        Some((ident, rest)) => {
            let values = rest
                .trim_end_matches(']')
                .split(',')
                .filter_map(|s| s.trim().parse().ok())
                .collect();
            (ident.to_string(), values)
        }
        None => (name.to_string(), Vec::new()),
    }
}

fn subscript_text(values: &[i64]) -> String {
    let inner: Vec<String> = values.iter().map(i64::to_string).collect();
    format!("[{}]", inner.join(","))
}

fn r_text(r: &ComponentRef) -> String {
    let parts: Vec<&str> = r.parts.iter().map(|p| p.ident.name.as_str()).collect();
    parts.join(".")
}
