//! The functions that the `derivative` annotations (spec 12.7.1) of the flat model's
//! functions name: each name is looked up from the function that writes it, the function
//! found is checked against the inputs the annotation implies, added to the flat model
//! (with the functions it calls, and its own derivatives in turn), and the name in the
//! annotation is replaced by the full name, which is how symbolic differentiation finds it.
//!
//! Reads the library and the flat functions after the equations are made; adds flat
//! functions, rewrites the annotations' names and adds errors E0456-E0459.

use crate::eval::function_annotation::{
    DerivativeAnnotation, add_no_derivative, declared, derivative_annotations,
    resolve_derivative_name,
};
use crate::flat::FlatFunction;
use crate::library::ClassId;
use crate::syntax::ast::{Causality, ClassDef, ClassKind, Ident, Name, Span};

use super::Instantiator;
use super::error::InstErrorKind;
use super::lookup::TypeRef;

/// How many flat functions the derivatives may bring the model to (a guard against
/// runaway chains of annotations).
const MAX_FUNCTIONS: usize = 1024;

/// What is wrong with one `derivative` annotation.
#[derive(Clone, Debug, PartialEq)]
pub enum DerivativeFault {
    /// The name is not found, or is not a function (E0456).
    NotAFunction { name: String },
    /// The derivative function's inputs or outputs are not those the annotation implies
    /// (E0457).
    Signature { derivative: String, problem: String },
    /// `noDerivative`/`zeroDerivative` names something that is not an input (E0458).
    NotAnInput { option: &'static str, name: String },
    /// The value is not a name, or `order` is not a positive Integer literal (E0459).
    Malformed { problem: String },
    /// An `inverse` annotation (spec 12.8) that names no function, or whose arguments or
    /// input are not the function's inputs and output (E0494).
    Inverse { problem: String },
}

impl DerivativeFault {
    pub fn code(&self) -> &'static str {
        match self {
            DerivativeFault::NotAFunction { .. } => "E0456",
            DerivativeFault::Signature { .. } => "E0457",
            DerivativeFault::NotAnInput { .. } => "E0458",
            DerivativeFault::Malformed { .. } => "E0459",
            DerivativeFault::Inverse { .. } => "E0494",
        }
    }
}

impl<'a> Instantiator<'a> {
    /// Resolves the `derivative` annotations of every flat function, including those of the
    /// derivative functions this adds.
    pub(crate) fn resolve_derivatives(&mut self) {
        let mut i = 0;
        while i < self.flat.model.functions.len() && i < MAX_FUNCTIONS {
            self.resolve_derivatives_of(i);
            self.resolve_inverses_of(i);
            i += 1;
        }
    }

    fn resolve_derivatives_of(&mut self, i: usize) {
        let f = &self.flat.model.functions[i];
        if f.name.contains(':') {
            return; // a field of a record result: its function is resolved on its own
        }
        let base = f.name.split('#').next().unwrap_or_default();
        let Some(class) = self.library.find_id(base) else {
            return;
        };
        let (name, definition) = (f.name.clone(), f.definition.clone());
        let not_real = self.inputs_without_reals(class, &definition);
        for (k, a) in derivative_annotations(&definition).iter().enumerate() {
            let mut a = a.clone();
            let implied = not_real.iter().filter(|n| !a.no_derivative.contains(n));
            let implied: Vec<String> = implied.cloned().collect();
            a.no_derivative.extend(implied.iter().cloned());
            match self.derivative_function(class, &definition, &a) {
                Ok(full) => {
                    let def = &mut self.flat.model.functions[i].definition;
                    resolve_derivative_name(def, k, &full);
                    add_no_derivative(def, k, &implied);
                }
                Err(fault) => self.error(
                    InstErrorKind::DerivativeAnnotation {
                        function: name.clone(),
                        fault,
                    },
                    a.span,
                ),
            }
        }
    }

    /// Resolves the `inverse` annotations of flat function `i` (spec 12.8): each inverse
    /// function is added to the flat model and named by its full name.
    fn resolve_inverses_of(&mut self, i: usize) {
        let f = &self.flat.model.functions[i];
        let base = f.name.split('#').next().unwrap_or_default();
        let Some(class) = self.library.find_id(base).filter(|_| !f.name.contains(':')) else {
            return;
        };
        let (name, definition) = (f.name.clone(), f.definition.clone());
        let inverses = crate::eval::function_inverse::inverse_annotations(&definition);
        for (k, a) in inverses.iter().enumerate() {
            match self.inverse_function(class, &definition, a) {
                Ok(full) => {
                    let def = &mut self.flat.model.functions[i].definition;
                    crate::eval::function_inverse::resolve_inverse_name(def, k, &full);
                }
                Err(problem) => self.error(
                    InstErrorKind::DerivativeAnnotation {
                        function: name.clone(),
                        fault: DerivativeFault::Inverse { problem },
                    },
                    a.span,
                ),
            }
        }
    }

    /// The full name of the inverse function of `a`, added to the flat model.
    fn inverse_function(
        &mut self,
        class: ClassId,
        definition: &ClassDef,
        a: &crate::eval::function_inverse::InverseAnnotation,
    ) -> Result<String, String> {
        let inputs = declared(definition, Causality::Input);
        let outputs = declared(definition, Causality::Output);
        if !inputs.iter().any(|d| d.name == a.input) {
            return Err(format!("`{}` is not an input", a.input));
        }
        let known = |n: &String| inputs.iter().chain(&outputs).any(|d| &d.name == n);
        if let Some(bad) = a.args.iter().find(|n| !known(n)) {
            return Err(format!(
                "the arguments of the inverse are names of inputs and outputs; `{bad}` is not"
            ));
        }
        let not_found = || format!("`{}` is not a function", a.function);
        if a.function.is_empty() {
            return Err("its value is not a call of a function".to_string());
        }
        let (callee, full, def) = self
            .function_named(class, &a.function, a.span)
            .ok_or_else(not_found)?;
        self.add_flat_function(callee, &full, def);
        Ok(full)
    }

    /// The full name of the function annotation `a` of `definition` (class `class`) names,
    /// added to the flat model; or what is wrong.
    fn derivative_function(
        &mut self,
        class: ClassId,
        definition: &ClassDef,
        a: &DerivativeAnnotation,
    ) -> Result<String, DerivativeFault> {
        check_form(definition, a)?;
        let not_found = || DerivativeFault::NotAFunction {
            name: a.function.clone(),
        };
        let (callee, full, def) = self
            .function_named(class, &a.function, a.span)
            .ok_or_else(not_found)?;
        check_signature(definition, &def, a).map_err(|problem| DerivativeFault::Signature {
            derivative: full.clone(),
            problem,
        })?;
        self.add_flat_function(callee, &full, def);
        Ok(full)
    }

    /// The function an annotation names by `text` (looked up from `class`): its class, full
    /// name and self-contained definition; `None` if it names no function.
    fn function_named(
        &self,
        class: ClassId,
        text: &str,
        span: Span,
    ) -> Option<(ClassId, String, ClassDef)> {
        let Some(TypeRef::Class(callee)) = self.lookup.class(Some(class), &dotted_name(text, span))
        else {
            return None;
        };
        let kind = self.library.def(callee).map(|d| &d.kind);
        if !matches!(kind, Some(ClassKind::Function { .. })) {
            return None;
        }
        let def = self.self_contained_function(callee)?;
        Some((callee, self.library.full_name(callee), def))
    }

    /// Adds function `callee` (full name `full`) and the functions it calls to the flat
    /// model, once.
    fn add_flat_function(&mut self, callee: ClassId, full: &str, def: ClassDef) {
        let functions = &mut self.flat.model.functions;
        if !functions.iter().any(|f| f.name == full) {
            functions.push(FlatFunction {
                name: full.to_string(),
                definition: def.clone(),
                output_field: Vec::new(),
            });
            self.add_callees(callee, &def);
        }
    }
}

impl Instantiator<'_> {
    /// The inputs of `definition` (function `class`) whose type is not Real or derived from
    /// it (Integer, Boolean, String, enumerations, external objects, records): they take
    /// no derivative (spec 12.7.1).
    fn inputs_without_reals(&self, class: ClassId, definition: &ClassDef) -> Vec<String> {
        let inputs = declared(definition, Causality::Input);
        let real = |i: &&crate::eval::function_annotation::Declared| {
            self.is_real_type(Some(class), &i.type_name, 0)
                .unwrap_or_else(|| i.is_real())
        };
        inputs
            .iter()
            .filter(|i| !real(i))
            .map(|i| i.name.clone())
            .collect()
    }

    /// Whether `name` (written in class `from`) is Real or a type derived from it; `None`
    /// if it cannot be told.
    fn is_real_type(&self, from: Option<ClassId>, name: &Name, depth: usize) -> Option<bool> {
        if depth > 16 {
            return None;
        }
        let class = match self.lookup.class(from, name)? {
            TypeRef::Builtin(ty) => return Some(ty == crate::flat::ScalarType::Real),
            TypeRef::Class(class) => class,
        };
        if let Some((ty, _)) = self.lookup.predefined_base(class) {
            return Some(ty == crate::flat::ScalarType::Real);
        }
        match &self.library.def(class)?.body {
            crate::syntax::ast::ClassBody::Short { base, .. } => {
                self.is_real_type(self.library.class(class).parent, base, depth + 1)
            }
            _ => Some(false),
        }
    }
}

fn dotted_name(text: &str, span: Span) -> Name {
    let parts = text.split('.').map(|p| Ident {
        name: p.into(),
        span,
    });
    Name {
        global: false,
        parts: parts.collect(),
        span,
    }
}

/// The annotation's value is a name, its order positive, and its options name inputs.
fn check_form(definition: &ClassDef, a: &DerivativeAnnotation) -> Result<(), DerivativeFault> {
    if a.function.is_empty() {
        let problem = "its value is not the name of a function".to_string();
        return Err(DerivativeFault::Malformed { problem });
    }
    if a.order == 0 {
        let problem = "`order` is not a positive Integer literal".to_string();
        return Err(DerivativeFault::Malformed { problem });
    }
    let inputs = declared(definition, Causality::Input);
    let options = [
        ("noDerivative", &a.no_derivative),
        ("zeroDerivative", &a.zero_derivative),
    ];
    for (option, names) in options {
        if let Some(name) = names.iter().find(|n| !inputs.iter().any(|i| &i.name == *n)) {
            let name = name.clone();
            return Err(DerivativeFault::NotAnInput { option, name });
        }
    }
    Ok(())
}

/// The derivative function takes the function's inputs (same names, same order), then one
/// derivative for each Real input the annotation does not exclude (at order 1; at a higher
/// order, at least one more input), and gives at least one output.
fn check_signature(
    function: &ClassDef,
    derivative: &ClassDef,
    a: &DerivativeAnnotation,
) -> Result<(), String> {
    let inputs = declared(function, Causality::Input);
    let theirs = declared(derivative, Causality::Input);
    let names = |l: &[crate::eval::function_annotation::Declared]| {
        l.iter().map(|d| d.name.clone()).collect::<Vec<_>>()
    };
    let common = theirs.len().min(inputs.len());
    if names(&theirs[..common]) != names(&inputs) {
        return Err(format!(
            "its first inputs must be the function's own ({}); they are ({})",
            names(&inputs).join(", "),
            names(&theirs[..common]).join(", ")
        ));
    }
    let excluded = |n: &String| a.no_derivative.contains(n) || a.zero_derivative.contains(n);
    let differentiated = inputs
        .iter()
        .filter(|i| i.is_real() && !excluded(&i.name))
        .count();
    let wanted = inputs.len() + differentiated;
    if a.order == 1 && theirs.len() != wanted {
        return Err(format!(
            "it must take {wanted} inputs (the function's {}, then a derivative for each of its {differentiated} Real inputs not excluded by noDerivative or zeroDerivative); it takes {}",
            inputs.len(),
            theirs.len()
        ));
    }
    if a.order > 1 && theirs.len() <= inputs.len() {
        return Err(format!(
            "a derivative of order {} takes the inputs of the function it differentiates and then their next derivatives: more than {} inputs; it takes {}",
            a.order,
            inputs.len(),
            theirs.len()
        ));
    }
    if declared(derivative, Causality::Output).is_empty() {
        return Err("it has no output".to_string());
    }
    Ok(())
}
