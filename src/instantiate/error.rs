//! Instantiation errors as plain data; `diagnostics::instantiate` words them.

use crate::syntax::ast::Span;

#[derive(Clone, Debug, PartialEq)]
pub struct InstError {
    pub kind: InstErrorKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum InstErrorKind {
    /// No class of that name is visible (`--model` or the model argument).
    UnknownClass {
        name: String,
        suggestions: Vec<String>,
    },
    /// A name in an expression, a type or an extends clause that resolves to nothing.
    UnknownName {
        name: String,
        suggestions: Vec<String>,
    },
    /// A modifier names an element the class does not have.
    UnknownModifier {
        name: String,
        class: String,
        suggestions: Vec<String>,
    },
    /// A component's type names something that is not a class (a component, a function...).
    NotAType { name: String },
    /// A language construct that instantiation does not handle yet.
    Unsupported { construct: String },
    /// A value that must be known when compiling (array size, for-range, condition) is not.
    NotStructural { what: String, reason: String },
    /// Two sides of an equation or connection do not fit: array sizes or connector shapes.
    ShapeMismatch {
        what: String,
        left: String,
        right: String,
    },
    /// `connect` of something that is not a connector.
    NotAConnector { name: String },
    /// A class extends itself (directly or through others).
    CyclicExtends { class: String },
    /// Instantiation nests deeper than the limit (a component of its own class).
    TooDeep { path: String, limit: usize },
    /// An array declaration (or the model as a whole) has more elements than the limit.
    TooLarge {
        what: String,
        size: u128,
        limit: usize,
    },
    /// Equations and unknowns do not balance.
    Unbalanced {
        equations: usize,
        unknowns: usize,
        free: Vec<String>,
        /// The deepest components whose own counts differ (spec 4.7).
        culprits: Vec<Unbalanced>,
    },
    /// Parameter bindings that need each other's values: `n = m + 1`, `m = n`.
    CyclicBindings { cycle: Vec<String> },
    /// A modifier changes an element declared or modified `final`.
    FinalModified { name: String },
    /// A conditional component whose condition is false, used outside `connect`.
    DisabledComponent { path: String, declared: Span },
    /// A redeclared class lacks a public element of the constraining class.
    IncompatibleRedeclaration {
        name: String,
        class: String,
        constraint: String,
        missing: String,
    },
    /// A redeclaration of an element that was redeclared `final` further in.
    FinalRedeclared { name: String },
    /// A redeclaration of an element that is not declared `replaceable`.
    NotReplaceable { name: String },
    /// An `outer` component with no `inner` of the same name in an enclosing instance.
    MissingInner { name: String },
    /// A warning (spec 5.4): no `inner` for an `outer` whose class can be instantiated, so
    /// one of the outer's class was added at the top of the model.
    DefaultInner { name: String, class: String },
    /// A warning (spec 5.4): an `inner outer` component of the model simulated itself, whose
    /// outer part has no enclosing instance: it is an `inner` only.
    InnerOuterAtTop { name: String },
    /// The `inner` component's class lacks a public element of the `outer` one's.
    InnerMismatch {
        name: String,
        inner: String,
        outer: String,
        missing: String,
    },
    /// A modifier on an `outer` component (its values are the `inner` one's).
    OuterModified { name: String },
    /// A protected element named by dot notation from outside its class (spec 4.1).
    ProtectedAccess { name: String, class: String },
    /// A conversion (`Integer(e)`, `String(x)`) given an argument of the wrong kind.
    WrongArgument {
        function: String,
        expected: String,
        found: String,
    },
    /// A class extending a predefined type that declares components (spec 4.9).
    PredefinedWithComponents { class: String, base: String },
    /// A call of a name that is a component, not a function (spec 5.3.2).
    NotAFunction { name: String },
    /// The virtual connection graph of overdetermined connectors is wrong (spec 9.4).
    Overconstrained { what: String },
    /// A rule of the language broken (`rules`): the rule gives the code and its statement.
    RuleBroken {
        rule: super::rules::Rule,
        message: String,
    },
    /// A named argument that names no input of the function (spec 12.4.1).
    UnknownArgument {
        function: String,
        name: String,
        suggestions: Vec<String>,
    },
    /// An input given an argument twice: by position and by name, or by name twice.
    DuplicateArgument { function: String, name: String },
    /// Inputs without a default that a call gives no argument.
    MissingArguments {
        function: String,
        missing: Vec<String>,
    },
    /// More positional arguments than the function has inputs.
    TooManyArguments {
        function: String,
        given: usize,
        inputs: usize,
    },
    /// A function's `derivative` annotation (spec 12.7.1) is wrong (E0456-E0459).
    /// A class extends, or a call of the function it completes, refused (E0470-E0472).
    ClassExtension {
        fault: super::class_extends::ClassExtensionFault,
    },
    DerivativeAnnotation {
        function: String,
        fault: super::function_derivatives::DerivativeFault,
    },
    /// A rule of stream or expandable connectors broken (spec 15, 9.1.3: E0464-E0467).
    Connector {
        fault: super::stream::ConnectorFault,
    },
    /// An impure function called where only pure ones may be (spec 12.3; E0492, E0493).
    Purity {
        function: String,
        fault: super::purity::PurityFault,
    },
    /// The evaluator failed on a value needed now (`what`: "an array size", ...).
    Evaluation {
        what: String,
        error: crate::eval::EvalError,
    },
}

/// A component that is not locally balanced: its own unknowns and equations.
#[derive(Clone, Debug, PartialEq)]
pub struct Unbalanced {
    pub path: String,
    pub class: String,
    pub unknowns: usize,
    pub equations: usize,
    /// The component's declaration.
    pub span: Span,
}

impl InstError {
    pub fn new(kind: InstErrorKind, span: Span) -> InstError {
        InstError { kind, span }
    }

    /// Whether this is a warning: shown, but the model is accepted.
    pub fn is_warning(&self) -> bool {
        matches!(
            self.kind,
            InstErrorKind::DefaultInner { .. } | InstErrorKind::InnerOuterAtTop { .. }
        )
    }

    pub fn code(&self) -> &'static str {
        match self.kind {
            InstErrorKind::RuleBroken { rule, .. } => rule.code(),
            InstErrorKind::DerivativeAnnotation { ref fault, .. } => fault.code(),
            InstErrorKind::ClassExtension { ref fault } => fault.code(),
            InstErrorKind::Connector { ref fault } => fault.code(),
            InstErrorKind::Purity { ref fault, .. } => fault.code(),
            InstErrorKind::UnknownClass { .. } => "E0401",
            InstErrorKind::UnknownName { .. } => "E0402",
            InstErrorKind::UnknownModifier { .. } => "E0403",
            InstErrorKind::NotAType { .. } => "E0404",
            InstErrorKind::Unsupported { .. } => "E0405",
            InstErrorKind::NotStructural { .. } => "E0406",
            InstErrorKind::ShapeMismatch { .. } => "E0407",
            InstErrorKind::NotAConnector { .. } => "E0408",
            InstErrorKind::CyclicExtends { .. } => "E0409",
            InstErrorKind::TooDeep { .. } => "E0410",
            InstErrorKind::TooLarge { .. } => "E0430",
            InstErrorKind::Unbalanced { .. } => "E0411",
            InstErrorKind::Evaluation { .. } => "E0412",
            InstErrorKind::CyclicBindings { .. } => "E0413",
            InstErrorKind::FinalModified { .. } => "E0414",
            InstErrorKind::DisabledComponent { .. } => "E0415",
            InstErrorKind::IncompatibleRedeclaration { .. } => "E0416",
            InstErrorKind::FinalRedeclared { .. } => "E0417",
            InstErrorKind::NotReplaceable { .. } => "E0418",
            InstErrorKind::MissingInner { .. } => "E0419",
            InstErrorKind::DefaultInner { .. } => "E0473",
            InstErrorKind::InnerOuterAtTop { .. } => "E0428",
            InstErrorKind::InnerMismatch { .. } => "E0420",
            InstErrorKind::OuterModified { .. } => "E0421",
            InstErrorKind::ProtectedAccess { .. } => "E0422",
            InstErrorKind::WrongArgument { .. } => "E0423",
            InstErrorKind::PredefinedWithComponents { .. } => "E0424",
            InstErrorKind::NotAFunction { .. } => "E0425",
            InstErrorKind::Overconstrained { .. } => "E0426",
            InstErrorKind::UnknownArgument { .. } => "E0460",
            InstErrorKind::DuplicateArgument { .. } => "E0461",
            InstErrorKind::MissingArguments { .. } => "E0462",
            InstErrorKind::TooManyArguments { .. } => "E0463",
        }
    }
}

/// Names close to `wanted` among `candidates`, closest first (at most three), for "did you
/// mean". Close means an edit distance of at most a third of the length, and at least one.
pub fn suggestions<'a>(wanted: &str, candidates: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let limit = (wanted.chars().count() / 3).max(1);
    let mut scored: Vec<(usize, &str)> = candidates
        .into_iter()
        .map(|c| (edit_distance(wanted, c), c))
        .filter(|(d, c)| *d <= limit && *c != wanted)
        .collect();
    scored.sort();
    scored.dedup();
    scored
        .into_iter()
        .take(3)
        .map(|(_, c)| c.to_string())
        .collect()
}

/// Levenshtein distance, counting a case change as half an edit rounded down (so `port_A`
/// is close to `port_a`).
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cost = usize::from(!ca.eq_ignore_ascii_case(cb));
            let next = (row[j] + 1).min(row[j + 1] + 1).min(diagonal + cost);
            diagonal = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_close_names_closest_first() {
        let names = ["port_a", "port_b", "volume", "p"];
        assert_eq!(suggestions("prot_a", names), vec!["port_a"]);
        assert_eq!(suggestions("port_c", names), vec!["port_a", "port_b"]);
        assert_eq!(suggestions("PORT_A", names), vec!["port_a", "port_b"]);
        assert!(suggestions("xyz", names).is_empty());
    }
}
