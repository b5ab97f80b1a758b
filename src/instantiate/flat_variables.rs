//! Scalar instances -> flat variables, with their attributes and bindings.
//!
//! Reads the instance tree; adds every scalar instance to the flat model in tree order
//! (declaration order, inherited elements first), first all of them, then their attributes
//! and bindings, which may refer to any of them.

use crate::flat::{self, Attributes, Connection, Origin, ScalarType, StateSelect, Variable};
use crate::syntax::ast::{self, ExprKind, Variability};

use super::Instantiator;
use super::expr::Locals;
use super::modifier::{ModValue, Modifier};
use super::tree::{InstanceId, InstanceKind};

impl<'a> Instantiator<'a> {
    pub(crate) fn emit_variables(&mut self) {
        self.tree.var_of = vec![None; self.tree.instances.len()];
        for k in 0..self.tree.instances.len() {
            let id = InstanceId(k as u32);
            if let InstanceKind::Scalar(ty) = self.instance(id).kind.clone() {
                let variable = self.bare_variable(id, ty);
                self.tree.var_of[k] = Some(self.flat.model.add_variable(variable));
            }
        }
        self.construct_external_objects();
        for k in 0..self.tree.instances.len() {
            if let Some(v) = self.tree.var_of[k] {
                let mut modifier = self.tree.instances[k].modifier.clone();
                let fixed = self
                    .structural_values
                    .borrow()
                    .get(&InstanceId(k as u32))
                    .and_then(literal);
                if fixed.is_some() {
                    // A structural parameter: its binding was evaluated; the value stands.
                    modifier.value = None;
                }
                self.fill_variable(v, &modifier);
                if fixed.is_some() {
                    self.flat.model.variables[v.0 as usize].binding = fixed;
                }
            }
        }
    }

    fn bare_variable(&self, id: InstanceId, ty: ScalarType) -> Variable {
        let instance = self.instance(id);
        let variability = match (instance.prefix.variability, &ty) {
            (Some(Variability::Constant), _) => flat::Variability::Constant,
            (Some(Variability::Parameter), _) => flat::Variability::Parameter,
            (Some(Variability::Discrete), _)
            | (None, ScalarType::Integer | ScalarType::Boolean | ScalarType::String) => {
                flat::Variability::Discrete
            }
            (None, _) => flat::Variability::Continuous,
        };
        let connection = match instance.prefix.connection {
            Some(ast::Connection::Flow) => Connection::Flow,
            Some(ast::Connection::Stream) => Connection::Stream,
            None => Connection::Potential,
        };
        let top_level = instance
            .parent
            .is_some_and(|p| self.instance(p).parent.is_none());
        let component = instance
            .parent
            .map(|p| self.instance(p).path.clone())
            .unwrap_or_default();
        Variable {
            name: instance.path.clone(),
            variability,
            ty,
            attributes: Attributes::default(),
            binding: None,
            causality: if top_level {
                instance.prefix.causality
            } else {
                None
            },
            connection,
            description: instance.description.clone(),
            origin: Origin {
                component,
                span: instance.span,
            },
        }
    }

    fn fill_variable(&mut self, v: flat::VarId, modifier: &Modifier<'a>) {
        for (construct, span) in &modifier.unsupported {
            self.unsupported(construct, *span);
        }
        for (name, span) in &modifier.final_violations {
            self.error(
                super::InstErrorKind::FinalModified { name: name.clone() },
                *span,
            );
        }
        let binding = modifier.value.as_ref().and_then(|m| self.element_value(m));
        let mut attributes = Attributes::default();
        for (name, child, span) in &modifier.children {
            let Some(value) = &child.value else { continue };
            let text = string_literal(value.expr);
            match name.as_str() {
                "quantity" => attributes.quantity = text,
                "unit" => attributes.unit = text,
                "displayUnit" => attributes.display_unit = text,
                "fixed" => attributes.fixed = self.boolean(value.expr, value.scope),
                "stateSelect" => attributes.state_select = self.state_select(value),
                "min" | "max" | "start" | "nominal" => {
                    let e = self.element_value(value);
                    match name.as_str() {
                        "min" => attributes.min = e,
                        "max" => attributes.max = e,
                        "start" => attributes.start = e,
                        _ => attributes.nominal = e,
                    }
                }
                _ => {
                    let known = super::resolve::ATTRIBUTES
                        .iter()
                        .map(|a| a.to_string())
                        .collect::<Vec<_>>();
                    let suggestions =
                        super::error::suggestions(name, known.iter().map(String::as_str));
                    let class = format!("{:?}", self.flat.model.variable(v).ty);
                    let kind = super::InstErrorKind::UnknownModifier {
                        name: name.clone(),
                        class,
                        suggestions,
                    };
                    self.error(kind, *span);
                }
            }
        }
        let variable = &mut self.flat.model.variables[v.0 as usize];
        variable.binding = binding;
        variable.attributes = attributes;
    }

    /// A modifier's value for one scalar: the whole expression's value, or the element it
    /// picks from an array expression (translated once per expression).
    fn element_value(&mut self, m: &ModValue<'a>) -> Option<flat::FlatExpr> {
        if !m.field.is_empty() {
            return self.field_value(m);
        }
        if m.pick.is_empty() {
            return self.translate_scalar(m.expr, m.scope, &Locals::default());
        }
        let key = (
            m.expr as *const ast::Expr as usize,
            m.scope.instance,
            m.scope.class,
        );
        let shaped = match self.flat.element_cache.get(&key) {
            Some(known) => known.clone(),
            None => {
                let shaped = self.translate(m.expr, m.scope, &Locals::default());
                self.flat.element_cache.insert(key, shaped.clone());
                shaped
            }
        }?;
        if shaped.dims.is_empty() {
            // `phi[m] = f(m)`, `f` with an array output: element `pick` of that output.
            let scalar = shaped.into_scalar()?;
            let element = self.array_output_element(&scalar, &m.pick, m.expr.span);
            return element.or(Some(scalar));
        }
        if shaped.dims != m.dims {
            let kind = super::InstErrorKind::ShapeMismatch {
                what: "the value and the declared size".into(),
                left: shaped.shape_text(),
                right: format!("an array {}", crate::eval::dims_text(&m.dims)),
            };
            self.error(kind, m.expr.span);
            return None;
        }
        let at = m
            .pick
            .iter()
            .zip(&m.dims)
            .fold(0, |acc, (i, d)| acc * d + (i - 1));
        shaped.elements.get(at).cloned()
    }

    fn boolean(&mut self, e: &'a ast::Expr, scope: super::modifier::Scope) -> Option<bool> {
        match self.structural(e, scope, &Locals::default(), "the `fixed` attribute")? {
            crate::eval::Value::Boolean(b) => Some(b),
            _ => None,
        }
    }
}

/// A scalar value as a flat literal.
pub(crate) fn literal(value: &crate::eval::Value) -> Option<crate::flat::FlatExpr> {
    use crate::eval::Value;
    use crate::flat::{FlatExpr, Literal};
    Some(FlatExpr::Literal(match value {
        Value::Real(x) => Literal::Real(*x),
        Value::Integer(i) => Literal::Integer(*i),
        Value::Boolean(b) => Literal::Boolean(*b),
        Value::String(s) => Literal::String(s.clone()),
        Value::Enum {
            type_name,
            index,
            literal,
        } => Literal::Enum {
            type_name: type_name.clone(),
            literal: literal.clone(),
            index: *index,
        },
        _ => return None,
    }))
}

fn string_literal(e: &ast::Expr) -> Option<String> {
    match &e.kind {
        ExprKind::String(s) => Some(s.raw.clone()),
        _ => None,
    }
}

impl<'a> Instantiator<'a> {
    /// The value of a `stateSelect` modifier: a literal `StateSelect.prefer`, or a parameter
    /// expression of type `StateSelect` (`stateSelect = stateSelect` in the Standard
    /// Library's components), evaluated now.
    fn state_select(&mut self, value: &ModValue<'a>) -> Option<StateSelect> {
        let locals = Locals::default();
        let what = "the `stateSelect` attribute";
        match self.structural(value.expr, value.scope, &locals, what)? {
            crate::eval::Value::Enum {
                type_name, literal, ..
            } if type_name == "StateSelect" => state_select(&literal),
            other => {
                let kind = super::InstErrorKind::WrongArgument {
                    function: "stateSelect".into(),
                    expected: "a `StateSelect` value".into(),
                    found: other.type_text(),
                };
                self.error(kind, value.expr.span);
                None
            }
        }
    }
}

fn state_select(literal: &str) -> Option<StateSelect> {
    Some(match literal {
        "never" => StateSelect::Never,
        "avoid" => StateSelect::Avoid,
        "default" => StateSelect::Default,
        "prefer" => StateSelect::Prefer,
        "always" => StateSelect::Always,
        _ => return None,
    })
}
