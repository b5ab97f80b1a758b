//! Words for instantiation errors.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use crate::instantiate::{InstError, InstErrorKind};
use crate::syntax::ast::FileId;

pub fn instantiate_diagnostic(e: &InstError) -> Diagnostic<FileId> {
    let here = |msg: String| Label::primary(e.span.file, e.span.range()).with_message(msg);
    let d = Diagnostic::error().with_code(e.code());
    let did_you_mean = |s: &[String]| -> Vec<String> {
        match s {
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
    };
    match &e.kind {
        InstErrorKind::UnknownClass { name, suggestions } => d
            .with_message(format!("no class `{name}` found"))
            .with_notes(did_you_mean(suggestions)),
        InstErrorKind::UnknownName { name, suggestions } => d
            .with_message(format!("unknown name `{name}`"))
            .with_labels(vec![here("not found in this scope".into())])
            .with_notes(did_you_mean(suggestions)),
        InstErrorKind::UnknownModifier {
            name,
            class,
            suggestions,
        } => d
            .with_message(format!("`{class}` has no element `{name}` to modify"))
            .with_labels(vec![here("this modifier".into())])
            .with_notes(did_you_mean(suggestions)),
        InstErrorKind::NotAType { name } => d
            .with_message(format!("`{name}` is not a type"))
            .with_labels(vec![here("a class is expected here".into())]),
        InstErrorKind::Unsupported { construct } => d
            .with_message(format!("not supported yet: {construct}"))
            .with_labels(vec![here("here".into())])
            .with_notes(vec![
                "this is valid Modelica that hydrosim does not handle yet".into(),
            ]),
        InstErrorKind::NotStructural { what, reason } => d
            .with_message(format!("{what} must be known when compiling: {reason}"))
            .with_labels(vec![here("evaluated here".into())]),
        InstErrorKind::ShapeMismatch { what, left, right } => d
            .with_message(format!("{what} do not fit: {left} against {right}"))
            .with_labels(vec![here("here".into())]),
        InstErrorKind::NotAConnector { name } => d
            .with_message(format!("`{name}` is not a connector"))
            .with_labels(vec![here("connect joins connectors".into())]),
        InstErrorKind::CyclicExtends { class } => d
            .with_message(format!("class `{class}` extends itself"))
            .with_labels(vec![here("through this".into())]),
        InstErrorKind::TooDeep { path, limit } => d
            .with_message(format!(
                "components nest deeper than {limit} levels at `{path}`"
            ))
            .with_labels(vec![here("a class that contains itself?".into())]),
        InstErrorKind::TooLarge { what, size, limit } => d
            .with_message(format!("{what} has {size} elements; the limit is {limit}"))
            .with_labels(vec![here("declared here".into())])
            .with_notes(vec![
                "hydrosim expands arrays into scalars; a model this large would exhaust the memory"
                    .into(),
            ]),
        InstErrorKind::Unbalanced {
            equations,
            unknowns,
            free,
            culprits,
        } => {
            let mut notes = vec![format!("{equations} equation(s) for {unknowns} unknown(s)")];
            notes.extend(culprit_notes(culprits));
            if !free.is_empty() {
                notes.push(format!("appearing in no equation: {}", free.join(", ")));
            }
            let mut labels = vec![here("in this model".into())];
            labels.extend(culprits.iter().take(MAX_CULPRITS).map(|c| {
                Label::secondary(c.span.file, c.span.range()).with_message(format!(
                    "`{}`: {} unknown(s), {} equation(s)",
                    c.path, c.unknowns, c.equations
                ))
            }));
            d.with_message("the model is not balanced")
                .with_labels(labels)
                .with_notes(notes)
        }
        InstErrorKind::CyclicBindings { cycle } => d
            .with_message(format!(
                "parameter bindings depend on each other: {}",
                cycle.join(" -> ")
            ))
            .with_labels(vec![here("needed here".into())])
            .with_notes(vec![
                "give one of them a value that does not depend on the others".into(),
            ]),
        InstErrorKind::FinalModified { name } => d
            .with_message(format!("`{name}` is final and cannot be modified"))
            .with_labels(vec![here("this modification".into())])
            .with_notes(vec![
                "a `final` element keeps the value its class gives it".into(),
            ]),
        InstErrorKind::DisabledComponent { path, declared } => d
            .with_message(format!(
                "`{path}` is a conditional component whose condition is false"
            ))
            .with_labels(vec![
                here("used here".into()),
                Label::secondary(declared.file, declared.range())
                    .with_message("declared here, with its condition"),
            ])
            .with_notes(vec![
                "a disabled component exists only in `connect` equations, which are removed \
                 with it; other uses need the same condition (an if-equation)"
                    .into(),
            ]),
        InstErrorKind::IncompatibleRedeclaration {
            name,
            class,
            constraint,
            missing,
        } => d
            .with_message(format!(
                "`{class}` cannot replace `{name}`: it has no element `{missing}`"
            ))
            .with_labels(vec![here("this redeclaration".into())])
            .with_notes(vec![format!(
                "a redeclared class must have every public element of the constraining class \
                 `{constraint}`"
            )]),
        InstErrorKind::FinalRedeclared { name } => d
            .with_message(format!(
                "`{name}` was redeclared `final` and cannot be redeclared again"
            ))
            .with_labels(vec![here("this redeclaration".into())]),
        InstErrorKind::NotReplaceable { name } => d
            .with_message(format!("`{name}` is not replaceable"))
            .with_labels(vec![here("this redeclaration".into())])
            .with_notes(vec![
                "only an element declared `replaceable` can be redeclared".into(),
            ]),
        InstErrorKind::MissingInner { name } => d
            .with_message(format!("no `inner {name}` for this `outer {name}`"))
            .with_labels(vec![here("declared `outer` here".into())])
            .with_notes(vec![format!(
                "an enclosing model must declare `inner ... {name}`, which this component refers to"
            )]),
        InstErrorKind::InnerMismatch {
            name,
            inner,
            outer,
            missing,
        } => d
            .with_message(format!(
                "the `inner {name}` (`{inner}`) does not fit `outer {outer} {name}`: it has no \
                 element `{missing}`"
            ))
            .with_labels(vec![here("declared `outer` here".into())])
            .with_notes(vec![
                "the inner component's class must have every public element of the outer one's"
                    .into(),
            ]),
        InstErrorKind::OuterModified { name } => d
            .with_message(format!("the `outer` component `{name}` cannot be modified"))
            .with_labels(vec![here("this declaration".into())])
            .with_notes(vec![
                "an `outer` component takes its values from the `inner` one; modify that".into(),
            ]),
        InstErrorKind::ProtectedAccess { name, class } => d
            .with_message(format!("`{name}` is protected in `{class}`"))
            .with_labels(vec![here("used from outside that class".into())])
            .with_notes(vec![
                "protected elements are visible only inside their class and the classes that \
                 extend it (spec 4.1)"
                    .into(),
            ]),
        InstErrorKind::WrongArgument {
            function,
            expected,
            found,
        } => d
            .with_message(format!("`{function}` expects {expected}, not {found}"))
            .with_labels(vec![here("this call".into())]),
        InstErrorKind::PredefinedWithComponents { class, base } => d
            .with_message(format!(
                "`{class}` extends the predefined type `{base}` and declares components"
            ))
            .with_labels(vec![here("used as a type here".into())])
            .with_notes(vec![
                "a class extending `Real`, `Integer`, `Boolean` or `String` is that type with \
                 other attributes; it may hold functions and constants, not components (spec 4.9)"
                    .into(),
            ]),
        InstErrorKind::NotAFunction { name } => d
            .with_message(format!("`{name}` is called but is not a function"))
            .with_labels(vec![here("a function name is expected here".into())]),
        InstErrorKind::Overconstrained { what } => d
            .with_message(format!("overdetermined connectors: {what}"))
            .with_labels(vec![here("here".into())])
            .with_notes(vec![
                "each connected set of overdetermined connectors needs exactly one root: one \
                 `Connections.root`, or `Connections.potentialRoot`s to choose from (spec 9.4)"
                    .into(),
            ]),
        // The evaluator found the error, so its code (E03xx) is the one shown: it says what
        // went wrong, where E0412 would only say that something did.
        InstErrorKind::Evaluation { what, error } => {
            let inner = super::eval_diagnostic(error);
            let mut inner_labels = inner.labels.into_iter();
            let label = inner_labels
                .next()
                .map_or_else(|| "evaluated here".to_string(), |l| l.message);
            let mut labels = vec![here(label)];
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
    }
}

/// Components named one by one in an unbalanced-model error; the rest are counted.
const MAX_CULPRITS: usize = 5;

/// One note per component that is not locally balanced (spec 4.7).
fn culprit_notes(culprits: &[crate::instantiate::Unbalanced]) -> Vec<String> {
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
