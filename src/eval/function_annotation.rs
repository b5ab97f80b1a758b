//! Reading a function's declared interface and its `derivative` annotations (spec 12.7.1):
//! the public inputs and outputs in declaration order, and each
//! `derivative(order = n, noDerivative = x, zeroDerivative = y) = f_der` of the class
//! annotation. Reads the definition; changes nothing. Used by instantiation (which checks
//! the annotations and resolves the names) and by symbolic differentiation.

use crate::syntax::ast::{
    Argument, Causality, ClassDef, ClassModification, ElementKind, Expr, ExprKind,
    ModificationValue, Section, Span, Subscript,
};

/// One public input or output of a function, as declared.
#[derive(Clone, Debug, PartialEq)]
pub struct Declared {
    pub name: String,
    /// The last part of the type name (`Real`, `Integer`, `Angle`, ...).
    pub ty: String,
    /// The type name as written.
    pub type_name: crate::syntax::ast::Name,
    /// The dimensions, when each is an Integer literal; `None` otherwise (`x[:]`, `x[n]`).
    pub dims: Option<Vec<usize>>,
}

impl Declared {
    /// Whether the value has a derivative: any type but Integer, Boolean and String (a
    /// type derived from Real, `Angle`, is known here only by its last name).
    pub fn is_real(&self) -> bool {
        !matches!(self.ty.as_str(), "Integer" | "Boolean" | "String")
    }

    /// How many scalars the value is made of, when its dimensions are literals.
    pub fn scalars(&self) -> Option<usize> {
        self.dims.as_ref().map(|d| d.iter().product())
    }
}

/// The public components of `def` with causality `which`, in declaration order.
pub fn declared(def: &ClassDef, which: Causality) -> Vec<Declared> {
    let Some(c) = def.composition() else {
        return Vec::new();
    };
    let public = c.sections.iter().filter_map(|s| match s {
        Section::Public(list) => Some(list.iter()),
        _ => None,
    });
    let mut out = Vec::new();
    for element in c.elements.iter().chain(public.flatten()) {
        let ElementKind::Component { clause, .. } = &element.kind else {
            continue;
        };
        if clause.prefix.causality != Some(which) {
            continue;
        }
        let ty = clause
            .type_name
            .parts
            .last()
            .map_or("", |p| p.name.as_str());
        for decl in &clause.components {
            // `Real[n] x[m]` is `Real x[m, n]` (spec 10.1).
            let written = decl.subscripts.iter().chain(&clause.subscripts);
            out.push(Declared {
                name: decl.name.name.to_string(),
                ty: ty.to_string(),
                type_name: clause.type_name.clone(),
                dims: written.map(literal).collect(),
            });
        }
    }
    out
}

fn literal(s: &Subscript) -> Option<usize> {
    match s {
        Subscript::Expr(Expr {
            kind: ExprKind::Integer(t),
            ..
        }) => t.parse().ok(),
        _ => None,
    }
}

/// One `derivative(...) = name` of a function's annotation.
#[derive(Clone, Debug, PartialEq)]
pub struct DerivativeAnnotation {
    /// The derivative function as written (dotted), or as resolved by instantiation (the
    /// full name).
    pub function: String,
    /// `order`: 1 unless written; n + 1 on the nth derivative of a function.
    pub order: u32,
    /// Inputs whose derivative the derivative function does not take.
    pub no_derivative: Vec<String>,
    /// Inputs whose derivative must be zero for the annotation to apply.
    pub zero_derivative: Vec<String>,
    pub span: Span,
}

/// The class annotation of a function, if any.
pub fn class_annotation(def: &ClassDef) -> Option<&ClassModification> {
    def.composition()?.annotation.as_ref()
}

/// Every `derivative` annotation of `def`, in the order written. An entry whose value is not
/// a name (`derivative = 3`) has an empty `function`; an `order` that is not a positive
/// Integer literal is 0. Both are refused by instantiation.
pub fn derivative_annotations(def: &ClassDef) -> Vec<DerivativeAnnotation> {
    let Some(annotation) = class_annotation(def) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for argument in &annotation.arguments {
        let Argument::Modify(m) = argument else {
            continue;
        };
        if m.name.parts.len() != 1 || m.name.parts[0].name != "derivative" {
            continue;
        }
        let Some(modification) = &m.modification else {
            continue;
        };
        let value = modification.binding.as_ref().map(|b| &b.value);
        let function = match value {
            Some(ModificationValue::Expr(e)) => reference_text(e).unwrap_or_default(),
            _ => String::new(),
        };
        let mut entry = DerivativeAnnotation {
            function,
            order: 1,
            no_derivative: Vec::new(),
            zero_derivative: Vec::new(),
            span: m.span,
        };
        for option in modification.arguments.iter().flat_map(|a| &a.arguments) {
            read_option(option, &mut entry);
        }
        out.push(entry);
    }
    out
}

/// `order = n`, `noDerivative = x`, `zeroDerivative = y` (other words are ignored: spec
/// 18 lets tools skip annotations they do not know).
fn read_option(option: &Argument, entry: &mut DerivativeAnnotation) {
    let Argument::Modify(m) = option else {
        return;
    };
    let value = m.modification.as_ref().and_then(|x| x.binding.as_ref());
    let Some(ModificationValue::Expr(e)) = value.map(|b| &b.value) else {
        return;
    };
    match m.name.dotted().as_str() {
        "order" => {
            entry.order = match &e.kind {
                ExprKind::Integer(t) => t.parse().unwrap_or(0),
                _ => 0,
            }
        }
        "noDerivative" => entry
            .no_derivative
            .push(reference_text(e).unwrap_or_default()),
        "zeroDerivative" => entry
            .zero_derivative
            .push(reference_text(e).unwrap_or_default()),
        _ => {}
    }
}

/// `a.b.c` for a reference without subscripts.
fn reference_text(e: &Expr) -> Option<String> {
    let ExprKind::Ref(r) = &e.kind else {
        return None;
    };
    if r.parts.iter().any(|p| !p.subscripts.is_empty()) {
        return None;
    }
    let parts: Vec<&str> = r.parts.iter().map(|p| p.ident.name.as_str()).collect();
    Some(parts.join("."))
}

/// Adds `noDerivative = name` for each of `names` to the `index`th `derivative` annotation
/// of `def` (instantiation's record of the inputs that contain no Real, which take no
/// derivative whatever the annotation says, spec 12.7.1).
pub fn add_no_derivative(def: &mut ClassDef, index: usize, names: &[String]) {
    use crate::syntax::ast::{Binding, ElementModification, Modification};
    let Some(m) = derivative_entry_mut(def, index) else {
        return;
    };
    let Some(modification) = m.modification.as_mut() else {
        return;
    };
    let span = m.span;
    let arguments = modification
        .arguments
        .get_or_insert_with(|| ClassModification {
            arguments: Vec::new(),
            span,
        });
    for name in names {
        arguments
            .arguments
            .push(Argument::Modify(ElementModification {
                each: false,
                is_final: false,
                name: dotted(&["noDerivative"], span),
                modification: Some(Modification {
                    arguments: None,
                    binding: Some(Binding {
                        assign: false,
                        value: ModificationValue::Expr(Expr {
                            kind: ExprKind::Ref(reference(&[name.as_str()], false, span)),
                            span,
                        }),
                    }),
                }),
                description: Vec::new(),
                span,
            }));
    }
}

fn dotted(parts: &[&str], span: Span) -> crate::syntax::ast::Name {
    crate::syntax::ast::Name {
        global: false,
        parts: parts
            .iter()
            .map(|p| crate::syntax::ast::Ident {
                name: (*p).into(),
                span,
            })
            .collect(),
        span,
    }
}

fn reference(parts: &[&str], global: bool, span: Span) -> crate::syntax::ast::ComponentRef {
    let parts = parts.iter().map(|p| crate::syntax::ast::RefPart {
        ident: crate::syntax::ast::Ident {
            name: (*p).into(),
            span,
        },
        subscripts: Vec::new(),
    });
    crate::syntax::ast::ComponentRef {
        global,
        parts: parts.collect(),
        span,
    }
}

fn derivative_entry_mut(
    def: &mut ClassDef,
    index: usize,
) -> Option<&mut crate::syntax::ast::ElementModification> {
    let annotation = composition_annotation_mut(def)?;
    let mut entries = annotation.arguments.iter_mut().filter_map(|a| match a {
        Argument::Modify(m) if m.name.dotted() == "derivative" => Some(m),
        _ => None,
    });
    entries.nth(index)
}

/// Replaces the function name of the `index`th `derivative` annotation of `def` by the
/// global reference `.full` (instantiation's resolution, so that the name means the same
/// function wherever the flat model is read).
pub fn resolve_derivative_name(def: &mut ClassDef, index: usize, full: &str) {
    let Some(m) = derivative_entry_mut(def, index) else {
        return;
    };
    let binding = m.modification.as_mut().and_then(|x| x.binding.as_mut());
    let Some(ModificationValue::Expr(e)) = binding.map(|b| &mut b.value) else {
        return;
    };
    let parts: Vec<&str> = full.split('.').collect();
    e.kind = ExprKind::Ref(reference(&parts, true, e.span));
}

/// Adds `derivative = .full` to the class annotation of `def` (a derivative made by
/// instantiation, `smoothOrder`).
pub fn add_derivative(def: &mut ClassDef, full: &str) {
    use crate::syntax::ast::{Binding, ClassBody, ElementModification, Modification};
    let span = def.name.span;
    let (ClassBody::Long { composition, .. } | ClassBody::Extends { composition, .. }) =
        &mut def.body
    else {
        return;
    };
    let annotation = composition
        .annotation
        .get_or_insert_with(|| ClassModification {
            arguments: Vec::new(),
            span,
        });
    let parts: Vec<&str> = full.split('.').collect();
    let value = ModificationValue::Expr(Expr {
        kind: ExprKind::Ref(reference(&parts, true, span)),
        span,
    });
    annotation
        .arguments
        .push(Argument::Modify(ElementModification {
            each: false,
            is_final: false,
            name: dotted(&["derivative"], span),
            modification: Some(Modification {
                arguments: None,
                binding: Some(Binding {
                    assign: false,
                    value,
                }),
            }),
            description: Vec::new(),
            span,
        }));
}

fn composition_annotation_mut(def: &mut ClassDef) -> Option<&mut ClassModification> {
    use crate::syntax::ast::ClassBody;
    match &mut def.body {
        ClassBody::Long { composition, .. } | ClassBody::Extends { composition, .. } => {
            composition.annotation.as_mut()
        }
        _ => None,
    }
}
