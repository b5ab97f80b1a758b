//! Words for instantiation errors: the errors grouped by what went wrong (a name, a
//! modification or declaration, the model's structure, its balance, an evaluation), one
//! function a group. Reads the error; changes nothing.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use super::words::Words;
use crate::instantiate::{DerivativeFault, InstError, InstErrorKind as K, Unbalanced};
use crate::syntax::ast::FileId;

pub fn instantiate_diagnostic(e: &InstError) -> Diagnostic<FileId> {
    let words = match &e.kind {
        K::Evaluation { what, error } => return evaluation(e, what, error),
        K::DerivativeAnnotation { function, fault } => derivative_words(function, fault),
        K::ClassExtension { fault } => {
            let (message, label, note) = fault.words();
            Words::new(message).label(label).note(note)
        }
        K::Connector { fault } => super::connectors::connector_words(fault),
        K::Purity { function, fault } => purity_words(function, fault),
        K::RuleBroken { rule, message } => Words::new(message.clone())
            .label("breaks this rule")
            .note(rule.statement()),
        K::UnknownClass { .. }
        | K::UnknownName { .. }
        | K::UnknownModifier { .. }
        | K::NotAType { .. }
        | K::PredefinedWithComponents { .. }
        | K::NotAFunction { .. }
        | K::ProtectedAccess { .. }
        | K::WrongArgument { .. } => name_words(&e.kind),
        K::FinalModified { .. }
        | K::IncompatibleRedeclaration { .. }
        | K::FinalRedeclared { .. }
        | K::NotReplaceable { .. }
        | K::MissingInner { .. }
        | K::DefaultInner { .. }
        | K::InnerOuterAtTop { .. }
        | K::InnerMismatch { .. }
        | K::OuterModified { .. }
        | K::DisabledComponent { .. } => declaration_words(&e.kind),
        K::Unsupported { .. }
        | K::NotStructural { .. }
        | K::ShapeMismatch { .. }
        | K::NotAConnector { .. }
        | K::CyclicExtends { .. }
        | K::TooDeep { .. }
        | K::TooLarge { .. }
        | K::CyclicBindings { .. }
        | K::Overconstrained { .. } => structure_words(&e.kind),
        K::UnknownArgument { .. }
        | K::DuplicateArgument { .. }
        | K::MissingArguments { .. }
        | K::TooManyArguments { .. } => super::calls::call_words(&e.kind),
        K::Unbalanced {
            equations,
            unknowns,
            free,
            culprits,
        } => unbalanced_words(*equations, *unknowns, free, culprits),
    };
    let mut diagnostic = words.at(e.code(), e.span);
    if e.is_warning() {
        diagnostic.severity = codespan_reporting::diagnostic::Severity::Warning;
    }
    diagnostic
}

/// A name that is not found, not of the right kind, or not visible.
fn name_words(kind: &K) -> Words {
    match kind {
        K::UnknownClass { name, suggestions } => {
            Words::new(format!("no class `{name}` found")).notes(did_you_mean(suggestions))
        }
        K::UnknownName { name, suggestions } => Words::new(format!("unknown name `{name}`"))
            .label("not found in this scope")
            .notes(did_you_mean(suggestions)),
        K::UnknownModifier {
            name,
            class,
            suggestions,
        } => Words::new(format!("`{class}` has no element `{name}` to modify"))
            .label("this modifier")
            .notes(did_you_mean(suggestions)),
        K::NotAType { name } => {
            Words::new(format!("`{name}` is not a type")).label("a class is expected here")
        }
        K::PredefinedWithComponents { class, base } => Words::new(format!(
            "`{class}` extends the predefined type `{base}` and declares components"
        ))
        .label("used as a type here")
        .note(
            "a class extending `Real`, `Integer`, `Boolean` or `String` is that type with \
             other attributes; it may hold functions and constants, not components (spec 4.9)",
        ),
        K::NotAFunction { name } => Words::new(format!("`{name}` is called but is not a function"))
            .label("a function name is expected here"),
        K::ProtectedAccess { name, class } => {
            Words::new(format!("`{name}` is protected in `{class}`"))
                .label("used from outside that class")
                .note(
                    "protected elements are visible only inside their class and the classes \
                     that extend it (spec 4.1)",
                )
        }
        K::WrongArgument {
            function,
            expected,
            found,
        } => Words::new(format!("`{function}` expects {expected}, not {found}")).label("this call"),
        _ => unreachable!("instantiate_diagnostic sends only name errors here"),
    }
}

/// A modification, redeclaration or inner/outer declaration that is not allowed.
fn declaration_words(kind: &K) -> Words {
    match kind {
        K::FinalModified { name } => {
            Words::new(format!("`{name}` is final and cannot be modified"))
                .label("this modification")
                .note("a `final` element keeps the value its class gives it")
        }
        K::IncompatibleRedeclaration {
            name,
            class,
            constraint,
            missing,
        } => Words::new(format!(
            "`{class}` cannot replace `{name}`: it has no element `{missing}`"
        ))
        .label("this redeclaration")
        .note(format!(
            "a redeclared class must have every public element of the constraining class \
             `{constraint}`"
        )),
        K::FinalRedeclared { name } => Words::new(format!(
            "`{name}` was redeclared `final` and cannot be redeclared again"
        ))
        .label("this redeclaration"),
        K::NotReplaceable { name } => Words::new(format!("`{name}` is not replaceable"))
            .label("this redeclaration")
            .note("only an element declared `replaceable` can be redeclared"),
        K::OuterModified { name } => {
            Words::new(format!("the `outer` component `{name}` cannot be modified"))
                .label("this declaration")
                .note("an `outer` component takes its values from the `inner` one; modify that")
        }
        K::MissingInner { .. }
        | K::DefaultInner { .. }
        | K::InnerOuterAtTop { .. }
        | K::InnerMismatch { .. } => inner_words(kind),
        K::DisabledComponent { path, declared } => Words::new(format!(
            "`{path}` is a conditional component whose condition is false"
        ))
        .label("used here")
        .secondary(*declared, "declared here, with its condition")
        .note(
            "a disabled component exists only in `connect` equations, which are removed \
             with it; other uses need the same condition (an if-equation)",
        ),
        _ => unreachable!("instantiate_diagnostic sends only declaration errors here"),
    }
}

/// An `outer` component without a fitting `inner` one.
fn inner_words(kind: &K) -> Words {
    match kind {
        K::MissingInner { name } => Words::new(format!(
            "no `inner {name}` for this `outer {name}`"
        ))
        .label("declared `outer` here")
        .note(format!(
            "an enclosing model must declare `inner ... {name}`, which this component refers to"
        )),
        K::DefaultInner { name, class } => Words::new(format!(
            "no `inner {name}` for this `outer {name}`: `inner {class} {name}` is added at the top of the model"
        ))
        .label("declared `outer` here")
        .note(format!(
            "spec 5.4: an outer without inner gets one of its class when the class can be instantiated; declare `inner {class} {name}` in the model to set its values"
        )),
        K::InnerOuterAtTop { name } => Words::new(format!(
            "`inner outer {name}` at the top of the model: it is an `inner` only"
        ))
        .label("declared `inner outer` here")
        .note(format!(
            "spec 5.4: the outer part refers to an `inner {name}` of an enclosing instance, and the model simulated has none; its own names `{name}` reach the inner part"
        )),
        K::InnerMismatch {
            name,
            inner,
            outer,
            missing,
        } => Words::new(format!(
            "the `inner {name}` (`{inner}`) does not fit `outer {outer} {name}`: it has no \
             element `{missing}`"
        ))
        .label("declared `outer` here")
        .note("the inner component's class must have every public element of the outer one's"),
        _ => unreachable!("declaration_words sends only inner/outer errors here"),
    }
}

/// The instance tree or its equations cannot be built as written.
fn structure_words(kind: &K) -> Words {
    match kind {
        K::Unsupported { construct } => Words::new(format!("not supported yet: {construct}"))
            .label("here")
            .note("this is valid Modelica that hydrosim does not handle yet"),
        K::NotStructural { what, reason } => {
            Words::new(format!("{what} must be known when compiling: {reason}"))
                .label("evaluated here")
        }
        K::ShapeMismatch { what, left, right } => {
            Words::new(format!("{what} do not fit: {left} against {right}")).label("here")
        }
        K::NotAConnector { name } => {
            Words::new(format!("`{name}` is not a connector")).label("connect joins connectors")
        }
        K::CyclicExtends { class } => {
            Words::new(format!("class `{class}` extends itself")).label("through this")
        }
        K::TooDeep { .. } | K::TooLarge { .. } => size_words(kind),
        K::CyclicBindings { cycle } => Words::new(format!(
            "parameter bindings depend on each other: {}",
            cycle.join(" -> ")
        ))
        .label("needed here")
        .note("give one of them a value that does not depend on the others"),
        K::Overconstrained { what } => Words::new(format!("overdetermined connectors: {what}"))
            .label("here")
            .note(
                "each connected set of overdetermined connectors needs a root, its \
                 `Connections.root`s or else a `Connections.potentialRoot`, and a spanning tree \
                 from the roots that holds every `Connections.branch` (spec 9.4)",
            ),
        _ => unreachable!("instantiate_diagnostic sends only structure errors here"),
    }
}

/// A model too deep or too large to expand.
fn size_words(kind: &K) -> Words {
    match kind {
        K::TooDeep { path, limit } => Words::new(format!(
            "components nest deeper than {limit} levels at `{path}`"
        ))
        .label("a class that contains itself?"),
        K::TooLarge { what, size, limit } => {
            Words::new(format!("{what} has {size} elements; the limit is {limit}"))
                .label("declared here")
                .note(
                    "hydrosim expands arrays into scalars; a model this large would exhaust the \
                     memory",
                )
        }
        _ => unreachable!("structure_words sends only size errors here"),
    }
}

/// Equations against unknowns, with the components that are not balanced on their own.
fn unbalanced_words(
    equations: usize,
    unknowns: usize,
    free: &[String],
    culprits: &[Unbalanced],
) -> Words {
    let mut words = Words::new("the model is not balanced")
        .label("in this model")
        .note(format!("{equations} equation(s) for {unknowns} unknown(s)"))
        .notes(culprit_notes(culprits));
    if !free.is_empty() {
        words = words.note(format!("appearing in no equation: {}", free.join(", ")));
    }
    for c in culprits.iter().take(MAX_CULPRITS) {
        let text = format!(
            "`{}`: {} unknown(s), {} equation(s)",
            c.path, c.unknowns, c.equations
        );
        words = words.secondary(c.span, text);
    }
    words
}

/// The evaluator found the error, so its code (E03xx) is the one shown: it says what went
/// wrong, where E0412 would only say that something did.
fn evaluation(e: &InstError, what: &str, error: &crate::eval::EvalError) -> Diagnostic<FileId> {
    let inner = super::eval_diagnostic(error);
    let mut inner_labels = inner.labels.into_iter();
    let label = inner_labels
        .next()
        .map_or_else(|| "evaluated here".to_string(), |l| l.message);
    let mut labels = vec![Label::primary(e.span.file, e.span.range()).with_message(label)];
    labels.extend(inner_labels);
    Diagnostic::error()
        .with_code(error.code())
        .with_message(format!(
            "{what} must be known when compiling: {}",
            inner.message
        ))
        .with_labels(labels)
        .with_notes(inner.notes)
}

/// "did you mean ...?" for the close names, if any.
pub(super) fn did_you_mean(suggestions: &[String]) -> Vec<String> {
    match suggestions {
        [] => Vec::new(),
        [one] => vec![format!("did you mean `{one}`?")],
        many => vec![format!(
            "did you mean one of {}?",
            many.iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        )],
    }
}

/// Components named one by one in an unbalanced-model error; the rest are counted.
const MAX_CULPRITS: usize = 5;

/// One note per component that is not locally balanced (spec 4.7).
fn culprit_notes(culprits: &[Unbalanced]) -> Vec<String> {
    let mut notes: Vec<String> = culprits
        .iter()
        .take(MAX_CULPRITS)
        .map(|c| {
            let more = if c.equations > c.unknowns {
                "more"
            } else {
                "fewer"
            };
            format!(
                "component `{}` (class `{}`) has {more} equations than unknowns: {} unknown(s), \
                 {} equation(s), counting its inputs and the flows of its connectors as given \
                 from outside",
                c.path, c.class, c.unknowns, c.equations
            )
        })
        .collect();
    if culprits.len() > MAX_CULPRITS {
        notes.push(format!(
            "and {} more component(s) that are not balanced",
            culprits.len() - MAX_CULPRITS
        ));
    }
    notes
}

/// A `derivative` annotation of function `function` that is wrong (spec 12.7.1).
fn derivative_words(function: &str, fault: &DerivativeFault) -> Words {
    if let DerivativeFault::Inverse { problem } = fault {
        return Words::new(format!(
            "the inverse annotation of `{function}` is wrong: {problem}"
        ))
        .label("this annotation")
        .note("`inverse(u = f_inv(y, p))` names a function that solves `y = f(u, p)` for the input `u`, called with the function's inputs and output (spec 12.8)");
    }
    let message = match fault {
        DerivativeFault::NotAFunction { name } => format!(
            "the derivative annotation of `{function}` names `{name}`, which is not a function"
        ),
        DerivativeFault::Signature {
            derivative,
            problem,
        } => format!(
            "`{derivative}`, the derivative of `{function}` by its annotation, does not fit: {problem}"
        ),
        DerivativeFault::NotAnInput { option, name } => format!(
            "the derivative annotation of `{function}` gives {option} = {name}, which is not an input of `{function}`"
        ),
        DerivativeFault::Malformed { problem } => {
            format!("the derivative annotation of `{function}` is malformed: {problem}")
        }
        DerivativeFault::Inverse { problem } => problem.clone(),
    };
    Words::new(message).label("this annotation").note(
        "`derivative = f_der` names a function taking the inputs, then the derivatives of the Real inputs not excluded by noDerivative or zeroDerivative (spec 12.7.1)",
    )
}

/// Words for a call of an impure function where only pure ones may be (spec 12.3).
fn purity_words(function: &str, fault: &crate::instantiate::PurityFault) -> Words {
    use crate::instantiate::PurityFault as F;
    let rule = "an impure function is called only from impure functions, when-clauses, \
                initial equations and algorithms, bindings of parameters and constants, or \
                inside `pure(...)` (spec 12.3)";
    let words = match fault {
        F::CalledFromPure { caller } => Words::new(format!(
            "the pure function `{caller}` calls the impure function `{function}`"
        ))
        .label("impure call in a pure function"),
        F::CalledInEquation => Words::new(format!(
            "the impure function `{function}` is called in an equation or algorithm that runs at every step"
        ))
        .label("impure call outside a when-clause"),
        F::CalledInModifier => Words::new(format!(
            "the impure function `{function}` is called in an attribute modifier"
        ))
        .label("impure call in a modifier"),
    };
    words.note(rule)
}
