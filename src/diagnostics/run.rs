//! Words for a run that stopped early. Reads a [`RunFailure`] (plain data gathered by the
//! pipeline); produces its code, message, label and notes ([`RunFailureText`]) and from them
//! a diagnostic with the time in the message, a label at the equation at fault when there is
//! one, the failure's notes and a last note that the results so far are kept.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use super::call_failure_text;
use crate::pipeline::{
    Changed, Culprits, Domain, DomainCall, EquationRef, RunFailure, RunFailureKind,
};
use crate::syntax::ast::{FileId, Span};

/// A run failure in words.
#[derive(Clone, Debug, PartialEq)]
pub struct RunFailureText {
    pub code: &'static str,
    pub message: String,
    /// The equation at fault, with what to say under its source line.
    pub at: Option<(Span, String)>,
    pub notes: Vec<String>,
}

pub fn run_failure_diagnostic(f: &RunFailure, kept_until: f64) -> Diagnostic<FileId> {
    let text = run_failure_text(f);
    let message = if f.t.is_nan() {
        format!("the simulation failed: {}", text.message)
    } else {
        format!("the simulation failed at t = {}: {}", f.t, text.message)
    };
    let labels = text
        .at
        .iter()
        .map(|(span, text)| Label::primary(span.file, span.range()).with_message(text.clone()))
        .collect();
    let mut notes = text.notes;
    notes.push(format!("the results up to t = {kept_until} are kept"));
    Diagnostic::error()
        .with_code(text.code)
        .with_message(message)
        .with_labels(labels)
        .with_notes(notes)
}

/// The failure's code, message, label and notes (the failed call of a user function first).
pub fn run_failure_text(f: &RunFailure) -> RunFailureText {
    let mut text = kind_text(&f.kind, f.t);
    if let Some(call) = &f.failed_call {
        text.notes.insert(0, call_failure_text(call));
    }
    text.code = f.code();
    text
}

fn plain(message: String) -> RunFailureText {
    RunFailureText {
        code: "",
        message,
        at: None,
        notes: Vec::new(),
    }
}

fn kind_text(kind: &RunFailureKind, t: f64) -> RunFailureText {
    use RunFailureKind as K;
    match kind {
        K::CallFailed(call) => plain(call_failure_text(call)),
        K::Assertion { message } => plain(format!("assertion failed: {message}")),
        K::Timeout => plain("the wall-clock time limit (--timeout) was reached".into()),
        K::Interrupted => plain("interrupted".into()),
        K::Output { error } => plain(format!("writing results failed: {error}")),
        K::StepFailed { h, message } => plain(format!(
            "the integrator could not take a step (step size {h:e}): {message}; the \
             solution may grow without bound here, or a value may jump without an event"
        )),
        K::TooManySteps { steps } => plain(format!(
            "the integrator took the maximum number of steps ({steps})"
        )),
        K::EventFailed => plain(format!("the event at t = {t} could not be completed")),
        K::InvalidOptions { message } => plain(format!("invalid solver options: {message}")),
        K::InvalidModel { message } => plain(format!("invalid model: {message}")),
        K::Newton {
            residual,
            culprits,
            domain,
        } => newton(*residual, culprits, domain),
        K::InitNewton { residual } => plain(format!(
            "the initialization did not converge (residual {residual:e})"
        )),
        K::Internal { message } => plain(format!("internal error: {message}")),
        K::NotSettled {
            iterations,
            changing,
            reinit,
        } => not_settled(*iterations, changing, *reinit),
        K::RelationsCycle { culprits } => relations_cycle(culprits),
        K::InconsistentInit { equations, at } => inconsistent_init(equations, *at),
        K::SolverPanic { message, method } => solver_panic(message, *method),
        K::OutOfRange {
            name,
            value,
            min,
            max,
            declared,
        } => out_of_range(name, *value, (*min, *max), *declared),
        K::Chattering {
            events,
            window,
            relations,
        } => chattering(*events, *window, relations),
        K::StateNotFinite { state } => plain(format!(
            "the state `{state}` is not finite (NaN or infinite) after an event"
        )),
        K::OutputNotFinite { name } => plain(format!(
            "the result `{name}` is not finite (NaN or infinite)"
        )),
        K::DerivativeNotFinite { state } => plain(format!(
            "the derivative of `{state}` is not finite (NaN or infinite)"
        )),
        K::NonFinite {
            value,
            culprits,
            domain,
        } => non_finite(value.as_ref(), culprits, domain),
    }
}

fn newton(residual: f64, culprits: &Culprits, domain: &Domain) -> RunFailureText {
    let mut f = plain(format!(
        "Newton's method did not converge (residual {residual:e}) on {}",
        equation_list(&culprits.equations)
    ));
    f.at = culprits.at.map(|s| (s, "in this equation".into()));
    f.notes.push(format!(
        "at the last iterate it reads {}",
        inputs(&culprits.reads)
    ));
    add_domain_notes(&mut f, domain);
    f
}

fn not_settled(iterations: usize, changing: &[Changed], reinit: bool) -> RunFailureText {
    let mut names: Vec<String> = changing
        .iter()
        .map(|c| format!("`{}` ({} -> {})", c.name, c.pre, c.now))
        .collect();
    if reinit {
        names.push("a state set by `reinit`".into());
    }
    let mut f = plain(format!(
        "the event iteration did not settle after {iterations} passes: {} kept changing",
        names.join(", ")
    ));
    f.notes.push(
        "when-clauses whose assignments make their own or each other's conditions become true again (two branches that undo each other) loop; make the conditions exclusive or give the switch hysteresis".into(),
    );
    f
}

fn inconsistent_init(equations: &[(EquationRef, f64)], at: Option<Span>) -> RunFailureText {
    let listed: Vec<EquationRef> = equations.iter().map(|e| e.0.clone()).collect();
    let mut f = plain(format!(
        "the initialization is over-determined and inconsistent: {} {} not hold where the other initial equations put the start",
        equation_list(&listed),
        if listed.len() == 1 { "does" } else { "do" }
    ));
    f.at = at.map(|s| (s, "this equation does not hold".into()));
    for (e, r) in equations {
        f.notes.push(format!("`{}` misses by {r:e}", e.text));
    }
    f.notes
        .push("remove the condition that repeats another, or make the two agree".into());
    f
}

fn relations_cycle(culprits: &Culprits) -> RunFailureText {
    let mut f = plain(format!(
        "the relations inside the algebraic loop {} do not settle: solved with one set of their values, the solution gives them other values, and back",
        equation_list(&culprits.equations)
    ));
    f.at = culprits.at.map(|s| (s, "in this loop".into()));
    f.notes.push(format!(
        "at the last pass it reads {}",
        inputs(&culprits.reads)
    ));
    f.notes.push(
        "a switching element whose own flow decides its state (a check valve in series with an orifice) needs a law that is continuous at the switching point, hysteresis, or a small volume between the elements".into(),
    );
    f
}

/// A panic inside the numeric library, caught by the solver.
/// A result outside its variable's `min`/`max`: usually a diverged run.
fn out_of_range(
    name: &str,
    value: f64,
    range: (f64, f64),
    declared: Option<Span>,
) -> RunFailureText {
    let bound = |b: f64| {
        if b.is_finite() {
            format!("{b}")
        } else {
            "none".into()
        }
    };
    let (side, limit) = if value < range.0 {
        ("min", range.0)
    } else {
        ("max", range.1)
    };
    let mut f = plain(format!(
        "`{name}` = {} left its range ({side} = {limit}): the run diverged or left the model's domain",
        readable(value)
    ));
    f.at = declared.map(|span| {
        let label = format!(
            "`{name}` has min = {}, max = {}",
            bound(range.0),
            bound(range.1)
        );
        (span, label)
    });
    f.notes.push(
        "a value far outside its declared range usually means the integration diverged: try a tighter `--tolerance` or another `--method`, or check the component's parameters".into(),
    );
    f
}

/// `value` in plain notation where that is short, else in exponent notation.
fn readable(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude == 0.0 || (1e-3..1e6).contains(&magnitude) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

fn solver_panic(message: &str, method: Option<&str>) -> RunFailureText {
    let mut f = plain(format!(
        "the integrator failed internally (a panic in the solver library): {message}"
    ));
    let method = method.map_or("this method".to_string(), |m| format!("`--method {m}`"));
    f.notes.push(format!(
        "this is a defect of hydrosim or its solver, not of the model: please report it; meanwhile try another method than {method} (e.g. `--method bdf`) or a tighter `--tolerance`"
    ));
    f
}

fn chattering(events: usize, window: f64, relations: &[String]) -> RunFailureText {
    let relations: Vec<String> = relations.iter().map(|r| format!("`{r}`")).collect();
    let mut f = plain(format!(
        "chattering, {events} events within {window:e} s, switching {}",
        relations.join(", ")
    ));
    f.notes
        .push("add hysteresis or dynamics to the component that switches".into());
    f
}

fn non_finite(
    value: Option<&(String, f64)>,
    culprits: &Culprits,
    domain: &Domain,
) -> RunFailureText {
    let what = match value {
        Some((name, value)) => format!("`{name}` = {value}"),
        None => "a block's unknowns".into(),
    };
    let mut f = plain(format!(
        "{what} is not finite, computed from {}",
        equation_list(&culprits.equations)
    ));
    f.at = culprits
        .at
        .map(|s| (s, "this equation gives NaN or infinity".into()));
    f.notes
        .push(format!("it reads {}", inputs(&culprits.reads)));
    add_domain_notes(&mut f, domain);
    f
}

/// `sqrt` of a negative argument and the like: the message names the call, the argument's
/// value and the component; the message it replaces becomes the first note, further calls
/// out of their domain the next ones, then a hint.
fn add_domain_notes(f: &mut RunFailureText, domain: &Domain) {
    let Some(first) = domain.calls.first() else {
        return;
    };
    let component = if domain.component.is_empty() {
        String::new()
    } else {
        format!(" (in component `{}`)", domain.component)
    };
    let describe = |c: &DomainCall| {
        format!(
            "`{}` called with `{}` = {:e}, outside its domain{component}",
            c.function, c.argument, c.value
        )
    };
    let computed = std::mem::replace(&mut f.message, describe(first));
    f.notes.insert(0, computed);
    f.notes
        .extend(domain.calls.iter().skip(1).take(2).map(describe));
    f.notes.push(domain_hint(first.function).into());
}

fn domain_hint(function: &str) -> &'static str {
    match function {
        "sqrt" => {
            "guard the argument: `sqrt(max(x, 0))`, or `sign(x)*sqrt(abs(x))` for a flow in both directions (a regularised root near 0 keeps the Jacobian finite)"
        }
        "log" | "log10" => {
            "the argument must stay positive: check the sign of what it reads, or bound it with `max(x, small)`"
        }
        "asin" | "acos" => {
            "the argument must stay within [-1, 1]: bound it with `min(max(x, -1), 1)`"
        }
        _ => {
            "a negative base has a real power only for an integer exponent: use `abs(x)^e` with the sign taken apart"
        }
    }
}

/// How many equations of a block a failure message quotes: a loop of the Modelica Standard
/// Library's friction or transistor models holds 40-60, more than a reader can take in.
const EQUATIONS_QUOTED: usize = 8;

/// "`a = b` (in pipe), `c = d`"; past [`EQUATIONS_QUOTED`], "... and 52 more equations of
/// the block (`hydrosim flatten --emit blt` lists them)".
fn equation_list(equations: &[EquationRef]) -> String {
    let mut quoted: Vec<String> = equations
        .iter()
        .take(EQUATIONS_QUOTED)
        .map(|e| {
            if e.component.is_empty() {
                format!("`{}`", e.text)
            } else {
                format!("`{}` (in {})", e.text, e.component)
            }
        })
        .collect();
    if equations.len() > EQUATIONS_QUOTED {
        quoted.push(format!(
            "and {} more equations of the block (`hydrosim flatten --emit blt` lists them)",
            equations.len() - EQUATIONS_QUOTED
        ));
    }
    quoted.join(", ")
}

/// The variables read and their values, e.g. `p1 = 1e5, p2 = 2e5`: sorted, at most 12.
fn inputs(reads: &[(String, f64)]) -> String {
    let mut read: Vec<String> = reads
        .iter()
        .map(|(name, value)| format!("{name} = {value}"))
        .collect();
    read.sort();
    if read.len() > 12 {
        let more = read.len() - 12;
        read.truncate(12);
        read.push(format!("and {more} more"));
    }
    if read.is_empty() {
        "no variables".into()
    } else {
        read.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn block(n: usize) -> Vec<EquationRef> {
        (0..n)
            .map(|i| EquationRef {
                text: format!("0 = x{i}"),
                component: if i == 0 { "pipe".into() } else { String::new() },
            })
            .collect()
    }

    #[test]
    fn a_short_block_is_quoted_whole() {
        let text = equation_list(&block(EQUATIONS_QUOTED));
        assert!(text.starts_with("`0 = x0` (in pipe), `0 = x1`"), "{text}");
        assert!(
            text.ends_with(&format!("`0 = x{}`", EQUATIONS_QUOTED - 1)),
            "{text}"
        );
        assert!(!text.contains("more"), "{text}");
    }

    #[test]
    fn a_long_block_is_quoted_up_to_the_limit_and_counts_the_rest() {
        let text = equation_list(&block(EQUATIONS_QUOTED + 32));
        assert!(
            text.contains(&format!("`0 = x{}`", EQUATIONS_QUOTED - 1)),
            "{text}"
        );
        assert!(
            !text.contains(&format!("`0 = x{}`", EQUATIONS_QUOTED)),
            "{text}"
        );
        assert!(
            text.ends_with(
                "and 32 more equations of the block (`hydrosim flatten --emit blt` lists them)"
            ),
            "{text}"
        );
    }
}
