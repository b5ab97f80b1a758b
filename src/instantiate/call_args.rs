//! The arguments of a user function called in an equation, fitted to its inputs (spec
//! 12.4.1, 12.4.6). An array input takes an array argument of its declared sizes (`:`
//! takes any size): its elements are passed one after the other, and the function is put
//! in the flat model with those sizes written into its declaration, so the run time knows
//! how many numbers each input takes (`f#2` when another call gave other sizes). A scalar
//! input given an array makes a vectorised call: one call per element, the result an array
//! of that shape; every vectorised argument has the same shape.
//!
//! Reads the function's definition and the translated arguments; adds the function to the
//! flat model and returns the call(s).

use crate::eval::Value;
use crate::flat::{BuiltinCall, FlatExpr, FlatFunction};
use crate::library::ClassId;
use crate::syntax::ast::{
    CallTarget, Causality, ClassBody, ClassDef, ElementKind, Expr, ExprKind, FunctionArg, Section,
    Span, Statement, StatementKind, Subscript,
};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;

/// How the arguments of one call fit: the shape it is vectorised over (empty: one call),
/// and for each argument the sizes its input takes.
struct Fit {
    foreach: Vec<usize>,
    sizes: Vec<Vec<usize>>,
}

impl<'a> Instantiator<'a> {
    /// The call of function `class` (`name` as written) with `args`, in the flat model.
    pub(crate) fn fitted_call(
        &mut self,
        class: ClassId,
        name: &str,
        definition: ClassDef,
        args: Vec<Shaped>,
        span: Span,
    ) -> Option<Shaped> {
        let declared = input_subscripts(&definition);
        let fit = self.fit_arguments(class, name, &declared, &args, span)?;
        let definition = with_sizes(definition, &fit.sizes);
        let full = self.flat_function(class, definition);
        let calls: usize = fit.foreach.iter().product();
        let mut elements = Vec::with_capacity(calls);
        for j in 0..calls {
            let mut scalars = Vec::new();
            for (arg, sizes) in args.iter().zip(&fit.sizes) {
                if arg.dims.len() == sizes.len() {
                    scalars.extend(arg.elements.iter().cloned());
                } else {
                    let n: usize = sizes.iter().product();
                    scalars.extend(arg.elements[j * n..(j + 1) * n].iter().cloned());
                }
            }
            elements.push(FlatExpr::Call(full.clone(), scalars));
        }
        Some(Shaped {
            dims: fit.foreach,
            elements,
        })
    }

    /// Checks each argument against its input's declared sizes.
    fn fit_arguments(
        &mut self,
        class: ClassId,
        name: &str,
        declared: &[Vec<Subscript>],
        args: &[Shaped],
        span: Span,
    ) -> Option<Fit> {
        let mut foreach: Option<Vec<usize>> = None;
        let mut sizes = Vec::new();
        for (k, arg) in args.iter().enumerate() {
            let subscripts = declared.get(k).map(Vec::as_slice).unwrap_or_default();
            let rank = subscripts.len();
            let fits = arg.dims.len() >= rank
                && subscripts
                    .iter()
                    .zip(&arg.dims[arg.dims.len() - rank..])
                    .all(|(s, &d)| self.declared_size(class, s).is_none_or(|n| n == d));
            let outer = &arg.dims[..arg.dims.len().saturating_sub(rank)];
            let agrees = outer.is_empty() || foreach.as_ref().is_none_or(|f| f == outer);
            if !fits || !agrees {
                let left = shape_text(&declared_text(self, class, subscripts));
                self.misfit(name, left, arg.shape_text(), span);
                return None;
            }
            if !outer.is_empty() {
                foreach = Some(outer.to_vec());
            }
            sizes.push(arg.dims[arg.dims.len() - rank..].to_vec());
        }
        let foreach = foreach.unwrap_or_default();
        self.within_size_limit(&foreach, "this vectorised call", span)?;
        Some(Fit { foreach, sizes })
    }

    /// A declared size known when compiling (`u[2]`, `u[n]` with a constant `n`); `None`
    /// for `:` and sizes given by other inputs.
    fn declared_size(&self, class: ClassId, s: &Subscript) -> Option<usize> {
        let Subscript::Expr(e) = s else { return None };
        let scope = Scope {
            instance: None,
            class,
        };
        match self.evaluate_quietly(e, scope, &Locals::default()) {
            Ok(Value::Integer(n)) if n >= 0 => Some(n as usize),
            _ => None,
        }
    }

    fn misfit(&mut self, name: &str, left: String, right: String, span: Span) {
        let what = format!("an argument of `{name}`");
        self.error(InstErrorKind::ShapeMismatch { what, left, right }, span);
    }

    /// Adds `definition` (function `class`) to the flat model under its full name, or
    /// `name#k` when the name holds another specialisation; returns the name.
    fn flat_function(&mut self, class: ClassId, definition: ClassDef) -> String {
        let full = self.library.full_name(class);
        let functions = &mut self.flat.model.functions;
        for k in 1.. {
            let candidate = if k == 1 {
                full.clone()
            } else {
                format!("{full}#{k}")
            };
            match functions.iter().find(|f| f.name == candidate) {
                Some(f) if f.definition == definition => {
                    // The same text reached through another package may call other
                    // callees (their constants): `add_callees` refuses a second version.
                    let key = (candidate.clone(), self.call_package.get());
                    if self.callees_checked.insert(key) {
                        self.add_callees(class, &definition);
                    }
                    return candidate;
                }
                Some(_) => continue,
                None => {
                    let callees = definition.clone();
                    functions.push(FlatFunction {
                        name: candidate.clone(),
                        definition,
                        output_field: Vec::new(),
                    });
                    self.add_callees(class, &callees);
                    return candidate;
                }
            }
        }
        unreachable!("an unused name is found")
    }
}

fn declared_text(inst: &Instantiator, class: ClassId, subscripts: &[Subscript]) -> Vec<String> {
    subscripts
        .iter()
        .map(|s| match inst.declared_size(class, s) {
            Some(n) => n.to_string(),
            None => ":".into(),
        })
        .collect()
}

fn shape_text(dims: &[String]) -> String {
    if dims.is_empty() {
        "a scalar".into()
    } else {
        format!("an array [{}]", dims.join(", "))
    }
}

/// Each public input's dimensions as declared, in order (`Real[n] x[m]` is `x[m, n]`).
fn input_subscripts(def: &ClassDef) -> Vec<Vec<Subscript>> {
    let mut out = Vec::new();
    for_each_input(def, |clause_subs, decl_subs| {
        out.push([decl_subs, clause_subs].concat());
    });
    out
}

/// The definition with every array input's sizes written as Integer literals.
fn with_sizes(mut def: ClassDef, sizes: &[Vec<usize>]) -> ClassDef {
    let mut k = 0;
    for_each_input_mut(&mut def, |clause_subs, decl_subs| {
        if let Some(dims) = sizes.get(k).filter(|d| !d.is_empty()) {
            let literal = |n: &usize, span: Span| {
                Subscript::Expr(Expr::new(ExprKind::Integer(n.to_string()), span))
            };
            let span = Span::default();
            *decl_subs = dims.iter().map(|n| literal(n, span)).collect();
            clause_subs.clear();
        }
        k += 1;
    });
    def
}

fn for_each_input(def: &ClassDef, mut f: impl FnMut(&[Subscript], &[Subscript])) {
    let Some(c) = def.composition() else { return };
    let sections = c.sections.iter().filter_map(|s| match s {
        Section::Public(list) => Some(list.iter()),
        _ => None,
    });
    for element in c.elements.iter().chain(sections.flatten()) {
        if let ElementKind::Component { clause, .. } = &element.kind
            && clause.prefix.causality == Some(Causality::Input)
        {
            for decl in &clause.components {
                f(&clause.subscripts, &decl.subscripts);
            }
        }
    }
}

/// Like [`for_each_input`], changing the subscripts. An input clause declaring several
/// names with type subscripts (`input Real[:] a, b`) gets its sizes per name.
fn for_each_input_mut(
    def: &mut ClassDef,
    mut f: impl FnMut(&mut Vec<Subscript>, &mut Vec<Subscript>),
) {
    let ClassBody::Long { composition: c, .. } = &mut def.body else {
        return;
    };
    let mut visit = |element: &mut crate::syntax::ast::Element| {
        if let ElementKind::Component { clause, .. } = &mut element.kind
            && clause.prefix.causality == Some(Causality::Input)
        {
            let shared = clause.subscripts.clone();
            for decl in &mut clause.components {
                let mut own = shared.clone();
                f(&mut own, &mut decl.subscripts);
                if !own.is_empty() {
                    decl.subscripts.extend(own);
                }
            }
            clause.subscripts.clear();
        }
    };
    c.elements.iter_mut().for_each(&mut visit);
    for section in &mut c.sections {
        if let Section::Public(list) = section {
            list.iter_mut().for_each(&mut visit);
        }
    }
}

/// The built-in elementary function a function only passes its inputs to, as
/// `Modelica.Math.sin` does (`y := .sin(u)`): called as that built-in, the structural
/// analysis can differentiate it (index reduction) and the run time skips the evaluator.
pub(crate) fn builtin_wrapper(def: &ClassDef) -> Option<BuiltinCall> {
    let c = def.composition()?;
    let algorithms: Vec<&[Statement]> = c
        .sections
        .iter()
        .filter_map(|s| match s {
            Section::Algorithm {
                initial: false,
                statements,
            } => Some(statements.as_slice()),
            _ => None,
        })
        .collect();
    let [[statement]] = algorithms.as_slice() else {
        return None;
    };
    let StatementKind::Assign { target, value } = &statement.kind else {
        return None;
    };
    let ExprKind::Call {
        function: CallTarget::Ref(f),
        args,
    } = &value.kind
    else {
        return None;
    };
    let [only] = f.parts.as_slice() else {
        return None;
    };
    let builtin = BuiltinCall::from_name(&only.ident.name).filter(|b| ELEMENTARY.contains(b))?;
    let mut inputs = Vec::new();
    for_each_input(def, |clause_subs, decl_subs| {
        inputs.push(clause_subs.is_empty() && decl_subs.is_empty());
    });
    let names = input_names(def);
    let passes_inputs = args.named.is_empty()
        && args.comprehension.is_none()
        && args.positional.len() == names.len()
        && inputs.iter().all(|scalar| *scalar)
        && args.positional.iter().zip(&names).all(|(a, n)| {
            matches!(a, FunctionArg::Expr(Expr { kind: ExprKind::Ref(r), .. })
                if r.parts.len() == 1 && r.parts[0].subscripts.is_empty() && r.parts[0].ident.name == *n)
        });
    let assigns_output = target.parts.len() == 1 && target.parts[0].subscripts.is_empty();
    (passes_inputs && assigns_output).then_some(builtin)
}

/// The built-ins [`builtin_wrapper`] recognises: those defined for every Real. (`log`,
/// `sqrt`, `asin`, ... stay calls: a call outside its domain stops the run with E0537,
/// while the built-in gives NaN.)
const ELEMENTARY: &[BuiltinCall] = &[
    BuiltinCall::Sin,
    BuiltinCall::Cos,
    BuiltinCall::Atan,
    BuiltinCall::Atan2,
    BuiltinCall::Sinh,
    BuiltinCall::Cosh,
    BuiltinCall::Tanh,
    BuiltinCall::Exp,
];

fn input_names(def: &ClassDef) -> Vec<String> {
    let Some(c) = def.composition() else {
        return Vec::new();
    };
    let sections = c.sections.iter().filter_map(|s| match s {
        Section::Public(list) => Some(list.iter()),
        _ => None,
    });
    let mut out = Vec::new();
    for element in c.elements.iter().chain(sections.flatten()) {
        if let ElementKind::Component { clause, .. } = &element.kind
            && clause.prefix.causality == Some(Causality::Input)
        {
            out.extend(clause.components.iter().map(|d| d.name.name.to_string()));
        }
    }
    out
}
