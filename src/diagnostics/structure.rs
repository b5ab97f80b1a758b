//! Words for structural-analysis errors.
//!
//! Reads a [`StructureError`] (plain data from `structure`); produces a codespan
//! diagnostic at the equation or declaration at fault, with a label for every equation and
//! variable a structural singularity involves.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use crate::structure::{Culprit, ParameterProblem, StructureError, StructureErrorKind as Kind};
use crate::syntax::ast::FileId;

pub fn structure_diagnostic(e: &StructureError) -> Diagnostic<FileId> {
    let (message, label, notes) = words(&e.kind);
    let mut labels = Vec::new();
    if e.origin.span.range().end > 0 {
        labels.push(Label::primary(e.origin.span.file, e.origin.span.range()).with_message(label));
    }
    if let Kind::Singular {
        over_equations,
        under_variables,
    } = &e.kind
    {
        labels.extend(
            over_equations
                .iter()
                .skip(1)
                .map(|c| secondary(c, "over-determined")),
        );
        labels.extend(
            under_variables
                .iter()
                .map(|c| secondary(c, "under-determined")),
        );
    }
    Diagnostic::error()
        .with_code(e.code())
        .with_message(message)
        .with_labels(labels)
        .with_notes(notes)
}

fn secondary(c: &Culprit, what: &str) -> Label<FileId> {
    Label::secondary(c.origin.span.file, c.origin.span.range())
        .with_message(format!("{what}: {}", c.text))
}

fn names(list: &[Culprit]) -> String {
    list.iter()
        .map(|c| format!("`{}`", c.text))
        .collect::<Vec<_>>()
        .join(", ")
}

fn words(kind: &Kind) -> (String, String, Vec<String>) {
    let simple = |m: String, l: &str| (m, l.to_string(), Vec::new());
    match kind {
        Kind::Unsupported { construct } => simple(
            format!("not supported by the simulator yet: {construct}"),
            "here",
        ),
        Kind::StringInEquation { name } => simple(
            format!("`{name}` is a String, which an equation cannot solve for"),
            "used here",
        ),
        Kind::ParameterValue { name, problem } => simple(
            format!(
                "the value of parameter `{name}` cannot be computed: {}",
                parameter_problem(problem)
            ),
            "declared here",
        ),
        Kind::IfBranchSizes { counts } => simple(
            format!(
                "the branches of this if-equation have {} equations: each branch needs as many",
                counts
                    .iter()
                    .map(|c| c.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            "this if-equation",
        ),
        Kind::ReinitOutsideWhen => simple(
            "`reinit` is only allowed inside a when-clause".into(),
            "here",
        ),
        Kind::WhenEquationForm => simple(
            "an equation in a when-clause must be `v = expression` for a variable `v`".into(),
            "this equation",
        ),
        Kind::ReinitNotState { name } => simple(
            format!("`reinit` of `{name}`, which is not a state"),
            "here",
        ),
        Kind::Derivative { reason } => simple(format!("cannot differentiate: {reason}"), "here"),
        Kind::AlwaysNotState { name } => (
            format!("`{name}` has `stateSelect = StateSelect.always`, but it cannot be a state"),
            "declared here".into(),
            vec![
                "no equation reads its derivative, not even after index reduction: \
                 `always` asks for a state, and a variable without `der` is none \
                 (spec 4.9.7.1)"
                    .into(),
            ],
        ),
        Kind::DiscreteOutsideWhen { name } => (
            format!("`{name}` is a discrete Real that no when-clause assigns"),
            "declared `discrete` here".into(),
            vec![
                "a Real declared `discrete` changes only at events: it is assigned in a \
                 when-clause (equation or algorithm), not by an equation that holds at all \
                 times (spec 4.5)"
                    .into(),
            ],
        ),
        Kind::Singular {
            over_equations,
            under_variables,
        } => {
            let mut notes = Vec::new();
            if !over_equations.is_empty() {
                notes.push(format!(
                    "over-determined equations: {}",
                    names(over_equations)
                ));
            }
            if !under_variables.is_empty() {
                notes.push(format!(
                    "variables no equation can be solved for: {}",
                    names(under_variables)
                ));
            }
            let message = "the equations cannot be solved for the unknowns (structurally singular)"
                .to_string();
            let label = if over_equations.is_empty() {
                "no equation determines this variable"
            } else {
                "this equation is one too many"
            };
            (message, label.into(), notes)
        }
        Kind::InitializationBalance {
            equations,
            unknowns,
            free,
            over,
        } => {
            let mut notes = Vec::new();
            if !free.is_empty() {
                notes.push(format!("not determined: {}", names(free)));
            }
            if !over.is_empty() {
                notes.push(format!("too many: {}", names(over)));
            }
            (
                format!(
                    "the initialization has {} for {}",
                    count(*equations, "equation"),
                    count(*unknowns, "unknown")
                ),
                "here".into(),
                notes,
            )
        }
    }
}

fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// Why a parameter has no value, as the end of a sentence.
fn parameter_problem(problem: &ParameterProblem) -> String {
    match problem {
        ParameterProblem::NotConstant => "its binding is not constant".into(),
        ParameterProblem::NotFinite(x) => format!("its value is {x}"),
        ParameterProblem::CallFailed(call) => super::call_failure_text(call),
        ParameterProblem::DependsOnItself => "its binding depends on itself".into(),
        ParameterProblem::NoValue => "it has no value".into(),
    }
}
