//! Why a run stopped early, as plain data: reads the integrator's error, the model's
//! remembered evaluation failure and the analysis, and gathers a [`RunFailure`] — the time,
//! the kind of failure, the equations at fault as model text, the variables they read with
//! their values, the calls out of their domain. `diagnostics::run` words it. For a value that
//! is not finite it re-evaluates the system at the failing state to find the equation that
//! produced it; nothing else is changed.

use crate::flat::{CallFailure, FlatModel};
use crate::runtime::{DomainViolation, EvalFailure, EventFailure, NonFiniteSite, SimModel};
use crate::solve::SolveError;
use crate::structure::{Analysis, equation_text, expr_text};
use crate::symbolic::{ExprId, Node, reachable};
use crate::syntax::ast::Span;

/// A run that stopped before its stop time. The results up to `t` were written.
#[derive(Clone, Debug)]
pub struct RunFailure {
    pub t: f64,
    pub kind: RunFailureKind,
    /// The first failed call of a user function (whose NaN is often the cause).
    pub failed_call: Option<CallFailure>,
}

/// An equation named in a failure: its text and the component it belongs to (or "").
#[derive(Clone, Debug, PartialEq)]
pub struct EquationRef {
    pub text: String,
    pub component: String,
}

/// The equations at fault, the source span of the first (when it has one) and the
/// variables their residuals read, with their values at the failure.
#[derive(Clone, Debug, PartialEq)]
pub struct Culprits {
    pub equations: Vec<EquationRef>,
    pub at: Option<Span>,
    pub reads: Vec<(String, f64)>,
}

/// An elementary function called outside its domain: its argument as model text.
#[derive(Clone, Debug, PartialEq)]
pub struct DomainCall {
    pub function: &'static str,
    pub argument: String,
    pub value: f64,
}

/// The domain violations behind a failure and the component of the equation at fault
/// (or ""); empty `calls` when there are none.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Domain {
    pub calls: Vec<DomainCall>,
    pub component: String,
}

/// A discrete variable that kept changing in an event iteration.
#[derive(Clone, Debug, PartialEq)]
pub struct Changed {
    pub name: String,
    pub pre: f64,
    pub now: f64,
}

/// What stopped the run.
#[derive(Clone, Debug)]
pub enum RunFailureKind {
    /// A user function's call failed (E0537).
    CallFailed(CallFailure),
    /// A failed `assert` (or `terminate` with an error), with the model's message (E0535).
    Assertion {
        message: String,
    },
    /// `--timeout` reached (E0536).
    Timeout,
    /// Ctrl-C (E0536).
    Interrupted,
    /// Writing results failed; the operating system's text (E0522).
    Output {
        error: String,
    },
    /// The integrator could not take a step of size `h`; the solver's text (E0530).
    StepFailed {
        h: f64,
        message: String,
    },
    /// The maximum number of steps was reached (E0530).
    TooManySteps {
        steps: usize,
    },
    /// An event could not be completed (E0530).
    EventFailed,
    /// The solver rejected the options or the model (E0530); the solver's text.
    InvalidOptions {
        message: String,
    },
    InvalidModel {
        message: String,
    },
    /// Newton's method did not converge on a block (E0533, E0532 with domain violations).
    Newton {
        residual: f64,
        culprits: Culprits,
        domain: Domain,
    },
    /// The initialization did not converge (E0533).
    InitNewton {
        residual: f64,
    },
    /// Extra initial equations that contradict what the others determine (E0552): each
    /// with its residual at their solution, and the span of the first.
    InconsistentInit {
        equations: Vec<(EquationRef, f64)>,
        at: Option<Span>,
    },
    /// A compiler bug reported by the runtime (E0520).
    Internal {
        message: String,
    },
    /// An event iteration that did not settle (E0538).
    NotSettled {
        iterations: usize,
        changing: Vec<Changed>,
        reinit: bool,
    },
    /// The relations of an algebraic loop flip back and forth (E0540).
    RelationsCycle {
        culprits: Culprits,
    },
    /// A result left its variable's `min`/`max` range (E0541): the variable, its value, the
    /// range, and the span of its declaration when it has one.
    OutOfRange {
        name: String,
        value: f64,
        min: f64,
        max: f64,
        declared: Option<Span>,
    },
    /// A panic inside the solver library; the method the run used (E0539).
    SolverPanic {
        message: String,
        method: Option<&'static str>,
    },
    /// Too many events in a short window, switching these relations (model text) (E0534).
    Chattering {
        events: usize,
        window: f64,
        relations: Vec<String>,
    },
    /// A state not finite after an event (E0531).
    StateNotFinite {
        state: String,
    },
    /// A result not finite, the equation not found (E0531).
    OutputNotFinite {
        name: String,
    },
    /// A derivative not finite, the equation not found (E0531).
    DerivativeNotFinite {
        state: String,
    },
    /// A value not finite, found at its equation: the assigned variable and its value, or
    /// `None` for a block's unknowns (E0531, E0532 with domain violations).
    NonFinite {
        value: Option<(String, f64)>,
        culprits: Culprits,
        domain: Domain,
    },
}

impl RunFailure {
    fn new(t: f64, kind: RunFailureKind) -> RunFailure {
        RunFailure {
            t,
            kind,
            failed_call: None,
        }
    }

    /// The error code of the failure.
    pub fn code(&self) -> &'static str {
        use RunFailureKind as K;
        let domain = |d: &Domain, otherwise| {
            if d.calls.is_empty() {
                otherwise
            } else {
                "E0532"
            }
        };
        match &self.kind {
            K::CallFailed(_) => "E0537",
            K::Assertion { .. } => "E0535",
            K::Timeout | K::Interrupted => "E0536",
            K::Output { .. } => "E0522",
            K::StepFailed { .. }
            | K::TooManySteps { .. }
            | K::EventFailed
            | K::InvalidOptions { .. }
            | K::InvalidModel { .. } => "E0530",
            K::Newton { domain: d, .. } => domain(d, "E0533"),
            K::InitNewton { .. } => "E0533",
            K::InconsistentInit { .. } => "E0552",
            K::Internal { .. } => "E0520",
            K::NotSettled { .. } => "E0538",
            K::RelationsCycle { .. } => "E0540",
            K::SolverPanic { .. } => "E0539",
            K::OutOfRange { .. } => "E0541",
            K::Chattering { .. } => "E0534",
            K::StateNotFinite { .. }
            | K::DerivativeNotFinite { .. }
            | K::OutputNotFinite { .. } => "E0531",
            K::NonFinite { domain: d, .. } => domain(d, "E0531"),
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

/// The integrator's `error` in the model's terms, with the first failed call of a user
/// function (whose NaN is often the cause) attached.
pub(super) fn describe(error: &SolveError, cx: &Context) -> RunFailure {
    if let Some((t, call)) = &cx.model.call_failure {
        return RunFailure::new(*t, RunFailureKind::CallFailed(call.clone()));
    }
    let mut f = describe_error(error, cx);
    if !matches!(f.kind, RunFailureKind::CallFailed(_)) {
        f.failed_call = cx.model.sys.borrow().model.functions.failure();
    }
    f
}

fn describe_error(error: &SolveError, cx: &Context) -> RunFailure {
    use RunFailureKind as K;
    if let (true, Some(message)) = (cx.model.assert_failed, cx.model.pending_stop.as_ref()) {
        return assertion(error_time(error), message);
    }
    if let Some((t, failure)) = cx.model.failure.borrow().as_ref() {
        return RunFailure::new(*t, evaluation(*t, failure, cx));
    }
    if let Some((t, failure)) = &cx.model.event_failure {
        return RunFailure::new(*t, event_failure(failure, cx));
    }
    let t = error_time(error);
    let kind = match error {
        SolveError::SolverPanicked { message, .. } => K::SolverPanic {
            message: message.clone(),
            method: cx.method,
        },
        SolveError::Chattering {
            events,
            window,
            roots,
            ..
        } => chattering(*events, *window, roots, cx),
        SolveError::NonFinite {
            x, index, in_rhs, ..
        } => {
            return non_finite(t, *index, x, *in_rhs, cx);
        }
        SolveError::OutputNotFinite { column, x, .. } => {
            let failure = output_not_finite(t, *column, x, cx);
            // A user function that failed computing it is the cause, as at a step (E0537).
            let call = cx.model.sys.borrow().model.functions.failure();
            return match call {
                Some(call) => RunFailure::new(t, K::CallFailed(call)),
                None => failure,
            };
        }
        SolveError::OutOfRange {
            column,
            value,
            min,
            max,
            ..
        } => out_of_range(*column, *value, (*min, *max), cx),
        SolveError::Timeout { .. } => K::Timeout,
        SolveError::Interrupted { .. } => K::Interrupted,
        SolveError::Output { error, .. } => K::Output {
            error: error.to_string(),
        },
        SolveError::StepFailed { h, message, .. } => K::StepFailed {
            h: *h,
            message: message.clone(),
        },
        SolveError::TooManySteps { steps, .. } => K::TooManySteps { steps: *steps },
        SolveError::EventFailed { .. } => K::EventFailed,
        SolveError::InvalidOptions { message } => K::InvalidOptions {
            message: message.clone(),
        },
        SolveError::InvalidModel { message } => K::InvalidModel {
            message: message.clone(),
        },
    };
    RunFailure::new(t, kind)
}

/// The result column that left its range, by the name of its variable and its declaration.
fn out_of_range(column: usize, value: f64, range: (f64, f64), cx: &Context) -> RunFailureKind {
    let name = cx.model.sys.borrow().model.names.get(column).cloned();
    let name = name.unwrap_or_default();
    let declared = cx.flat.variables.iter().find(|v| v.name == name);
    let declared = declared
        .map(|v| v.origin.span)
        .filter(|s| s.range().end > 0);
    RunFailureKind::OutOfRange {
        name,
        value,
        min: range.0,
        max: range.1,
        declared,
    }
}

/// A failed `assert` (or `terminate` with an error) that stopped the run.
pub(super) fn assertion(t: f64, message: &str) -> RunFailure {
    // The runtime's text says "assertion failed at t = ...: the model's message".
    let own = message
        .strip_prefix("assertion failed at t = ")
        .and_then(|rest| rest.split_once(": "))
        .map_or(message, |(_, m)| m);
    RunFailure::new(
        t,
        RunFailureKind::Assertion {
            message: own.to_string(),
        },
    )
}

fn error_time(error: &SolveError) -> f64 {
    match error {
        SolveError::NonFinite { t, .. }
        | SolveError::OutputNotFinite { t, .. }
        | SolveError::StepFailed { t, .. }
        | SolveError::TooManySteps { t, .. }
        | SolveError::Chattering { t, .. }
        | SolveError::Output { t, .. }
        | SolveError::OutOfRange { t, .. }
        | SolveError::EventFailed { t }
        | SolveError::SolverPanicked { t, .. }
        | SolveError::Timeout { t }
        | SolveError::Interrupted { t } => *t,
        SolveError::InvalidOptions { .. } | SolveError::InvalidModel { .. } => f64::NAN,
    }
}

/// A block that Newton's method could not solve, or a loop whose relations cycle.
fn evaluation(t: f64, failure: &EvalFailure, cx: &Context) -> RunFailureKind {
    match failure {
        EvalFailure::Newton {
            equations,
            residual,
            ..
        } if !equations.is_empty() => {
            let roots = residuals(equations, cx);
            RunFailureKind::Newton {
                residual: *residual,
                culprits: culprits(equations, &roots, cx),
                domain: domain(&roots, Some(equations[0]), t, cx),
            }
        }
        EvalFailure::Newton { residual, .. } => RunFailureKind::InitNewton {
            residual: *residual,
        },
        EvalFailure::RelationsCycle { equations, .. } => RunFailureKind::RelationsCycle {
            culprits: culprits(equations, &residuals(equations, cx), cx),
        },
        EvalFailure::InconsistentInit {
            equations,
            residuals,
        } => inconsistent_init(equations, residuals, cx),
        EvalFailure::Internal(m) => RunFailureKind::Internal { message: m.clone() },
    }
}

/// The extra initial equations (indices into the initialization's equations) that do not
/// hold, as model text with their residuals.
fn inconsistent_init(equations: &[usize], residuals: &[f64], cx: &Context) -> RunFailureKind {
    let init = &cx.analysis.init.equations;
    let named = (equations.iter().zip(residuals))
        .filter_map(|(e, r)| init.get(*e).map(|eq| (eq, *r)))
        .map(|(eq, r)| {
            let text = equation_text(&cx.analysis.dae, cx.flat, eq.expr);
            let component = eq.origin.component.clone();
            (EquationRef { text, component }, r)
        })
        .collect();
    let at = (equations.first())
        .and_then(|e| init.get(*e))
        .map(|eq| eq.origin.span)
        .filter(|s| s.range().end > 0);
    RunFailureKind::InconsistentInit {
        equations: named,
        at,
    }
}

/// An event whose iteration never settled: the variables that kept changing.
fn event_failure(failure: &EventFailure, cx: &Context) -> RunFailureKind {
    let EventFailure::NotSettled {
        iterations,
        changing,
        reinit,
    } = failure;
    let sys = cx.model.sys.borrow();
    let n = sys.n();
    let changing = changing
        .iter()
        .map(|&v| Changed {
            name: cx.flat.variables[v as usize].name.clone(),
            pre: sys.values[2 * n + v as usize],
            now: sys.values[v as usize],
        })
        .collect();
    RunFailureKind::NotSettled {
        iterations: *iterations,
        changing,
        reinit: *reinit,
    }
}

fn chattering(events: usize, window: f64, roots: &[usize], cx: &Context) -> RunFailureKind {
    let relations = roots
        .iter()
        .filter_map(|r| cx.model.relation_of_root(*r))
        .map(|e| expr_text(&cx.analysis.dae, cx.flat, e))
        .collect();
    RunFailureKind::Chattering {
        events,
        window,
        relations,
    }
}

/// NaN or infinity in the derivatives (or, after an event, in the state).
fn non_finite(t: f64, index: usize, x: &[f64], in_rhs: bool, cx: &Context) -> RunFailure {
    let state = state_name(index, cx);
    if !in_rhs {
        return RunFailure::new(t, RunFailureKind::StateNotFinite { state });
    }
    let site = cx.model.sys.borrow_mut().locate_non_finite(t, x);
    let kind = match site {
        Some(site) => non_finite_at(t, &site, cx),
        None => RunFailureKind::DerivativeNotFinite { state },
    };
    RunFailure::new(t, kind)
}

/// A result that is NaN or infinite: the equation that first computed a value that is not
/// finite at that state, else the result by name.
fn output_not_finite(t: f64, column: usize, x: &[f64], cx: &Context) -> RunFailure {
    let site = cx.model.sys.borrow_mut().locate_non_finite(t, x);
    let kind = match site {
        Some(site) => non_finite_at(t, &site, cx),
        None => RunFailureKind::OutputNotFinite {
            name: cx
                .model
                .sys
                .borrow()
                .model
                .names
                .get(column)
                .cloned()
                .unwrap_or_default(),
        },
    };
    RunFailure::new(t, kind)
}

fn non_finite_at(t: f64, site: &NonFiniteSite, cx: &Context) -> RunFailureKind {
    let (roots, value) = match site.assignment {
        Some((slot, expr)) => {
            let value = cx.model.sys.borrow().values[slot as usize];
            (vec![expr], Some((slot_name(slot, cx), value)))
        }
        None => (residuals(&site.equations, cx), None),
    };
    RunFailureKind::NonFinite {
        value,
        culprits: culprits(&site.equations, &roots, cx),
        domain: domain(&roots, site.equations.first().copied(), t, cx),
    }
}

/// The equations, the span of the first, and what `roots` read.
fn culprits(equations: &[usize], roots: &[ExprId], cx: &Context) -> Culprits {
    Culprits {
        equations: equations.iter().map(|e| equation_ref(*e, cx)).collect(),
        at: equations.first().and_then(|e| equation_span(*e, cx)),
        reads: inputs(roots, cx),
    }
}

/// `sqrt` of a negative argument and the like, read from `roots` at `t`, with the
/// component of `equation`.
fn domain(roots: &[ExprId], equation: Option<usize>, t: f64, cx: &Context) -> Domain {
    let graph = &cx.analysis.dae.graph;
    let found = cx.model.sys.borrow().domain_violations(graph, roots, t);
    if found.is_empty() {
        return Domain::default();
    }
    let component = equation
        .and_then(|e| cx.analysis.dae.equations.get(e))
        .map(|e| e.origin.component.clone())
        .unwrap_or_default();
    let call = |v: &DomainViolation| DomainCall {
        function: v.function,
        argument: expr_text(&cx.analysis.dae, cx.flat, v.argument),
        value: v.value,
    };
    Domain {
        calls: found.iter().map(call).collect(),
        component,
    }
}

fn residuals(equations: &[usize], cx: &Context) -> Vec<ExprId> {
    equations
        .iter()
        .filter_map(|e| cx.analysis.dae.equations.get(*e).map(|q| q.expr))
        .collect()
}

fn equation_ref(e: usize, cx: &Context) -> EquationRef {
    let eq = &cx.analysis.dae.equations[e];
    EquationRef {
        text: equation_text(&cx.analysis.dae, cx.flat, eq.expr),
        component: eq.origin.component.clone(),
    }
}

fn equation_span(e: usize, cx: &Context) -> Option<Span> {
    let span = cx.analysis.dae.equations.get(e)?.origin.span;
    (span.range().end > 0).then_some(span)
}

/// The variables `roots` read and their values now.
fn inputs(roots: &[ExprId], cx: &Context) -> Vec<(String, f64)> {
    let sys = cx.model.sys.borrow();
    let graph = &cx.analysis.dae.graph;
    reachable(graph, roots)
        .into_iter()
        .filter_map(|id| match graph.node(id) {
            Node::Var(v) => Some(*v),
            _ => None,
        })
        .map(|v| {
            let name = cx.flat.variables[v.0 as usize].name.clone();
            (name, sys.values[v.0 as usize])
        })
        .collect()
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
