//! Words for evaluation errors.
//!
//! Reads an [`EvalError`] (plain data from `eval`); produces a codespan diagnostic located
//! at the expression or statement at fault, with a secondary label for each function call
//! the error happened in, and a note on what to do where there is one.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use crate::eval::{EvalError, EvalErrorKind, NotAssignableReason, dims_text};
use crate::syntax::ast::FileId;

pub fn eval_diagnostic(e: &EvalError) -> Diagnostic<FileId> {
    let words = words(&e.kind);
    let primary = Label::primary(e.span.file, e.span.range()).with_message(words.label);
    let mut labels = vec![primary];
    for call in &e.calls {
        labels.push(
            Label::secondary(call.span.file, call.span.range())
                .with_message(format!("in this call of `{}`", call.function)),
        );
    }
    Diagnostic::error()
        .with_code(e.code())
        .with_message(words.message)
        .with_labels(labels)
        .with_notes(words.notes)
}

/// The message, the label at the error's place, and notes.
struct Words {
    message: String,
    label: String,
    notes: Vec<String>,
}

fn say(message: String, label: &str) -> Words {
    Words {
        message,
        label: label.to_string(),
        notes: Vec::new(),
    }
}

impl Words {
    fn note(mut self, note: impl Into<String>) -> Words {
        self.notes.push(note.into());
        self
    }
}

fn words(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        UnknownName { .. }
        | UnknownFunction { .. }
        | NotConstant { .. }
        | Cycle { .. }
        | Unsupported { .. } => names(kind),
        BinaryTypes { .. } | UnaryType { .. } | WrongType { .. } | MixedTypes { .. } => types(kind),
        ShapeMismatch { op, lhs, rhs } => shape_mismatch(op, lhs, rhs),
        IndexOutOfRange { .. }
        | TooManySubscripts { .. }
        | EndOutsideSubscript
        | BadSize { .. }
        | BadDimension { .. }
        | NoSuchField { .. } => indexing(kind),
        Domain { function, argument } => domain(function, argument),
        DivisionByZero { .. }
        | IntegerOverflow { .. }
        | RealOverflow { .. }
        | BadLiteral { .. }
        | ZeroStep
        | EmptyReduction { .. } => arithmetic(kind),
        ArgumentCount { .. }
        | UnknownArgument { .. }
        | DuplicateArgument { .. }
        | MissingArgument { .. }
        | NotAFunction { .. }
        | NoOutput { .. }
        | OutputCount { .. }
        | ExternalFunction { .. }
        | ExternalCall { .. } => calls(kind),
        Table { .. } | TableFile { .. } => tables(kind),
        ArrayTooLarge { .. }
        | StringTooLong { .. }
        | LoopLimit { .. }
        | RecursionTooDeep { .. } => limits(kind),
        AssertionFailed { .. }
        | Unassigned { .. }
        | OutputNotAssigned { .. }
        | NotAssignable { .. }
        | DeclaredSize { .. } => algorithms(kind),
    }
}

/// Words for a kind the group functions below do not expect (none: `words` dispatches).
fn other(kind: &EvalErrorKind) -> Words {
    say(format!("evaluation failed: {kind:?}"), "here")
}

fn names(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        UnknownName { name } => say(format!("unknown name `{name}`"), "not found"),
        UnknownFunction { name } => say(
            format!("unknown function `{name}`"),
            "no built-in or function of this name",
        ),
        // An environment may explain in a whole sentence.
        NotConstant { what } if what.contains(' ') => say(what.clone(), "not a constant"),
        NotConstant { what } => say(
            format!("`{what}` has no value at compile time"),
            "not a constant",
        )
        .note("only literals, constants, parameters and functions of them can be evaluated here"),
        Cycle { name } => say(
            format!("the value of `{name}` depends on itself"),
            "cyclic definition",
        ),
        Unsupported { what } => say(
            format!("hydrosim does not evaluate {what} yet"),
            "not supported",
        ),
        _ => other(kind),
    }
}

fn types(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        BinaryTypes { op, lhs, rhs } => say(
            format!("`{op}` cannot be applied to {lhs} and {rhs}"),
            &format!("{lhs} {op} {rhs}"),
        ),
        UnaryType { op, operand } => say(
            format!("`{op}` cannot be applied to {operand}"),
            &format!("{op} {operand}"),
        ),
        WrongType {
            what,
            expected,
            found,
        } => say(
            format!("{what} must be {expected}, found {found}"),
            &format!("this is {found}"),
        ),
        MixedTypes { first, other } => say(
            format!("the elements of an array must have one type, found {first} and {other}"),
            "elements of different types",
        ),
        _ => other(kind),
    }
}

fn shape_text(dims: &[usize]) -> String {
    if dims.is_empty() {
        "a scalar".into()
    } else {
        format!("size {}", dims_text(dims))
    }
}

fn shape_mismatch(op: &str, lhs: &[usize], rhs: &[usize]) -> Words {
    let (l, r) = (shape_text(lhs), shape_text(rhs));
    let message = match op {
        ":=" => format!("cannot assign {r} to {l}"),
        "cat" | "{...}" | "{... for ...}" | "." => {
            format!("`{op}` needs parts of one size, found {l} and {r}")
        }
        _ if op.contains(' ') => format!("{op}: {l} and {r} do not fit together"),
        _ => format!("`{op}` cannot combine {l} and {r}"),
    };
    let scalar = lhs.is_empty() || rhs.is_empty();
    let note = match op {
        "+" | "-" if scalar => Some(format!("to apply `{op}` to every element, write `.{op}`")),
        "/" => Some("only division by a scalar is defined; divide element-wise with `./`".into()),
        "^" => Some(
            "`^` raises a scalar, or a square matrix to an Integer power >= 0; use `.^` \
             element-wise"
                .into(),
        ),
        "*" => Some(
            "`*` of arrays is the vector/matrix product; multiply element-wise with `.*`".into(),
        ),
        _ => None,
    };
    let words = say(message, "sizes do not fit");
    match note {
        Some(n) => words.note(n),
        None => words,
    }
}

fn indexing(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        IndexOutOfRange { index, size, dim } => say(
            format!("subscript {index} is out of range: dimension {dim} has size {size}"),
            &format!("valid subscripts are 1 to {size}"),
        ),
        TooManySubscripts { given, ndims } => say(
            format!("{given} subscripts for a value of {ndims} dimensions"),
            "too many subscripts",
        ),
        EndOutsideSubscript => say(
            "`end` outside array subscripts".into(),
            "`end` stands for a size only inside `[...]`",
        ),
        BadSize { function, value } => say(
            format!("`{function}` cannot make a size of {value}"),
            "sizes are 0 or more",
        ),
        BadDimension {
            function,
            dim,
            ndims,
        } => say(
            format!("`{function}` refers to dimension {dim} of a value with {ndims} dimensions"),
            "no such dimension",
        ),
        NoSuchField { record, field } => {
            say(format!("{record} has no field `{field}`"), "no such field")
        }
        _ => other(kind),
    }
}

fn domain(function: &str, argument: &str) -> Words {
    let requirement = match function {
        "sqrt" => Some("`sqrt` needs an argument >= 0"),
        "log" | "log10" => Some("the logarithm needs an argument > 0"),
        "asin" | "acos" => Some("the argument must lie in -1..1"),
        "^" => Some("a negative base needs an Integer exponent"),
        "linspace" => Some("`linspace` needs n >= 2"),
        _ => None,
    };
    let message = match function {
        "^" | "String" | "linspace" => format!("`{function}` is not defined for {argument}"),
        _ => format!("`{function}({argument})` is not defined"),
    };
    let words = say(message, "outside the domain");
    match requirement {
        Some(r) => words.note(r),
        None => words,
    }
}

fn arithmetic(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        DivisionByZero { operation } => say(
            format!("division by zero in `{operation}`"),
            "the divisor is zero",
        ),
        IntegerOverflow { operation } => say(
            format!("Integer overflow in `{operation}`"),
            "the result does not fit in 64 bits",
        )
        .note("write one operand as a Real (e.g. `2.0`) to compute in floating point"),
        RealOverflow { operation } => say(
            format!("`{operation}` is too large for a Real"),
            "the result is not finite",
        ),
        BadLiteral { text } => say(format!("the number `{text}` is too large"), "out of range")
            .note("Integers are 64-bit; Reals go up to about 1.8e308"),
        ZeroStep => say(
            "the step of a range is zero".into(),
            "a range needs a step other than 0",
        ),
        EmptyReduction { function } => say(
            format!("`{function}` of no elements has no value"),
            "nothing to reduce",
        ),
        _ => other(kind),
    }
}

fn calls(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        ArgumentCount {
            function,
            given,
            expected,
        } => say(
            format!("`{function}` takes {expected} arguments, {given} given"),
            "wrong number of arguments",
        ),
        UnknownArgument { function, name } => say(
            format!("`{function}` has no input `{name}`"),
            "unknown argument name",
        ),
        DuplicateArgument { function, name } => say(
            format!("the input `{name}` of `{function}` is given twice"),
            "given twice",
        ),
        MissingArgument { function, name } => say(
            format!("the call of `{function}` gives no value for the input `{name}`"),
            &format!("`{name}` is missing"),
        )
        .note(format!(
            "`{name}` has no default value, so the call must give one"
        )),
        NotAFunction { name, kind } => say(
            format!("`{name}` is a {kind}, not a function"),
            "called here",
        ),
        NoOutput { function } => say(
            format!("`{function}` has no output, so it has no value in an expression"),
            "called here",
        ),
        _ => calls_continued(kind),
    }
}

fn calls_continued(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        OutputCount {
            function,
            targets,
            outputs,
        } => say(
            format!("{targets} targets for `{function}`, which has {outputs} outputs"),
            "too many targets",
        ),
        ExternalFunction { name } => say(
            format!("`{name}` is an external function"),
            "hydrosim does not execute external code",
        )
        .note("its value cannot be computed at compile time; give the parameter a value instead"),
        ExternalCall { function, message } => say(
            format!("the C function `{function}` (run natively by hydrosim) failed: {message}"),
            "in this call",
        ),
        _ => other(kind),
    }
}

fn tables(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        Table { function, message } => say(
            format!("the table function `{function}` failed: {message}"),
            "in this call",
        ),
        TableFile {
            function,
            file,
            table,
        } => say(
            format!(
                "`{function}` would read table `{table}` from file `{file}`: tables on files are not supported yet"
            ),
            "in this call",
        )
        .note("give the table in the model (`table = [...]`, `tableOnFile = false`)"),
        _ => other(kind),
    }
}

fn limits(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        ArrayTooLarge { size, limit } => say(
            format!("an array of {size} elements is larger than the limit of {limit}"),
            "too large to evaluate",
        ),
        StringTooLong { limit } => say(format!("a string longer than {limit} bytes"), "too long"),
        // Only a loop in a function can run for ever; a reduction's range was too long.
        LoopLimit {
            function: Some(f),
            limit,
        } => say(
            format!("a loop in `{f}` runs more than {limit} times"),
            "stopped here",
        )
        .note("a `while` loop whose condition never becomes false runs for ever"),
        LoopLimit {
            function: None,
            limit,
        } => say(
            format!("a loop runs more than {limit} times"),
            "stopped here",
        )
        .note("the range of the reduction (or the exponent) is too large to evaluate"),
        RecursionTooDeep { function, depth } => say(
            format!("calls of `{function}` nest deeper than {depth}"),
            "recursion too deep",
        )
        .note("a recursive function needs a case that ends the recursion"),
        _ => other(kind),
    }
}

fn algorithms(kind: &EvalErrorKind) -> Words {
    use EvalErrorKind::*;
    match kind {
        AssertionFailed { message } => {
            say(format!("assertion failed: {message}"), "this assertion")
        }
        Unassigned { name } => say(
            format!("`{name}` is used before it has a value"),
            "no value yet",
        ),
        OutputNotAssigned { function, name } => say(
            format!("`{function}` returns without a value for its output `{name}`"),
            "never assigned",
        )
        .note(format!(
            "assign `{name}` in the algorithm, or give it a default in its declaration"
        )),
        NotAssignable { name, reason } => {
            let why = match reason {
                NotAssignableReason::Input => "an input of the function",
                NotAssignableReason::Iterator => "the variable of a `for` loop",
                NotAssignableReason::NotLocal => "not a variable of the function",
            };
            say(
                format!("cannot assign to `{name}`: it is {why}"),
                "not assignable",
            )
        }
        DeclaredSize {
            name,
            declared,
            found,
        } => declared_size(name, declared, found),
        _ => other(kind),
    }
}

fn declared_size(name: &str, declared: &[Option<usize>], found: &[usize]) -> Words {
    let declared: Vec<String> = declared
        .iter()
        .map(|d| d.map_or(":".into(), |n| n.to_string()))
        .collect();
    say(
        format!(
            "`{name}` is declared [{}], but its value is {}",
            declared.join(", "),
            shape_text(found)
        ),
        "size does not match the declaration",
    )
}

/// A user function call that failed (at run time or in a parameter binding): `the call of
/// `f` failed: <the evaluator's message> [code]`.
pub fn call_failure_text(call: &crate::flat::CallFailure) -> String {
    let why = call
        .error
        .as_ref()
        .map_or("its result is not a number".into(), |e| {
            let d = eval_diagnostic(e);
            let code = d.code.map(|c| format!(" [{c}]")).unwrap_or_default();
            format!("{}{code}", d.message)
        });
    format!("the call of `{}` failed: {why}", call.function)
}
