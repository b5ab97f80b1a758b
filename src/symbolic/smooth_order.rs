//! The derivative function of a function with `smoothOrder >= 1` and no `derivative`
//! annotation (spec 12.7.2, 18.3), made by forward-mode differentiation of its algorithm:
//! every Real variable `v` gets a dual `der_v`; each assignment `v := e` becomes
//! `der_v := tangent(e); v := e` (the tangent reads the values before the assignment), and
//! `if`, `for` and `while` keep their conditions and ranges, which do not depend on the
//! duals. The result is the exact derivative of the algorithm along the path it takes, which
//! is the derivative of the function wherever the path does not change nearby — what
//! `smoothOrder` promises (the function is n times continuously differentiable).
//!
//! The derivative function takes the inputs, then the duals of the Real inputs, and returns
//! the duals of the Real outputs (spec 12.7.1), the original outputs becoming protected. It
//! has `smoothOrder = n - 1`, so its own calls are differentiated the same way in turn.
//!
//! Reads a flat function's definition (types made plain by instantiation); produces a new
//! definition, or `None` for a body outside what this handles (another user function
//! called, records, a tuple assignment, `extends`, an external body).

use super::smooth_order_expr::{Duals, Tangent, tangent};
use crate::syntax::ast::{
    Argument, Binding, Causality, ClassBody, ClassDef, ClassModification, ComponentClause,
    Composition, Element, ElementKind, Expr, ExprKind, Ident, Modification, ModificationValue,
    Name, Section, Statement, StatementKind,
};

/// The `smoothOrder` of a function's annotation, if written as a number.
pub fn smooth_order(def: &ClassDef) -> Option<f64> {
    let annotation = def.composition()?.annotation.as_ref()?;
    annotation.arguments.iter().find_map(|a| {
        let Argument::Modify(m) = a else { return None };
        if m.name.dotted() != "smoothOrder" {
            return None;
        }
        let binding = m.modification.as_ref()?.binding.as_ref()?;
        let ModificationValue::Expr(e) = &binding.value else {
            return None;
        };
        match &e.kind {
            ExprKind::Integer(t) | ExprKind::Real(t) => t.parse().ok(),
            _ => None,
        }
    })
}

/// The variables of the body: names, and the duals of the Real ones.
struct Names {
    all: Vec<String>,
    duals: Vec<(String, String)>,
}

impl Duals for Names {
    fn dual(&self, name: &str) -> Option<String> {
        self.duals
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, d)| d.clone())
    }
}

impl Names {
    fn fresh(&mut self, name: &str) -> String {
        let mut dual = format!("der_{name}");
        while self.all.contains(&dual) {
            dual.push('_');
        }
        self.all.push(dual.clone());
        self.duals.push((name.to_string(), dual.clone()));
        dual
    }
}

/// One declaration of the body, with where it stands.
struct Declaration<'a> {
    clause: &'a ComponentClause,
    protected: bool,
}

/// The derivative function of `def`, named `name` (its last part is the class name).
pub fn derivative_function(def: &ClassDef, name: &str) -> Option<ClassDef> {
    let ClassBody::Long {
        composition,
        description,
        ..
    } = &def.body
    else {
        return None;
    };
    if composition.external.is_some() {
        return None;
    }
    let declarations = declarations(composition)?;
    let mut names = Names {
        all: declarations
            .iter()
            .flat_map(|d| d.clause.components.iter().map(|c| c.name.name.to_string()))
            .collect(),
        duals: Vec::new(),
    };
    let (public, protected) = interface(&declarations, &mut names)?;
    let mut sections = vec![Section::Protected(protected)];
    for section in &composition.sections {
        if let Section::Algorithm {
            initial,
            statements,
        } = section
        {
            let statements = block(statements, &names)?;
            let initial = *initial;
            sections.push(Section::Algorithm {
                initial,
                statements,
            });
        }
    }
    let order = smooth_order(def).unwrap_or(1.0) - 1.0;
    let short = name.rsplit('.').next().unwrap_or(name).to_string();
    let ident = Ident {
        name: short.into(),
        span: def.name.span,
    };
    let composition = Composition {
        elements: public,
        sections,
        external: None,
        annotation: (order >= 1.0).then(|| smooth_annotation(order, def.span)),
    };
    Some(ClassDef {
        encapsulated: false,
        partial: false,
        kind: def.kind,
        name: ident.clone(),
        body: ClassBody::Long {
            description: description.clone(),
            composition,
            end_name: ident,
        },
        span: def.span,
    })
}

/// The component clauses of the body; `None` for anything else (extends, imports, classes).
fn declarations(c: &Composition) -> Option<Vec<Declaration<'_>>> {
    let mut out = Vec::new();
    let public = c.elements.iter().map(|e| (e, false));
    let sections = c.sections.iter().flat_map(|s| match s {
        Section::Public(list) => list.iter().map(|e| (e, false)).collect::<Vec<_>>(),
        Section::Protected(list) => list.iter().map(|e| (e, true)).collect(),
        _ => Vec::new(),
    });
    for (element, protected) in public.chain(sections) {
        let ElementKind::Component { clause, .. } = &element.kind else {
            return None;
        };
        out.push(Declaration { clause, protected });
    }
    Some(out)
}

fn kind_of(clause: &ComponentClause) -> Option<bool> {
    match clause.type_name.dotted().as_str() {
        "Real" => Some(true),
        "Integer" | "Boolean" | "String" => Some(false),
        _ => None,
    }
}

/// The public elements (inputs, the duals of the Real inputs, the duals of the Real
/// outputs) and the protected ones (the outputs, the protected variables and their duals).
fn interface(decls: &[Declaration], names: &mut Names) -> Option<(Vec<Element>, Vec<Element>)> {
    let (mut inputs, mut dual_inputs, mut dual_outputs, mut protected) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for d in decls {
        let real = kind_of(d.clause)?;
        let causality = if d.protected {
            None
        } else {
            d.clause.prefix.causality
        };
        if causality == Some(Causality::Input) {
            inputs.push(element(d.clause.clone()));
            if real {
                dual_inputs.push(element(dual_clause(d.clause, names, None, false)?));
            }
            continue;
        }
        let mut plain = d.clause.clone();
        plain.prefix.causality = None;
        protected.push(element(plain));
        if real {
            let target = if causality == Some(Causality::Output) {
                &mut dual_outputs
            } else {
                &mut protected
            };
            let output = causality.map(|_| Causality::Output);
            target.push(element(dual_clause(d.clause, names, output, true)?));
        }
    }
    inputs.extend(dual_inputs);
    inputs.extend(dual_outputs);
    Some((inputs, protected))
}

/// The clause of the duals of `clause`'s components: same type and sizes, causality
/// `causality` (inputs stay inputs), bindings differentiated when `bound`.
fn dual_clause(
    clause: &ComponentClause,
    names: &mut Names,
    causality: Option<Causality>,
    bound: bool,
) -> Option<ComponentClause> {
    let mut dual = clause.clone();
    if causality.is_some() || !bound {
        dual.prefix.causality = causality.or(clause.prefix.causality);
    } else {
        dual.prefix.causality = None;
    }
    dual.prefix.variability = None;
    let mut components = Vec::new();
    for c in &clause.components {
        let binding = c.modification.as_ref().and_then(|m| m.binding.as_ref());
        let mut d = c.clone();
        d.name.name = names.fresh(&c.name.name).into();
        d.modification = None;
        if let (true, Some(ModificationValue::Expr(e))) = (bound, binding.map(|b| &b.value)) {
            let value = tangent(e, &*names)?.or_zero(e);
            d.modification = Some(Modification {
                arguments: None,
                binding: Some(Binding {
                    assign: false,
                    value: ModificationValue::Expr(value),
                }),
            });
        }
        components.push(d);
    }
    dual.components = components;
    Some(dual)
}

fn element(clause: ComponentClause) -> Element {
    let span = clause.span;
    Element {
        kind: ElementKind::Component {
            prefixes: Default::default(),
            clause,
            constraint: None,
        },
        span,
    }
}

fn smooth_annotation(order: f64, span: crate::syntax::ast::Span) -> ClassModification {
    let value = Expr {
        kind: ExprKind::Real(format!("{order:?}")),
        span,
    };
    let name = Name {
        global: false,
        parts: vec![Ident {
            name: "smoothOrder".into(),
            span,
        }],
        span,
    };
    let m = crate::syntax::ast::ElementModification {
        each: false,
        is_final: false,
        name,
        modification: Some(Modification {
            arguments: None,
            binding: Some(Binding {
                assign: false,
                value: ModificationValue::Expr(value),
            }),
        }),
        description: Vec::new(),
        span,
    };
    ClassModification {
        arguments: vec![Argument::Modify(m)],
        span,
    }
}

fn block(statements: &[Statement], names: &Names) -> Option<Vec<Statement>> {
    let mut out = Vec::new();
    for s in statements {
        out.extend(statement(s, names)?);
    }
    Some(out)
}

/// One statement and, before an assignment of a Real variable, the assignment of its dual.
fn statement(s: &Statement, names: &Names) -> Option<Vec<Statement>> {
    let with = |kind| Statement {
        kind,
        description: s.description.clone(),
        span: s.span,
    };
    let kind = match &s.kind {
        StatementKind::Assign { target, value } => {
            let first = &target.parts.first()?.ident.name;
            let Some(dual) = names.dual(first).filter(|_| !target.global) else {
                return Some(vec![s.clone()]);
            };
            let mut dual_target = target.clone();
            dual_target.parts[0].ident.name = dual.into();
            let derivative = match tangent(value, names)? {
                Tangent::Of(d) => d,
                Tangent::Zero => Tangent::Zero.or_zero(value),
            };
            let dual = with(StatementKind::Assign {
                target: dual_target,
                value: derivative,
            });
            return Some(vec![dual, s.clone()]);
        }
        StatementKind::Call { function, .. } if function.parts.len() == 1 => {
            let name = function.parts[0].ident.name.as_str();
            return matches!(name, "assert" | "terminate").then(|| vec![s.clone()]);
        }
        StatementKind::Call { .. } | StatementKind::MultiAssign { .. } => return None,
        StatementKind::If {
            branches,
            otherwise,
        } => StatementKind::If {
            branches: (branches.iter())
                .map(|(c, b)| Some((c.clone(), block(b, names)?)))
                .collect::<Option<_>>()?,
            otherwise: match otherwise {
                Some(b) => Some(block(b, names)?),
                None => None,
            },
        },
        StatementKind::For { indices, body } => StatementKind::For {
            indices: indices.clone(),
            body: block(body, names)?,
        },
        StatementKind::While { condition, body } => StatementKind::While {
            condition: condition.clone(),
            body: block(body, names)?,
        },
        StatementKind::When { .. } => return None,
        StatementKind::Break | StatementKind::Return => return Some(vec![s.clone()]),
    };
    Some(vec![with(kind)])
}
