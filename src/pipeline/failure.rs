//! Why a run stopped early, in the model's words: reads the integrator's error, the model's
//! remembered evaluation failure and the analysis, and produces a [`RunFailure`] (plain data,
//! rendered by `diagnostics::run`). For a value that is not finite it re-evaluates the system
//! at the failing state to find the equation that produced it; nothing else is changed.

use crate::diagnostics::call_failure_text;
use crate::flat::FlatModel;
use crate::runtime::{DomainViolation, EvalFailure, EventFailure, NonFiniteSite, SimModel};
use crate::solve::SolveError;
use crate::structure::{Analysis, equation_text, expr_text};
use crate::symbolic::{ExprId, Node, reachable};
use crate::syntax::ast::Span;

/// A run that stopped before its stop time. The results up to `t` were written.
#[derive(Clone, Debug, PartialEq)]
pub struct RunFailure {
    pub code: &'static str,
    pub t: f64,
    pub message: String,
    /// The equation at fault, with what to say under its source line.
    pub at: Option<(Span, String)>,
    pub notes: Vec<String>,
}

impl std::fmt::Display for RunFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "at t = {}: {}", self.t, self.message)?;
        for note in &self.notes {
            write!(f, "; {note}")?;
        }
        Ok(())
    }
}

impl RunFailure {
    fn new(code: &'static str, t: f64, message: String) -> RunFailure {
        RunFailure {
            code,
            t,
            message,
            at: None,
            notes: Vec::new(),
        }
    }
}

/// What the report may read: the model as run, the analysis, the flat model.
pub(super) struct Context<'a> {
    pub model: &'a SimModel,
    pub analysis: &'a Analysis,
    pub flat: &'a FlatModel,
    /// The method the run used (named in hints).
    pub method: Option<&'static str>,
}

/// The integrator's `error` as the user should read it, with the first failed call of a
/// user function (whose NaN is often the cause) as a note.
pub(super) fn describe(error: &SolveError, cx: &Context) -> RunFailure {
    if let Some((t, call)) = &cx.model.call_failure {
        return RunFailure::new("E0537", *t, call_failure_text(call));
    }
    let mut f = describe_error(error, cx);
    let call = cx.model.sys.borrow().model.functions.failure();
    if let Some(call) = call {
        f.notes.insert(0, call_failure_text(&call));
    }
    f
}

fn describe_error(error: &SolveError, cx: &Context) -> RunFailure {
    if let (true, Some(message)) = (cx.model.assert_failed, cx.model.pending_stop.as_ref()) {
        return assertion(error_time(error), message);
    }
    if let Some((t, failure)) = cx.model.failure.borrow().as_ref() {
        return evaluation(*t, failure, cx);
    }
    if let Some((t, failure)) = &cx.model.event_failure {
        return event_failure(*t, failure, cx);
    }
    match error {
        SolveError::SolverPanicked { t, message } => solver_panic(*t, message, cx),
        SolveError::Chattering {
            t,
            events,
            window,
            roots,
        } => chattering(*t, *events, *window, roots, cx),
        SolveError::NonFinite {
            t,
            index,
            x,
            in_rhs,
        } => non_finite(*t, *index, x, *in_rhs, cx),
        SolveError::Timeout { t } => RunFailure::new(
            "E0536",
            *t,
            "the wall-clock time limit (--timeout) was reached".into(),
        ),
        SolveError::Interrupted { t } => RunFailure::new("E0536", *t, "interrupted".into()),
        SolveError::Output { t, error } => {
            RunFailure::new("E0522", *t, format!("writing results failed: {error}"))
        }
        SolveError::StepFailed { t, h, message, .. } => RunFailure::new(
            "E0530",
            *t,
            format!(
                "the integrator could not take a step (step size {h:e}): {message}; the \
                 solution may grow without bound here, or a value may jump without an event"
            ),
        ),
        SolveError::TooManySteps { t, steps } => RunFailure::new(
            "E0530",
            *t,
            format!("the integrator took the maximum number of steps ({steps})"),
        ),
        other => RunFailure::new("E0530", error_time(other), other.to_string()),
    }
}

/// A failed `assert` (or `terminate` with an error) that stopped the run.
pub(super) fn assertion(t: f64, message: &str) -> RunFailure {
    // The runtime's text says "assertion failed at t = ...: the model's message".
    let own = message
        .strip_prefix("assertion failed at t = ")
        .and_then(|rest| rest.split_once(": "))
        .map_or(message, |(_, m)| m);
    RunFailure::new("E0535", t, format!("assertion failed: {own}"))
}

fn error_time(error: &SolveError) -> f64 {
    match error {
        SolveError::NonFinite { t, .. }
        | SolveError::StepFailed { t, .. }
        | SolveError::TooManySteps { t, .. }
        | SolveError::Chattering { t, .. }
        | SolveError::Output { t, .. }
        | SolveError::EventFailed { t }
        | SolveError::SolverPanicked { t, .. }
        | SolveError::Timeout { t }
        | SolveError::Interrupted { t } => *t,
        SolveError::InvalidOptions { .. } | SolveError::InvalidModel { .. } => f64::NAN,
    }
}

/// A block that Newton's method could not solve.
fn evaluation(t: f64, failure: &EvalFailure, cx: &Context) -> RunFailure {
    match failure {
        EvalFailure::Newton {
            equations,
            residual,
            ..
        } if !equations.is_empty() => {
            let list: Vec<String> = equations.iter().map(|e| quoted_equation(*e, cx)).collect();
            let mut f = RunFailure::new(
                "E0533",
                t,
                format!(
                    "Newton's method did not converge (residual {residual:e}) on {}",
                    list.join(", ")
                ),
            );
            f.at = equation_span(equations[0], cx).map(|s| (s, "in this equation".into()));
            let roots = residuals(equations, cx);
            f.notes.push(format!(
                "at the last iterate it reads {}",
                inputs(&roots, cx)
            ));
            add_domain_notes(&mut f, &roots, Some(equations[0]), t, cx);
            f
        }
        EvalFailure::Newton { residual, .. } => RunFailure::new(
            "E0533",
            t,
            format!("the initialization did not converge (residual {residual:e})"),
        ),
        EvalFailure::RelationsCycle { equations, .. } => relations_cycle(t, equations, cx),
        EvalFailure::Internal(m) => RunFailure::new("E0520", t, format!("internal error: {m}")),
    }
}

/// An event whose iteration never settled: the variables that kept changing.
fn event_failure(t: f64, failure: &EventFailure, cx: &Context) -> RunFailure {
    let EventFailure::NotSettled {
        iterations,
        changing,
        reinit,
    } = failure;
    let sys = cx.model.sys.borrow();
    let n = sys.n();
    let mut names: Vec<String> = changing
        .iter()
        .map(|&v| {
            let v = v as usize;
            let (now, pre) = (sys.values[v], sys.values[2 * n + v]);
            format!("`{}` ({pre} -> {now})", cx.flat.variables[v].name)
        })
        .collect();
    if *reinit {
        names.push("a state set by `reinit`".into());
    }
    let mut f = RunFailure::new(
        "E0538",
        t,
        format!(
            "the event iteration did not settle after {iterations} passes: {} kept changing",
            names.join(", ")
        ),
    );
    f.notes.push(
        "when-clauses whose assignments make their own or each other's conditions become true again (two branches that undo each other) loop; make the conditions exclusive or give the switch hysteresis".into(),
    );
    f
}

/// A loop whose relations flip back and forth between the solutions they lead to.
fn relations_cycle(t: f64, equations: &[usize], cx: &Context) -> RunFailure {
    let list: Vec<String> = equations.iter().map(|e| quoted_equation(*e, cx)).collect();
    let mut f = RunFailure::new(
        "E0540",
        t,
        format!(
            "the relations inside the algebraic loop {} do not settle: solved with one set of their values, the solution gives them other values, and back",
            list.join(", ")
        ),
    );
    if let Some(e) = equations.first() {
        f.at = equation_span(*e, cx).map(|s| (s, "in this loop".into()));
    }
    f.notes.push(format!(
        "at the last pass it reads {}",
        inputs(&residuals(equations, cx), cx)
    ));
    f.notes.push(
        "a switching element whose own flow decides its state (a check valve in series with an orifice) needs a law that is continuous at the switching point, hysteresis, or a small volume between the elements".into(),
    );
    f
}

/// A panic inside the numeric library, caught by the driver.
fn solver_panic(t: f64, message: &str, cx: &Context) -> RunFailure {
    let mut f = RunFailure::new(
        "E0539",
        t,
        format!("the integrator failed internally (a panic in the solver library): {message}"),
    );
    let method = cx
        .method
        .map_or("this method".to_string(), |m| format!("`--method {m}`"));
    f.notes.push(format!(
        "this is a defect of hydrosim or its solver, not of the model: please report it; meanwhile try another method than {method} (e.g. `--method bdf`) or a tighter `--tolerance`"
    ));
    f
}

fn chattering(t: f64, events: usize, window: f64, roots: &[usize], cx: &Context) -> RunFailure {
    let relations: Vec<String> = roots
        .iter()
        .filter_map(|r| cx.model.relation_of_root(*r))
        .map(|e| format!("`{}`", expr_text(&cx.analysis.dae, cx.flat, e)))
        .collect();
    let mut f = RunFailure::new(
        "E0534",
        t,
        format!(
            "chattering, {events} events within {window:e} s, switching {}",
            relations.join(", ")
        ),
    );
    f.notes
        .push("add hysteresis or dynamics to the component that switches".into());
    f
}

/// NaN or infinity in the derivatives (or, after an event, in the state).
fn non_finite(t: f64, index: usize, x: &[f64], in_rhs: bool, cx: &Context) -> RunFailure {
    let state = state_name(index, cx);
    if !in_rhs {
        return RunFailure::new(
            "E0531",
            t,
            format!("the state `{state}` is not finite (NaN or infinite) after an event"),
        );
    }
    let site = cx.model.sys.borrow_mut().locate_non_finite(t, x);
    let Some(site) = site else {
        return RunFailure::new(
            "E0531",
            t,
            format!("the derivative of `{state}` is not finite (NaN or infinite)"),
        );
    };
    non_finite_at(t, &site, cx)
}

fn non_finite_at(t: f64, site: &NonFiniteSite, cx: &Context) -> RunFailure {
    let (roots, what) = match site.assignment {
        Some((slot, expr)) => {
            let value = cx.model.sys.borrow().values[slot as usize];
            (vec![expr], format!("`{}` = {value}", slot_name(slot, cx)))
        }
        None => (residuals(&site.equations, cx), "a block's unknowns".into()),
    };
    let list: Vec<String> = site
        .equations
        .iter()
        .map(|e| quoted_equation(*e, cx))
        .collect();
    let mut f = RunFailure::new(
        "E0531",
        t,
        format!("{what} is not finite, computed from {}", list.join(", ")),
    );
    if let Some(e) = site.equations.first() {
        f.at = equation_span(*e, cx).map(|s| (s, "this equation gives NaN or infinity".into()));
    }
    f.notes.push(format!("it reads {}", inputs(&roots, cx)));
    add_domain_notes(&mut f, &roots, site.equations.first().copied(), t, cx);
    f
}

/// `sqrt` of a negative argument and the like: the code becomes E0532, the message names
/// the call, the argument's value and the component of `equation`; further calls out of
/// their domain become notes.
fn add_domain_notes(
    f: &mut RunFailure,
    roots: &[ExprId],
    equation: Option<usize>,
    t: f64,
    cx: &Context,
) {
    let graph = &cx.analysis.dae.graph;
    let found = cx.model.sys.borrow().domain_violations(graph, roots, t);
    let Some(first) = found.first() else {
        return;
    };
    let component = equation
        .and_then(|e| cx.analysis.dae.equations.get(e))
        .filter(|e| !e.origin.component.is_empty())
        .map(|e| format!(" (in component `{}`)", e.origin.component))
        .unwrap_or_default();
    let describe = |v: &DomainViolation| {
        let argument = expr_text(&cx.analysis.dae, cx.flat, v.argument);
        format!(
            "`{}` called with `{argument}` = {:e}, outside its domain{component}",
            v.function, v.value
        )
    };
    let computed = std::mem::replace(&mut f.message, describe(first));
    f.code = "E0532";
    f.notes.insert(0, computed);
    f.notes.extend(found.iter().skip(1).take(2).map(describe));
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

fn residuals(equations: &[usize], cx: &Context) -> Vec<ExprId> {
    equations
        .iter()
        .filter_map(|e| cx.analysis.dae.equations.get(*e).map(|q| q.expr))
        .collect()
}

fn quoted_equation(e: usize, cx: &Context) -> String {
    let eq = &cx.analysis.dae.equations[e];
    let place = if eq.origin.component.is_empty() {
        String::new()
    } else {
        format!(" (in {})", eq.origin.component)
    };
    format!(
        "`{}`{place}",
        equation_text(&cx.analysis.dae, cx.flat, eq.expr)
    )
}

fn equation_span(e: usize, cx: &Context) -> Option<Span> {
    let span = cx.analysis.dae.equations.get(e)?.origin.span;
    (span.range().end > 0).then_some(span)
}

/// The variables `roots` read and their values now, e.g. `p1 = 1e5, p2 = 2e5`.
fn inputs(roots: &[ExprId], cx: &Context) -> String {
    let sys = cx.model.sys.borrow();
    let graph = &cx.analysis.dae.graph;
    let mut read: Vec<String> = reachable(graph, roots)
        .into_iter()
        .filter_map(|id| match graph.node(id) {
            Node::Var(v) => Some(*v),
            _ => None,
        })
        .map(|v| {
            let name = &cx.flat.variables[v.0 as usize].name;
            format!("{name} = {}", sys.values[v.0 as usize])
        })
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

fn state_name(index: usize, cx: &Context) -> String {
    let sys = cx.model.sys.borrow();
    sys.model
        .states
        .get(index)
        .map(|v| cx.flat.variables[*v as usize].name.clone())
        .unwrap_or_default()
}

/// The name of a value slot (`v`) or derivative slot (`der(v)`).
fn slot_name(slot: u32, cx: &Context) -> String {
    let n = cx.flat.variables.len();
    let slot = slot as usize;
    match slot.checked_sub(n) {
        Some(v) if v < n => format!("der({})", cx.flat.variables[v].name),
        _ => cx.flat.variables[slot % n.max(1)].name.clone(),
    }
}
