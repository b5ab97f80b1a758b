//! What can go wrong while evaluating: plain data, put into words by
//! `diagnostics::eval_diagnostic`.
//!
//! Reads nothing; produced by the evaluator (and by an [`Env`](super::Env), which may report
//! a non-constant variable or a cycle). Every error carries the span of the expression or
//! statement at fault and, when it arose inside called functions, the calls that led there.

use crate::syntax::ast::Span;

/// One evaluation error.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalError {
    pub kind: EvalErrorKind,
    pub span: Span,
    /// The function calls the error happened in, innermost first. Deep recursion keeps the
    /// innermost few and the outermost call.
    pub calls: Vec<CallFrame>,
}

/// A call of a function, as written at the call site.
#[derive(Clone, Debug, PartialEq)]
pub struct CallFrame {
    pub function: String,
    pub span: Span,
}

/// Why an assignment target cannot be assigned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NotAssignableReason {
    /// An input of the function being executed.
    Input,
    /// The variable of a `for` loop or iterator.
    Iterator,
    /// Not a variable of the function (a parameter or constant outside it).
    NotLocal,
}

/// The kinds of evaluation errors. Codes (`E0301`...) follow the order here and never
/// change; new kinds are added at the end.
#[derive(Clone, Debug, PartialEq)]
pub enum EvalErrorKind {
    /// A name that is neither a local variable nor known to the environment.
    UnknownName { name: String },
    /// A called name that is neither a built-in nor a function the environment knows.
    UnknownFunction { name: String },
    /// Something that has no value at compile time: `der`, `pre`, `time`, a state... `what`
    /// is the operator or variable as written (`der`, `x`); an environment may instead give
    /// a whole sentence (containing a space), which is then the message.
    NotConstant { what: String },
    /// A binary operator applied to operands of types it does not take.
    BinaryTypes {
        op: String,
        lhs: String,
        rhs: String,
    },
    /// A unary operator applied to an operand of a type it does not take.
    UnaryType { op: String, operand: String },
    /// A value of the wrong type where one type is required.
    WrongType {
        what: String,
        expected: String,
        found: String,
    },
    /// Array elements (or concatenated arrays) of incompatible types.
    MixedTypes { first: String, other: String },
    /// An array operation on operands of sizes that do not fit together.
    ShapeMismatch {
        op: String,
        lhs: Vec<usize>,
        rhs: Vec<usize>,
    },
    /// A subscript outside `1..=size`; `dim` counts from 1.
    IndexOutOfRange { index: i64, size: usize, dim: usize },
    /// More subscripts than the value has dimensions.
    TooManySubscripts { given: usize, ndims: usize },
    /// `end` outside the subscripts of an array.
    EndOutsideSubscript,
    /// Division (or `div`, `mod`, `rem`) by zero; `operation` is written out with values.
    DivisionByZero { operation: String },
    /// A function applied outside its domain, e.g. `sqrt(-1)`.
    Domain { function: String, argument: String },
    /// An Integer result outside the 64-bit range.
    IntegerOverflow { operation: String },
    /// A Real result that is not finite.
    RealOverflow { operation: String },
    /// A literal that does not fit its type (an Integer above 2^63 - 1, a Real above 1.8e308).
    BadLiteral { text: String },
    /// A range `a:0:b`.
    ZeroStep,
    /// A wrong number of arguments; `expected` is written out ("2", "1 or 2", "at least 1").
    ArgumentCount {
        function: String,
        given: usize,
        expected: String,
    },
    /// A named argument that is not an input of the function.
    UnknownArgument { function: String, name: String },
    /// An input given twice (by position and by name, or by name twice).
    DuplicateArgument { function: String, name: String },
    /// An input with no argument and no default.
    MissingArgument { function: String, name: String },
    /// A size argument (of `fill`, `zeros`, ...) that is negative.
    BadSize { function: String, value: i64 },
    /// `size(A, k)` or `cat(k, ...)` with a `k` that is not a dimension of `A`.
    BadDimension {
        function: String,
        dim: i64,
        ndims: usize,
    },
    /// An array with more elements than hydrosim evaluates.
    /// `size` saturates at `u64::MAX`.
    ArrayTooLarge { size: u64, limit: usize },
    /// A string longer than hydrosim builds.
    StringTooLong { limit: usize },
    /// A loop (or reduction) with more iterations than hydrosim runs; `function` is the
    /// function the loop is in.
    LoopLimit {
        function: Option<String>,
        limit: usize,
    },
    /// Function calls nested deeper than the limit.
    RecursionTooDeep { function: String, depth: usize },
    /// A function with an `external` clause.
    ExternalFunction { name: String },
    /// A table function of the MSL (`ModelicaStandardTables_...`, run natively) failed: a
    /// bad table, an index out of range, an abscissa outside a table without extrapolation.
    Table { function: String, message: String },
    /// A C function of `ModelicaStrings`/`ModelicaInternal` run natively failed (a file that
    /// cannot be read or written, an argument of the wrong type).
    ExternalCall { function: String, message: String },
    /// A table to be read from a file (or a `usertab` function): not supported.
    TableFile {
        function: String,
        file: String,
        table: String,
    },
    /// A called class that is not a function or record.
    NotAFunction { name: String, kind: String },
    /// A function without outputs used in an expression.
    NoOutput { function: String },
    /// `(a, b, c) := f(x)` with more targets than `f` has outputs.
    OutputCount {
        function: String,
        targets: usize,
        outputs: usize,
    },
    /// A failed `assert`, or `terminate`.
    AssertionFailed { message: String },
    /// A variable read before it was given a value.
    Unassigned { name: String },
    /// A function finished without assigning one of its outputs.
    OutputNotAssigned { function: String, name: String },
    /// An assignment to something that cannot be assigned.
    NotAssignable {
        name: String,
        reason: NotAssignableReason,
    },
    /// A value whose size differs from its declaration; `None` in `declared` is `:`.
    DeclaredSize {
        name: String,
        declared: Vec<Option<usize>>,
        found: Vec<usize>,
    },
    /// `r.x` where the record `r` has no field `x`, or `v.x` where `v` is not a record.
    NoSuchField { record: String, field: String },
    /// `min`/`max` of no elements.
    EmptyReduction { function: String },
    /// The environment found that a value depends on itself.
    Cycle { name: String },
    /// A construct the evaluator does not handle yet.
    Unsupported { what: String },
}

impl EvalError {
    pub fn new(kind: EvalErrorKind, span: Span) -> EvalError {
        EvalError {
            kind,
            span,
            calls: Vec::new(),
        }
    }

    /// The stable code, `E0301`...
    pub fn code(&self) -> &'static str {
        self.kind.code()
    }

    /// Puts `span` in place when the error has none yet (an [`Env`](super::Env) may report
    /// errors with `Span::default()`).
    pub(crate) fn located(mut self, span: Span) -> EvalError {
        if self.span.start == 0 && self.span.end == 0 {
            self.span = span;
        }
        self
    }

    /// Records that the error happened inside a call of `function` written at `span`. A call
    /// at the place already shown last (the error's own place, or the same recursive call
    /// again) adds nothing.
    pub(crate) fn called_from(mut self, function: &str, span: Span) -> EvalError {
        const KEEP: usize = 4;
        let repeated = match self.calls.last() {
            Some(last) => last.span.same_location(&span),
            None => self.span.same_location(&span),
        };
        if repeated {
            return self;
        }
        let frame = CallFrame {
            function: function.to_string(),
            span,
        };
        if self.calls.len() < KEEP {
            self.calls.push(frame);
        } else if let Some(last) = self.calls.last_mut() {
            *last = frame;
        }
        self
    }
}

impl EvalErrorKind {
    /// The stable code of this kind.
    pub fn code(&self) -> &'static str {
        use EvalErrorKind::*;
        match self {
            UnknownName { .. } => "E0301",
            UnknownFunction { .. } => "E0302",
            NotConstant { .. } => "E0303",
            BinaryTypes { .. } => "E0304",
            UnaryType { .. } => "E0305",
            WrongType { .. } => "E0306",
            MixedTypes { .. } => "E0307",
            ShapeMismatch { .. } => "E0308",
            IndexOutOfRange { .. } => "E0309",
            TooManySubscripts { .. } => "E0310",
            EndOutsideSubscript => "E0311",
            DivisionByZero { .. } => "E0312",
            Domain { .. } => "E0313",
            IntegerOverflow { .. } => "E0314",
            RealOverflow { .. } => "E0315",
            BadLiteral { .. } => "E0316",
            ZeroStep => "E0317",
            ArgumentCount { .. } => "E0318",
            UnknownArgument { .. } => "E0319",
            DuplicateArgument { .. } => "E0320",
            MissingArgument { .. } => "E0321",
            BadSize { .. } => "E0322",
            BadDimension { .. } => "E0323",
            ArrayTooLarge { .. } => "E0324",
            StringTooLong { .. } => "E0325",
            LoopLimit { .. } => "E0326",
            RecursionTooDeep { .. } => "E0327",
            ExternalFunction { .. } => "E0328",
            NotAFunction { .. } => "E0329",
            NoOutput { .. } => "E0330",
            OutputCount { .. } => "E0331",
            AssertionFailed { .. } => "E0332",
            Unassigned { .. } => "E0333",
            OutputNotAssigned { .. } => "E0334",
            NotAssignable { .. } => "E0335",
            DeclaredSize { .. } => "E0336",
            NoSuchField { .. } => "E0337",
            EmptyReduction { .. } => "E0338",
            Cycle { .. } => "E0339",
            Unsupported { .. } => "E0340",
            ExternalCall { .. } => "E0341",
            Table { .. } => "E0480",
            TableFile { .. } => "E0481",
        }
    }
}

/// Errors without a place yet: the evaluator's helpers return these and the caller adds the
/// span of the expression at fault.
pub(crate) type KindResult<T> = Result<T, EvalErrorKind>;

/// Shorthand for [`EvalErrorKind::WrongType`].
pub(crate) fn wrong_type(what: impl Into<String>, expected: &str, found: String) -> EvalErrorKind {
    EvalErrorKind::WrongType {
        what: what.into(),
        expected: expected.to_string(),
        found,
    }
}

/// Shorthand for [`EvalErrorKind::Unsupported`].
pub(crate) fn unsupported(what: impl Into<String>) -> EvalErrorKind {
    EvalErrorKind::Unsupported { what: what.into() }
}
